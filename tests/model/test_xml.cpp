// The XML layer: deterministic number formatting, escaping, and hostile documents.
#include "model/core/errors.h"
#include "model/io/xml_document.h"
#include "model/io/xml_writer.h"

#include <gtest/gtest.h>

#include <limits>

using namespace gw::model;

namespace {

TEST(XmlWriter, NumbersAreShortestRoundTrip)
{
    EXPECT_EQ(XmlWriter::number(0.1), "0.1");
    EXPECT_EQ(XmlWriter::number(-2.0), "-2");
    EXPECT_EQ(XmlWriter::number(-0.0), "0");
    EXPECT_EQ(XmlWriter::number(3.141592653589793), "3.141592653589793");
    EXPECT_EQ(XmlWriter::number(1e-9), "1e-09");
    EXPECT_THROW(XmlWriter::number(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(XmlWriter, EscapesAndIndents)
{
    XmlWriter w;
    w.startElement("world");
    w.attribute("name", "a \"b\" & <c>");
    w.startElement("hand");
    w.attribute("href", "h.urdf");
    w.endElement();
    w.endElement();
    EXPECT_EQ(w.finish(),
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<world name=\"a &quot;b&quot; &amp; &lt;c&gt;\">\n  <hand href=\"h.urdf\"/>\n</world>\n");
}

TEST(XmlReader, BillionLaughsIsRefusedBeforeExpansion)
{
    const std::string xml = "<?xml version=\"1.0\"?>\n<!DOCTYPE world [<!ENTITY a \"aaaaaaaaaa\">"
                            "<!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\"><!ENTITY c "
                            "\"&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;\">]>\n"
                            "<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\" name=\"&c;\"/>\n";
    try {
        parseXml(xml, "laughs.xml");
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.sentence(), "DOCTYPE declarations are not allowed in Graspwright files.");
    }
}

TEST(XmlReader, EmptyDocument)
{
    try {
        parseXml("", "empty.xml");
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_EQ(e.file(), "empty.xml");
        EXPECT_GT(e.sentence().size(), 0u);
    }
}

TEST(XmlReader, ValidateReportsEveryProblem)
{
    const std::string xml = "<?xml version=\"1.0\"?>\n<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\">\n"
                            "  <object/>\n  <object href=\"a\"><pose xyz=\"1 2\"/></object>\n</world>\n";
    const auto problems = validateXml(xml, "two.xml");
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].rfind("two.xml:3:", 0), 0u) << problems[0];
    EXPECT_EQ(problems[1].rfind("two.xml:4:", 0), 0u) << problems[1];
}

} // namespace
