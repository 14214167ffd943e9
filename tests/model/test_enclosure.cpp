// Enclosures: the configuration in which a hand closes around a sphere, for the search's templates.
#include "model/bodies/hand.h"
#include "model/grasp/enclosure.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/link_bounds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

struct Case {
    const char *name;
    fs::path file;
    double radius;
    int pinch = -1; ///< the other fingers with the thumb: pinchFingers(hand, pinch); all for -1
};

class Enclosures : public ::testing::TestWithParam<Case> { };

TEST_P(Enclosures, EveryFingertipOnTheSphereTheThumbAcrossAndThePalmClear)
{
    const Case &c = GetParam();
    if (!fs::exists(c.file))
        GTEST_SKIP() << "shared data not found: " << c.file;
    const Hand hand = loadHand(c.file);
    const std::vector<int> fingers = c.pinch < 0 ? std::vector<int>{} : pinchFingers(hand, c.pinch);
    if (c.pinch >= 0) {
        ASSERT_EQ(fingers.size(), static_cast<std::size_t>(c.pinch) + 1);
    }
    const Enclosure e = encloseSphere(hand, c.radius, hand.preshape("open"), fingers);
    KinematicState s(*hand.model);
    forwardKinematics(*hand.model, s, e.q);
    EXPECT_TRUE(e.q.isApprox(clampToLimits(*hand.model, e.q))) << "within the joint limits";
    std::vector<Eigen::Vector3d> tips;
    std::vector<int> on = fingers;
    if (on.empty())
        for (int f = 0; f < static_cast<int>(hand.fingers.size()); ++f)
            on.push_back(f);
    const std::vector<Eigen::Vector3d> all = fingertipPoints(hand, s);
    int thumb = -1;
    for (int f : on) {
        EXPECT_NEAR((all[f] - e.centre).norm(), c.radius, 0.004) << hand.fingers[f].name;
        if (f == opposingFingers(hand).front())
            thumb = static_cast<int>(tips.size());
        tips.push_back(all[f]);
    }
    EXPECT_LT(e.residual, 0.004);

    // The thumb (or the first of two jaws) across the centre from the other fingers.
    ASSERT_EQ(opposingFingers(hand).size(), 1u);
    ASSERT_GE(thumb, 0);
    Eigen::Vector3d others = Eigen::Vector3d::Zero();
    for (std::size_t f = 0; f < tips.size(); ++f)
        if (static_cast<int>(f) != thumb)
            others += tips[f] / double(tips.size() - 1);
    const Eigen::Vector3d toThumb = (tips[thumb] - e.centre).normalized(), toOthers = (others - e.centre).normalized();
    EXPECT_LT(toThumb.dot(toOthers), -0.7) << "the thumb opposes the fingers";
    // (the thumb of a power grasp sits nearer the palm: part of its opposition is along the approach)
    EXPECT_GT(e.opposition.dot((tips[thumb] - others).normalized()), 0.3);
    EXPECT_NEAR(e.approach.dot(e.opposition), 0.0, 1e-9);

    // The palm does not reach into the sphere.
    Eigen::AlignedBox3d palm;
    ASSERT_TRUE(visualBounds(hand.model->links()[hand.palmLink], palm));
    EXPECT_GE(palm.exteriorDistance(s.linkPoses[hand.palmLink].inverse() * e.centre), c.radius);
}

const fs::path kResources = GW_RESOURCES, kShared = fs::path(GW_SHARED_DATA) / "hands";

INSTANTIATE_TEST_SUITE_P(Hands, Enclosures,
    ::testing::Values(Case{ "DexterPinchesAGolfBall", kResources / "hands/dexter/dexter.urdf", 0.0215, 1 },
        Case{ "DexterTripodOnATennisBall", kResources / "hands/dexter/dexter.urdf", 0.033, 2 },
        Case{ "DexterAroundASoupCan", kResources / "hands/dexter/dexter.urdf", 0.034 },
        Case{ "TridentAroundATennisBall", kResources / "hands/trident/trident.gwhand.xml", 0.033 },
        Case{ "ParallelGripperAcrossAPen", kResources / "hands/parallel_gripper/parallel_gripper.urdf", 0.006 },
        Case{ "AllegroAroundATennisBall",
            kShared / "allegro_hand/allegro_hand_description/allegro_hand_description_right.urdf", 0.033 },
        Case{ "SdhAroundAGolfBall", kShared / "schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf", 0.0215 }),
    [](const ::testing::TestParamInfo<Case> &info) { return std::string(info.param.name); });

