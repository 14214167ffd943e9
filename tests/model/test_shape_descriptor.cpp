// The shape-distributions descriptor (model/matching/descriptor.h): its components, invariance to pose,
// mirroring and tessellation, scale only in the size part, surface and articulation keys, and the
// registry of methods.
#include "model/bodies/object.h"
#include "model/bodies/parametric_shape.h"
#include "model/kinematics/kinematics.h"
#include "model/matching/descriptor.h"

#include "shape_families.h"

#include <gtest/gtest.h>

#include <map>

using namespace gw::model;
using gw::testing::makeMember;
using gw::testing::MemberOptions;
using gw::testing::shapeFamilies;

namespace {

const DescriptorMethod &method()
{
    return descriptorMethod("shape-distributions");
}

std::vector<float> describe(const GraspObject &o)
{
    return describeObject(o, method());
}

std::map<std::string, double> breakdown(const std::vector<float> &a, const std::vector<float> &b)
{
    const auto w = method().defaultWeights();
    const std::vector<float> weights(w.begin(), w.end());
    const auto components = method().components();
    const auto d = componentDistances(a, b, weights, components);
    std::map<std::string, double> out;
    for (std::size_t i = 0; i < components.size(); ++i)
        out[components[i].name] = d[i];
    return out;
}

double distance(const std::vector<float> &a, const std::vector<float> &b)
{
    const auto w = method().defaultWeights();
    const std::vector<float> weights(w.begin(), w.end());
    return componentDistance(a, b, weights, method().components());
}

} // namespace

TEST(ShapeDescriptor, ComponentsCoverEveryValueAndHistogramsSumToOne)
{
    const auto components = method().components();
    ASSERT_EQ(components.size(), 7u);
    int next = 0;
    for (const DescriptorComponent &c : components) {
        EXPECT_EQ(c.offset, next) << c.name;
        next += c.size;
    }
    EXPECT_EQ(next, method().dimensions());
    EXPECT_EQ(method().defaultWeights().size(), std::size_t(method().dimensions()));
    std::mt19937 rng(1);
    const auto d = describe(makeMember("mug", rng, MemberOptions::exact()).object);
    ASSERT_EQ(d.size(), 63u);
    for (const DescriptorComponent &c : components)
        if (c.name == "d2" || c.name == "angle" || c.name == "distance-angle") {
            double sum = 0;
            for (int i = c.offset; i < c.offset + c.size; ++i)
                sum += d[i];
            EXPECT_NEAR(sum, 1.0, 1e-4) << c.name;
        }
    // Deterministic: the same object gives the same values.
    std::mt19937 again(1);
    EXPECT_EQ(describe(makeMember("mug", again, MemberOptions::exact()).object), d);
}

// Rotation, translation, mirroring, another tessellation and surface noise move a shape's
// descriptor far less than the distance to the nearest other family.
TEST(ShapeDescriptor, InvariantToPoseMirroringAndTessellation)
{
    std::map<std::string, std::vector<float>> reference;
    std::mt19937 rng(3);
    for (const std::string &f : shapeFamilies())
        reference[f] = describe(makeMember(f, rng, MemberOptions::exact()).object);
    for (const std::string &f : shapeFamilies()) {
        double nearestOther = INFINITY;
        for (const auto &[g, d] : reference)
            if (g != f)
                nearestOther = std::min(nearestOther, distance(reference[f], d));
        MemberOptions moved = MemberOptions::exact();
        moved.rotate = moved.remesh = true;
        moved.mirror = true;
        moved.noise = 0.002;
        double worst = 0;
        for (int i = 0; i < 4; ++i)
            worst = std::max(worst, distance(reference[f], describe(makeMember(f, rng, moved).object)));
        EXPECT_LT(worst, 0.35 * nearestOther)
            << f << ": moved by " << worst << ", nearest other family at " << nearestOther;
    }
}

TEST(ShapeDescriptor, OnlyTheSizePartCarriesScale)
{
    std::mt19937 rng(5);
    const GraspObject small = makeMember("bottle", rng, MemberOptions::exact()).object;
    auto mesh = std::make_shared<TriangleMesh>(*small.model->links()[0].collisions[0].mesh);
    for (Eigen::Vector3f &p : mesh->positions)
        p *= 2.0f;
    const GraspObject big = gw::testing::meshObject(mesh, "bottle");
    const auto a = describe(small), b = describe(big);
    for (int i = 0; i < 5; ++i)
        EXPECT_NEAR(b[i], 2 * a[i], 2e-5 * std::max(1.0f, a[i])) << "size value " << i;
    const auto parts = breakdown(a, b);
    for (const auto &[name, d] : parts) {
        if (name != "size") {
            EXPECT_LT(d, 1e-3) << name;
        }
    }
    EXPECT_GT(parts.at("size"), 0.1);
}

