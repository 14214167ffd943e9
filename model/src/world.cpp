#include "model/world.h"

#include "model/atomic_file.h"
#include "model/errors.h"
#include "model/kinematics.h"
#include "model/mount.h"
#include "model/pose.h"
#include "model/xml_document.h"
#include "model/xml_writer.h"
#include "xml_values.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace gw::model {

namespace fs = std::filesystem;

static WorldBody readBody(const XmlElement &e, const fs::path &worldFile)
{
    WorldBody body;
    const std::string href = *e.attribute("href"); // required by the schema
    body.file = (fs::absolute(worldFile).parent_path() / href).lexically_normal();
    body.name = e.attribute("name") ? *e.attribute("name") : body.file.stem().string();
    for (const XmlElement &c : e.children) {
        if (c.name == "mount") {
            WorldMount m;
            m.arm = (fs::absolute(worldFile).parent_path() / *c.attribute("arm")).lexically_normal();
            m.flange = *c.attribute("flange");
            m.offset = poseFromXyzRpy(xml::vector3(c.attribute("xyz")), xml::vector3(c.attribute("rpy")));
            body.mount = m;
        } else if (c.name == "surface") {
            SurfaceProperties surface;
            surface.friction = xml::number(c.attribute("friction"), surface.friction);
            surface.soft = c.attribute("softness") && *c.attribute("softness") == "soft";
            surface.stiffness = xml::number(c.attribute("stiffness"), 0.0);
            surface.fragile = xml::boolean(c.attribute("fragile"), false);
            body.surface = surface;
        } else if (c.name == "mass") {
            body.mass = xml::number(c.attribute("value"), 0.0);
        } else if (c.name == "pose")
            body.pose = poseFromXyzRpy(xml::vector3(c.attribute("xyz")), xml::vector3(c.attribute("rpy")));
        else if (c.name == "joint") {
            if (!body.joints.emplace(*c.attribute("name"), std::stod(*c.attribute("value"))).second)
                throw LoadError(
                    worldFile.string(), c.line, c.column, "joint '" + *c.attribute("name") + "' is given twice.");
        }
    }
    return body;
}

WorldDescription readWorld(const fs::path &file)
{
    const XmlElement root = readXmlFile(file);
    if (root.name != "world")
        throw LoadError(
            file.string(), root.line, root.column, "expected a <world> document, found <" + root.name + ">.");
    WorldDescription world;
    if (const std::string *n = root.attribute("name"))
        world.name = *n;
    for (const XmlElement &c : root.children) {
        if (c.name == "hand")
            world.hand = readBody(c, file);
        else if (c.name == "object")
            world.objects.push_back(readBody(c, file));
        else if (c.name == "environment")
            world.environment.push_back(readBody(c, file));
    }
    return world;
}

static void writeBody(XmlWriter &w, const char *element, const WorldBody &body, const fs::path &folder)
{
    w.startElement(element);
    w.attribute("name", body.name);
    w.attribute("href", fs::absolute(body.file).lexically_normal().lexically_relative(folder).generic_string());
    if (body.mount) {
        w.startElement("mount");
        w.attribute(
            "arm", fs::absolute(body.mount->arm).lexically_normal().lexically_relative(folder).generic_string());
        w.attribute("flange", body.mount->flange);
        if (!body.mount->offset.isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
            w.attribute("xyz", Eigen::Vector3d(body.mount->offset.translation()));
            w.attribute("rpy", rpyFromRotation(body.mount->offset.linear()));
        }
        w.endElement();
    }
    if (!body.pose.isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
        w.startElement("pose");
        w.attribute("xyz", Eigen::Vector3d(body.pose.translation()));
        w.attribute("rpy", rpyFromRotation(body.pose.linear()));
        w.endElement();
    }
    for (const auto &[name, value] : body.joints) { // std::map: sorted by name, so output is stable
        w.startElement("joint");
        w.attribute("name", name);
        w.attribute("value", value);
        w.endElement();
    }
    if (body.surface) {
        w.startElement("surface");
        w.attribute("friction", body.surface->friction);
        w.attribute("softness", body.surface->soft ? "soft" : "rigid");
        if (body.surface->soft)
            w.attribute("stiffness", body.surface->stiffness);
        w.attribute("fragile", body.surface->fragile ? "true" : "false");
        w.endElement();
    }
    if (body.mass) {
        w.startElement("mass");
        w.attribute("value", *body.mass);
        w.endElement();
    }
    w.endElement();
}

std::string writeWorld(const WorldDescription &world, const fs::path &worldFile)
{
    const fs::path folder = fs::absolute(worldFile).lexically_normal().parent_path();
    XmlWriter w;
    w.startElement("world");
    w.attribute("xmlns", kXmlNamespace);
    w.attribute("version", "1");
    if (!world.name.empty())
        w.attribute("name", world.name);
    if (world.hand)
        writeBody(w, "hand", *world.hand, folder);
    for (const WorldBody &o : world.objects)
        writeBody(w, "object", o, folder);
    for (const WorldBody &e : world.environment)
        writeBody(w, "environment", e, folder);
    w.endElement();
    return w.finish();
}

void saveWorld(const WorldDescription &world, const fs::path &worldFile)
{
    std::string text;
    try {
        text = writeWorld(world, worldFile);
    } catch (const std::invalid_argument &e) {
        throw SaveError(worldFile.string() + ": " + e.what());
    }
    writeFileAtomically(worldFile, text);
}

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
