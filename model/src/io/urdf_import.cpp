#include "model/io/urdf_import.h"

#include "core/text_file.h"
#include "io/urdf_numbers.h"
#include "io/xml_depth.h"
#include "model/core/errors.h"
#include "model/core/limits.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

namespace gw::model {

namespace {

/// Collects what urdfdom reports through console_bridge instead of printing it, while a parse runs.
class CapturedLog : public console_bridge::OutputHandler {
public:
    CapturedLog() { console_bridge::useOutputHandler(this); }
    ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
    void log(const std::string &text, console_bridge::LogLevel level, const char *, int) override
    {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && firstError.empty())
            firstError = text;
    }
    std::string firstError;
};

Eigen::Isometry3d toIsometry(const urdf::Pose &p)
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    t.linear()
        = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
    return t;
}

JointType toJointType(int urdfType, const std::string &file, const std::string &joint)
{
    switch (urdfType) {
    case urdf::Joint::REVOLUTE:
        return JointType::Revolute;
    case urdf::Joint::CONTINUOUS:
        return JointType::Continuous;
    case urdf::Joint::PRISMATIC:
        return JointType::Prismatic;
    case urdf::Joint::FIXED:
        return JointType::Fixed;
    case urdf::Joint::FLOATING:
        return JointType::Floating;
    case urdf::Joint::PLANAR:
        return JointType::Planar;
    default:
        throw LoadError(file, "joint '" + joint + "' has an unknown type");
    }
}

class Importer {
public:
    Importer(const std::filesystem::path &file, const PackagePath &packages)
        : m_file(file)
        , m_packages(packages)
    {
    }

    Geometry geometry(
        const urdf::GeometrySharedPtr &g, const urdf::Pose &origin, const std::string &link, bool collision)
    {
        Geometry out;
        out.origin = toIsometry(origin);
        switch (g->type) {
        case urdf::Geometry::BOX: {
            const auto &b = static_cast<const urdf::Box &>(*g);
            out.kind = Geometry::Kind::Box;
            out.boxSize = { b.dim.x, b.dim.y, b.dim.z };
            break;
        }
        case urdf::Geometry::CYLINDER: {
            const auto &c = static_cast<const urdf::Cylinder &>(*g);
            out.kind = Geometry::Kind::Cylinder;
            out.radius = c.radius;
            out.length = c.length;
            break;
        }
        case urdf::Geometry::SPHERE:
            out.kind = Geometry::Kind::Sphere;
            out.radius = static_cast<const urdf::Sphere &>(*g).radius;
            break;
        case urdf::Geometry::MESH: {
            const auto &m = static_cast<const urdf::Mesh &>(*g);
            out.kind = Geometry::Kind::Mesh;
            out.meshUri = m.filename;
            out.meshScale = { m.scale.x, m.scale.y, m.scale.z };
            const auto found = m_packages.resolve(m.filename, m_file);
            if (!found.file) {
                std::string places;
                for (const auto &p : found.searched)
                    places += (places.empty() ? "" : ", ") + p.string();
                throw LoadError(
                    m_file.string(), "link '" + link + "': mesh '" + m.filename + "' not found; searched: " + places);
            }
            out.meshFile = found.file->string();
            auto cached = m_meshes.find(out.meshFile);
            if (cached == m_meshes.end()) {
                try {
                    cached = m_meshes.emplace(out.meshFile, loadMesh(*found.file)).first;
                } catch (const LoadError &e) {
                    throw LoadError(m_file.string(), "link '" + link + "': mesh '" + m.filename + "': " + e.what());
                }
            }
            out.mesh = cached->second;
            m_references.push_back({ link, m.filename, out.meshFile, collision });
            break;
        }
        }
        return out;
    }

