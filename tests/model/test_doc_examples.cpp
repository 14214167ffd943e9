// Every XML example in the docs is a document the schema accepts: the examples are what a reader
// copies, so one that no longer validates is a wrong page (issue: desktop habits).
#include "model/core/errors.h"
#include "model/io/xml_document.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace gw::model;

namespace {

struct Example {
    std::string file;
    int line = 0; ///< of the block's first line in the page
    std::string text;
};

/// The ```xml blocks of the README and the Markdown pages under docs/.
std::vector<Example> xmlExamples(const std::filesystem::path &root)
{
    std::vector<std::filesystem::path> pages{ root / "README.md" };
    for (const auto &e : std::filesystem::recursive_directory_iterator(root / "docs"))
        if (e.path().extension() == ".md")
            pages.push_back(e.path());
    std::vector<Example> out;
    for (const auto &page : pages) {
        std::ifstream in(page);
        std::string line;
        int number = 0;
        std::optional<Example> open;
        while (std::getline(in, line)) {
            ++number;
            if (!open && line == "```xml") {
                open = Example{ std::filesystem::relative(page, root).string(), number + 1, {} };
            } else if (open && line == "```") {
                out.push_back(std::move(*open));
                open.reset();
            } else if (open) {
                open->text += line + "\n";
            }
        }
    }
    return out;
}

} // namespace

TEST(DocExamples, EveryXmlExampleValidatesAgainstTheSchema)
{
    const std::filesystem::path root = std::filesystem::path(GW_TESTS_SOURCE).parent_path();
    const std::vector<Example> examples = xmlExamples(root);
    ASSERT_GE(examples.size(), 8u) << "the XML examples of file-formats.md alone are eight";
    for (const Example &e : examples) {
        const std::string name = e.file + ":" + std::to_string(e.line);
        try {
            const XmlElement root = parseXml(e.text, name);
            EXPECT_FALSE(root.name.empty()) << name;
        } catch (const LoadError &error) {
            ADD_FAILURE() << "the example at " << name << " does not validate: " << error.what() << "\n" << e.text;
        }
    }
}
