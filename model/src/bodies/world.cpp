#include "model/bodies/world.h"

#include "io/xml_values.h"
#include "model/bodies/mount.h"
#include "model/core/atomic_file.h"
#include "model/core/errors.h"
#include "model/io/xml_document.h"
#include "model/io/xml_writer.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace gw::model {

namespace fs = std::filesystem;

UrdfImport importBody(const fs::path &file, const PackagePath &packages)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (file.string().ends_with(".gwobject.xml")) {
        GraspObject object = loadObject(file, packages);
        return { object.model, object.meshes };
    }
    if (file.string().ends_with(".gwhand.xml")) {
        Hand hand = loadHand(file, packages);
        return { hand.model, hand.meshes };
    }
    if (ext == ".urdf" || ext == ".xml")
        return importUrdf(file, packages);

    Geometry g;
    g.kind = Geometry::Kind::Mesh;
    g.meshUri = file.filename().string();
    g.meshFile = fs::absolute(file).lexically_normal().string();
    g.mesh = loadMesh(file);
    auto model = std::make_shared<KinematicModel>();
    model->name = file.stem().string();
    Link link;
    link.name = model->name;
    link.visuals.push_back(g);
    link.collisions.push_back(g);
    model->addLink(std::move(link));
    model->finalize();
    return { model, { { model->name, g.meshUri, g.meshFile, false } } };
}

Body::Body(std::string name_, fs::path file_, UrdfImport import)
    : name(std::move(name_))
    , file(std::move(file_))
    , model(std::move(import.model))
    , meshes(std::move(import.meshes))
    , state(*model)
{
}

Hand loadWorldHand(const WorldBody &wb, const PackagePath &packages)
{
    Hand hand = loadHand(wb.file, packages);
    if (!wb.mount)
        return hand;
    const UrdfImport arm = importUrdf(wb.mount->arm, packages);
    try {
        Hand mounted = mountOnArm(*arm.model, wb.mount->flange, hand, wb.mount->offset);
        mounted.meshes.insert(mounted.meshes.begin(), arm.meshes.begin(), arm.meshes.end());
        return mounted;
    } catch (const std::invalid_argument &e) {
        throw LoadError(wb.mount->arm.string(), e.what());
    }
}

static Body instantiateBody(const WorldBody &wb, const std::string &worldFile, const PackagePath &packages, bool isHand)
{
    std::shared_ptr<const Hand> hand;
    std::shared_ptr<const GraspObject> object;
    UrdfImport import;
    if (isHand) {
        hand = std::make_shared<const Hand>(loadWorldHand(wb, packages));
        import = { hand->model, hand->meshes };
    } else {
        GraspObject loaded = loadObject(wb.file, packages);
        if (wb.surface)
            loaded.surface = *wb.surface;
        if (wb.mass)
            loaded = withMass(std::move(loaded), *wb.mass);
        object = std::make_shared<const GraspObject>(std::move(loaded));
        import = { object->model, object->meshes };
    }
    Body body(wb.name, wb.file, std::move(import));
    body.hand = hand;
    body.object = object;
    body.mount = wb.mount;
    if (!isFinite(wb.pose))
        throw LoadError(worldFile, "body '" + wb.name + "' has a pose that is not finite");
    body.state.base = wb.pose;
    Eigen::VectorXd q = body.model->neutralConfiguration();
    for (const auto &[jointName, value] : wb.joints) {
        const int j = body.model->jointIndex(jointName);
        if (j < 0 || !body.model->joints()[j].isActuated() || body.model->joints()[j].qSize != 1)
            throw LoadError(worldFile, "body '" + wb.name + "' has no actuated joint '" + jointName + "'");
        q[body.model->joints()[j].qIndex] = value;
    }
    forwardKinematics(*body.model, body.state, clampToLimits(*body.model, q));
    return body;
}

World instantiateWorld(const WorldDescription &description, const std::string &worldFile, const PackagePath &packages)
{
    World world;
    world.name = description.name;
    if (description.hand)
        world.hand = instantiateBody(*description.hand, worldFile, packages, true);
    for (const WorldBody &o : description.objects)
        world.objects.push_back(instantiateBody(o, worldFile, packages, false));
    for (const WorldBody &e : description.environment)
        world.environment.push_back(instantiateBody(e, worldFile, packages, false));
    return world;
}

static WorldBody describeBody(const Body &body)
{
    WorldBody wb;
    wb.name = body.name;
    wb.file = body.file;
    wb.pose = body.state.base;
    wb.mount = body.mount;
    if (body.object) {
        wb.surface = body.object->surface;
        wb.mass = body.object->mass.mass;
    }
    for (int j : body.model->actuatedJoints()) {
        const Joint &joint = body.model->joints()[j];
        if (joint.qSize == 1)
            wb.joints[joint.name] = body.state.q[joint.qIndex];
    }
    return wb;
}

WorldDescription describeWorld(const World &world)
{
    WorldDescription d;
    d.name = world.name;
    if (world.hand)
        d.hand = describeBody(*world.hand);
    for (const Body &o : world.objects)
        d.objects.push_back(describeBody(o));
    for (const Body &e : world.environment)
        d.environment.push_back(describeBody(e));
    return d;
}

} // namespace gw::model