    UrdfImport run(const urdf::ModelInterface &urdf)
    {
        auto model = std::make_shared<KinematicModel>();
        model->name = urdf.getName();
        std::map<std::string, int> linkIndex;
        for (const auto &[name, link] : urdf.links_) {
            Link out;
            out.name = name;
            for (const auto &v : link->visual_array) {
                if (!v || !v->geometry)
                    continue;
                Geometry g = geometry(v->geometry, v->origin, name, false);
                if (v->material)
                    g.rgba = { v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a };
                out.visuals.push_back(std::move(g));
            }
            for (const auto &c : link->collision_array)
                if (c && c->geometry)
                    out.collisions.push_back(geometry(c->geometry, c->origin, name, true));
            if (link->inertial) {
                const auto &i = *link->inertial;
                out.inertial.mass = i.mass;
                out.inertial.origin = toIsometry(i.origin);
                out.inertial.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
            }
            linkIndex[name] = model->addLink(std::move(out));
        }
        std::map<std::string, int> jointIndex; // joints are added in this order below
        for (const auto &[name, joint] : urdf.joints_)
            jointIndex.emplace(name, static_cast<int>(jointIndex.size()));
        for (const auto &[name, joint] : urdf.joints_) {
            Joint out;
            out.name = name;
            out.type = toJointType(joint->type, m_file.string(), name);
            out.parentLink = linkIndex.at(joint->parent_link_name);
            out.childLink = linkIndex.at(joint->child_link_name);
            out.origin = toIsometry(joint->parent_to_joint_origin_transform);
            if (!out.origin.matrix().allFinite())
                throw LoadError(m_file.string(), "joint '" + name + "': the origin is not finite");
            Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
            if (!axis.allFinite())
                throw LoadError(m_file.string(), "joint '" + name + "': the axis is not finite");
            out.axis = axis.norm() > 0 ? axis.normalized() : Eigen::Vector3d::UnitX();
            if (joint->limits) {
                out.maxEffort = joint->limits->effort;
                out.maxVelocity = joint->limits->velocity;
                if (out.type == JointType::Revolute || out.type == JointType::Prismatic) {
                    out.hasLimits = true;
                    out.lower = joint->limits->lower;
                    out.upper = joint->limits->upper;
                    if (!std::isfinite(out.lower) || !std::isfinite(out.upper) || out.lower > out.upper)
                        throw LoadError(m_file.string(), "joint '" + name + "': the limits are not a finite range");
                }
            }
            if (joint->mimic) {
                const auto leader = jointIndex.find(joint->mimic->joint_name);
                if (leader == jointIndex.end())
                    throw LoadError(m_file.string(),
                        "joint '" + name + "' mimics joint '" + joint->mimic->joint_name + "', which does not exist");
                out.mimic = Mimic{ leader->second, joint->mimic->multiplier, joint->mimic->offset };
            }
            model->addJoint(std::move(out));
        }
        try {
            model->finalize();
        } catch (const std::invalid_argument &e) {
            throw LoadError(m_file.string(), e.what());
        }
        return { model, m_references };
    }

private:
    std::filesystem::path m_file;
    const PackagePath &m_packages;
    std::map<std::string, std::shared_ptr<const TriangleMesh>> m_meshes;
    std::vector<MeshReference> m_references;
};

} // namespace

UrdfImport importUrdfText(std::string text, const std::filesystem::path &file, const PackagePath &packages)
{
    // Real URDFs sometimes put a comment before the XML declaration; the declaration is optional,
    // so drop it rather than reject the file.
    if (const auto decl = text.find("<?xml"); decl != std::string::npos) {
        const auto end = text.find("?>", decl);
        if (end != std::string::npos)
            text.erase(decl, end + 2 - decl);
    }
    // urdfdom's TinyXML recurses once per level: 100,000 nested elements overflow the stack.
    if (const detail::DepthProblem deep = detail::tooDeep(text, limits::kXmlDepth))
        throw LoadError(file.string(), deep.line, deep.column,
            "the XML nests elements deeper than " + std::to_string(limits::kXmlDepth) + " levels.");
    detail::checkUrdfNumbers(text, file);
    urdf::ModelInterfaceSharedPtr urdf;
    std::string error;
    {
        static std::mutex logMutex; // console_bridge's handler is process-wide
        std::lock_guard lock(logMutex);
        CapturedLog log;
        urdf = urdf::parseURDF(text);
        error = log.firstError;
    }
    if (!urdf)
        throw LoadError(file.string(), "not a valid URDF" + (error.empty() ? std::string() : ": " + error));
    return Importer(file, packages).run(*urdf);
}

UrdfImport importUrdf(const std::filesystem::path &file, const PackagePath &packages)
{
    return importUrdfText(readTextFile(file), file, packages);
}

} // namespace gw::model
