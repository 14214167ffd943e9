// The world file (.gwworld.xml): the hand, its arm, the object and the environment, each a file
// and a pose, read and written against the schema.
#include "model/bodies/world.h"

#include "io/xml_values.h"
#include "model/core/atomic_file.h"
#include "model/core/errors.h"
#include "model/io/xml_document.h"
#include "model/io/xml_writer.h"
#include "model/kinematics/pose.h"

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

} // namespace gw::model