// The metric is the sum of the parts; given a limit it stops once past it, with a value above it.
TEST(ShapeDescriptor, MetricIsTheSumOfItsPartsAndStopsPastALimit)
{
    std::mt19937 rng(9);
    const auto a = describe(makeMember("mug", rng, MemberOptions::exact()).object);
    const auto b = describe(makeMember("box", rng, MemberOptions::exact()).object);
    const auto w = method().defaultWeights();
    const std::vector<float> weights(w.begin(), w.end());
    const auto components = method().components();
    const double full = componentDistance(a, b, weights, components);
    double sum = 0;
    for (const auto &[name, d] : breakdown(a, b))
        sum += d;
    EXPECT_NEAR(full, sum, 1e-12);
    EXPECT_EQ(componentDistance(a, b, weights, components, full), full);
    const double first = breakdown(a, b).at(components[0].name);
    const double stopped = componentDistance(a, b, weights, components, first / 2);
    EXPECT_GT(stopped, first / 2);
    EXPECT_EQ(stopped, first); // it stopped after the first component
}

TEST(ShapeDescriptor, SurfaceAndArticulationAreKeys)
{
    const GraspObject scissors = loadObject(GW_RESOURCES "/objects/scissors/scissors.urdf");
    const auto d = describe(scissors);
    const auto components = method().components();
    const DescriptorComponent &articulation = components.back();
    ASSERT_EQ(articulation.name, "articulation");
    EXPECT_EQ(d[articulation.offset], 1.0f);     // one movable joint
    EXPECT_EQ(d[articulation.offset + 1], 1.0f); // revolute
    EXPECT_EQ(d[articulation.offset + 2], 0.0f); // none prismatic
    GraspObject soft = scissors;
    soft.surface.soft = true;
    soft.surface.stiffness = 5000;
    soft.surface.friction = 0.9;
    const auto parts = breakdown(d, describe(soft));
    // friction 0.9 against the scissors' own, and soft against rigid (weight 1 each)
    EXPECT_NEAR(parts.at("surface"), std::hypot(0.9 - scissors.surface.friction, 1.0), 1e-6);
    EXPECT_EQ(parts.at("d2"), 0.0);
}

TEST(ShapeDescriptor, MethodsAreRegisteredByName)
{
    const auto names = descriptorMethods();
    EXPECT_EQ(names, (std::vector<std::string>{ "extents-d2", "shape-distributions" }));
    EXPECT_EQ(defaultDescriptorMethod().name(), "shape-distributions");
    try {
        descriptorMethod("zernike");
        FAIL() << "no error for an unknown method";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "unknown descriptor 'zernike' (known: extents-d2, shape-distributions)");
    }
    try {
        registerDescriptorMethod(std::make_unique<ExtentsD2Descriptor>());
        FAIL() << "no error for a name registered twice";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "a descriptor named 'extents-d2' is registered already");
    }
}

// The older method, kept for databases built with it: 19 values, extents then D2.
TEST(DatabaseDescriptor, ExtentsD2IsDeterministicAndScaleFree)
{
    ParametricShape s;
    s.kind = ParametricShape::Kind::Cylinder;
    s.size = { 0.01, 0.1 };
    auto describe = [](const ParametricShape &shape) {
        const auto m = shapeModel(shape);
        KinematicState st(*m);
        forwardKinematics(*m, st, m->neutralConfiguration());
        return descriptorMethod("extents-d2").compute(*m, st);
    };
    const auto a = describe(s), b = describe(s);
    ASSERT_EQ(a.size(), 19u);
    EXPECT_EQ(a, b);
    EXPECT_NEAR(a[0], 1.0, 1e-6); // 0.1 m along the axis, in units of 0.1 m
    EXPECT_NEAR(a[1], 0.2, 1e-6);
    double sum = 0;
    for (int i = 3; i < 19; ++i)
        sum += a[i];
    EXPECT_NEAR(sum, 1.0, 1e-5);
    // Twice the size: extents double, the D2 histogram (over the diagonal) stays.
    ParametricShape big = s;
    big.size = { 0.02, 0.2 };
    const auto c = describe(big);
    EXPECT_NEAR(c[0], 2.0, 1e-6);
    for (int i = 3; i < 19; ++i)
        EXPECT_NEAR(c[i], a[i], 1e-6);
}