// The power wrap: around a cylinder along the axis across the knuckles, every fingertip at the
// radius from the axis, no phalanx through the cylinder, the palm clear of it, the centre amid the
// fingertips along the axis.
TEST(Wraps, EveryFingertipAroundTheCylinderAndNoPhalanxThroughIt)
{
    struct W {
        fs::path file;
        double radius, fit;
    };
    // Around the bundled capsule and pen, within 1 mm RMS (the search takes up to 10 mm). From its
    // straight fingers alone the Dexter's wrap was 9.5 mm off, every fingertip on one side.
    for (const W &w : { W{ kResources / "hands/dexter/dexter.urdf", 0.02, 0.001 },
             W{ kResources / "hands/trident/trident.gwhand.xml", 0.02, 0.001 },
             W{ kResources / "hands/trident/trident.gwhand.xml", 0.006, 0.001 } }) {
        if (!fs::exists(w.file)) {
            std::printf("skipped (shared data not found): %s\n", w.file.string().c_str());
            continue;
        }
        const Hand hand = loadHand(w.file);
        SCOPED_TRACE(hand.name);
        const Eigen::VectorXd start = hand.preshape("open");
        const std::optional<Eigen::Vector3d> axis = axisAcrossFingers(hand, start);
        ASSERT_TRUE(axis.has_value());
        EXPECT_NEAR(axis->norm(), 1.0, 1e-12);
        const Enclosure e = encloseCylinder(hand, w.radius, *axis, start);
        EXPECT_LT(e.residual, w.fit);
        KinematicState s(*hand.model);
        forwardKinematics(*hand.model, s, e.q);
        auto fromAxis = [&](const Eigen::Vector3d &p) {
            const Eigen::Vector3d v = p - e.centre;
            return (v - v.dot(*axis) * *axis).norm();
        };
        const std::vector<Eigen::Vector3d> tips = fingertipPoints(hand, s);
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        const std::vector<int> thumbs = opposingFingers(hand);
        for (std::size_t f = 0; f < tips.size(); ++f) {
            if (std::find(thumbs.begin(), thumbs.end(), static_cast<int>(f)) == thumbs.end()) {
                EXPECT_NEAR(fromAxis(tips[f]), w.radius, w.fit) << hand.fingers[f].name;
            }
            mean += tips[f] / double(tips.size());
        }
        EXPECT_NEAR((mean - e.centre).dot(*axis), 0.0, 1e-9) << "the centre amid the fingertips";
        const KinematicModel &m = *hand.model;
        for (const Finger &f : hand.fingers) {
            int tipBody = f.tipLink; // the phalanx that carries the tip touches the cylinder
            while (m.joints()[m.links()[tipBody].parentJoint].type == JointType::Fixed)
                tipBody = m.joints()[m.links()[tipBody].parentJoint].parentLink;
            for (int j : f.chain) {
                const int link = m.joints()[j].childLink;
                Eigen::AlignedBox3d b;
                if (m.joints()[j].type == JointType::Fixed || link == tipBody || !visualBounds(m.links()[link], b))
                    continue;
                EXPECT_GT(fromAxis(s.linkPoses[link] * b.center()), w.radius - 0.002)
                    << hand.model->links()[link].name << " through the cylinder";
            }
        }
        Eigen::AlignedBox3d palm;
        ASSERT_TRUE(visualBounds(hand.model->links()[hand.palmLink], palm));
        const Eigen::Vector3d nearPalm = s.linkPoses[hand.palmLink] * palm.center();
        const Eigen::Vector3d onAxis = e.centre + (nearPalm - e.centre).dot(*axis) * *axis;
        EXPECT_GE(palm.exteriorDistance(s.linkPoses[hand.palmLink].inverse() * onAxis), w.radius);
        EXPECT_NEAR(e.approach.dot(*axis), 0.0, 1e-9);
    }
}

} // namespace
