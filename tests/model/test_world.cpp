// World files: the bundled sample, round trips, atomic saves, and bad input with exact messages.
#include "model/bodies/world.h"
#include "model/core/errors.h"

#include "scratch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

const std::string kSample = std::string(GW_RESOURCES) + "/samples/pen_grasp.gwworld.xml";

/// A fresh folder of this test's own: ctest runs the tests of one program in parallel processes.
fs::path tempFolder(const std::string &name)
{
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    return gw::test::scratchFolder("world_" + name + "_" + test);
}

std::string slurp(const fs::path &file)
{
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(World, SampleLoadsHandObjectAndTable)
{
    const WorldDescription d = readWorld(kSample);
    ASSERT_TRUE(d.hand);
    EXPECT_EQ(d.hand->name, "trident");
    EXPECT_EQ(d.hand->joints.size(), 7u);
    EXPECT_DOUBLE_EQ(d.hand->joints.at("finger_1_distal_joint"), 1.1944);
    ASSERT_EQ(d.objects.size(), 1u);
    EXPECT_EQ(d.objects[0].name, "pen");
    ASSERT_EQ(d.environment.size(), 1u);

    const World w = instantiateWorld(d, kSample);
    ASSERT_TRUE(w.hand);
    EXPECT_EQ(w.hand->model->nq(), 7);
    EXPECT_NEAR(w.hand->state.base.translation().z(), 0.215, 1e-15);
}

TEST(World, RoundTripIsLosslessAndDeterministic)
{
    const fs::path dir = tempFolder("roundtrip");
    World w = instantiateWorld(readWorld(kSample), kSample);
    const fs::path out = dir / "copy.gwworld.xml";
    saveWorld(describeWorld(w), out);
    const WorldDescription back = readWorld(out);
    ASSERT_TRUE(back.hand);
    EXPECT_EQ(back.hand->file, w.hand->file);
    EXPECT_EQ(back.hand->joints, describeWorld(w).hand->joints);
    EXPECT_TRUE(back.hand->pose.isApprox(w.hand->state.base, 1e-15));
    EXPECT_TRUE(back.objects.at(0).pose.isApprox(w.objects.at(0).state.base, 1e-15));

    // Saving what was read gives the same bytes again.
    const fs::path again = dir / "again.gwworld.xml";
    saveWorld(back, again);
    EXPECT_EQ(slurp(out), slurp(again));
    EXPECT_EQ(slurp(out).find("href=\"/"), std::string::npos) << "references are relative to the file";
}

void expectLoadError(const std::string &xml, const std::string &expected)
{
    const fs::path dir = tempFolder("bad");
    const fs::path file = dir / "bad.gwworld.xml";
    std::ofstream(file) << xml;
    try {
        readWorld(file);
        FAIL() << "expected LoadError for:\n" << xml;
    } catch (const LoadError &e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ":" + expected);
    }
}

const std::string kHeader = "<?xml version=\"1.0\"?>\n";

TEST(World, MalformedXmlGivesLineAndColumn)
{
    expectLoadError(kHeader
            + "<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\">\n  <object "
              "href=\"a.urdf\">\n</world>\n",
        "4:3: expected end of tag 'object'.");
}

TEST(World, SchemaViolationGivesLineAndColumn)
{
    expectLoadError(kHeader
            + "<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\">\n  "
              "<robot/>\n</world>\n",
        "3:11: no declaration found for element 'robot'.");
}

TEST(World, NotANumberInAPoseIsRefused)
{
    expectLoadError(kHeader
            + "<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\">\n"
              "  <object href=\"a.urdf\"><pose xyz=\"0 NaN 0\"/></object>\n</world>\n",
        "3:46: 'NaN' is not a finite number.");
}

TEST(World, DoctypeIsRefused)
{
    expectLoadError(kHeader
            + "<!DOCTYPE world [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>\n"
              "<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\">&x;</world>\n",
        "2:17: DOCTYPE declarations are not allowed in Graspwright files.");
}

TEST(World, WrongNamespaceIsRefused)
{
    expectLoadError(kHeader + "<world version=\"1\"/>\n", "2:21: no declaration found for element 'world'.");
}

TEST(World, UnknownJointIsNamed)
{
    const fs::path dir = tempFolder("joint");
    const fs::path file = dir / "w.gwworld.xml";
    std::ofstream(file) << kHeader << "<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\">\n  <hand href=\""
                        << GW_RESOURCES
                        << "/hands/trident/trident.urdf\"><joint name=\"elbow\" value=\"0.1\"/></hand>\n</world>\n";
    try {
        instantiateWorld(readWorld(file), file.string());
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ": body 'trident' has no actuated joint 'elbow'");
    }
}

TEST(World, FailedRenameLeavesTargetAndNoTemporaryFile)
{
    // A folder where the file should go: the rename fails even for root, after the temporary file
    // was written in full. The target stays as it was and no temporary file is left behind.
    const fs::path dir = tempFolder("rename");
    const fs::path target = dir / "w.gwworld.xml";
    fs::create_directories(target);
    std::ofstream(target / "keep.txt") << "keep";
    try {
        saveWorld(readWorld(kSample), target);
        FAIL() << "expected SaveError";
    } catch (const SaveError &e) {
        EXPECT_EQ(std::string(e.what()).rfind(target.string() + ": ", 0), 0u) << e.what();
    }
    EXPECT_EQ(slurp(target / "keep.txt"), "keep");
    int entries = 0;
    for ([[maybe_unused]] const auto &entry : fs::directory_iterator(dir))
        ++entries;
    EXPECT_EQ(entries, 1);
}

TEST(World, SaveIntoMissingFolderFailsCleanly)
{
    const fs::path file = tempFolder("missing") / "no" / "such" / "w.gwworld.xml";
    try {
        saveWorld(readWorld(kSample), file);
        FAIL() << "expected SaveError";
    } catch (const SaveError &e) {
        EXPECT_EQ(std::string(e.what()),
            file.string() + ": cannot create a temporary file beside it: No such file or directory");
    }
    EXPECT_FALSE(fs::exists(file.parent_path()));
}

} // namespace
