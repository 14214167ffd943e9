// The Python module `graspwright` (docs/python.md): grasp databases, grasp files, hands and objects
// through the model library, as a robot program in Python reads them. Poses are 4 x 4 NumPy arrays,
// points 3-vectors, joint values dicts by name; what does not load raises graspwright.LoadError with
// the library's "FILE:LINE:COLUMN: sentence".
#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/core/errors.h"
#include "model/database/database.h"
#include "model/database/grasp_library.h"
#include "model/grasp/grasp_xml.h"
#include "model/io/package_path.h"
#include "model/kinematics/kinematics.h"
#include "model/matching/descriptor.h"

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <stdexcept>

namespace py = pybind11;
using namespace gw::model;

namespace {

/// The configuration of `q`'s named joints, the others neutral; a name the hand lacks is a KeyError.
Eigen::VectorXd configuration(const Hand &hand, const std::map<std::string, double> &q)
{
    const KinematicModel &m = *hand.model;
    Eigen::VectorXd out = m.neutralConfiguration();
    for (const auto &[name, value] : q) {
        const int j = m.jointIndex(name);
        const auto &actuated = m.actuatedJoints();
        if (j < 0 || m.joints()[j].qSize != 1 || std::find(actuated.begin(), actuated.end(), j) == actuated.end())
            throw py::key_error("hand '" + hand.name + "' has no actuated joint '" + name + "'");
        out[m.joints()[j].qIndex] = value;
    }
    return clampToLimits(m, out);
}

py::dict validationDict(const ValidationRecord &v)
{
    py::list directions;
    for (const GravityVerdict &d : v.directions)
        directions.append(py::dict(py::arg("direction") = d.direction, py::arg("passed") = d.passed,
            py::arg("max_translation") = d.maxTranslation, py::arg("max_rotation") = d.maxRotation,
            py::arg("reason") = d.reason));
    return py::dict(py::arg("passed") = v.passed, py::arg("reason") = v.reason, py::arg("gravity") = v.gravity,
        py::arg("directions") = directions, py::arg("max_translation") = v.maxTranslation,
        py::arg("max_rotation") = v.maxRotation, py::arg("duration") = v.duration);
}

/// An object file's descriptor by a database's method.
std::vector<float> describe(const std::filesystem::path &object, const std::string &method)
{
    return describeObject(loadObject(object, PackagePath::fromEnvironment()), descriptorMethod(method));
}

QueryOptions queryOptions(int k, const std::string &type)
{
    QueryOptions options;
    options.k = k;
    options.type = type;
    return options;
}

/// Query hits as Python objects, each with its distance per component by name.
py::list hits(std::vector<QueryHit> found, const std::vector<DescriptorComponent> &parts)
{
    py::list out;
    for (QueryHit &h : found) {
        py::dict components;
        for (std::size_t c = 0; c < h.components.size() && c < parts.size(); ++c)
            components[py::str(parts[c].name)] = h.components[c];
        py::object hit = py::cast(std::move(h));
        hit.attr("__dict__")["components"] = components;
        out.append(hit);
    }
    return out;
}

} // namespace

PYBIND11_MODULE(graspwright, m)
{
    m.doc() = "Graspwright's grasp databases, grasp files, hands and objects (docs/python.md).";
    static py::exception<LoadError> loadError(m, "LoadError", PyExc_OSError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const LoadError &e) {
            PyErr_SetString(loadError.ptr(), e.what());
        } catch (const SaveError &e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });

    py::class_<GraspContact>(m, "Contact")
        .def_readonly("finger", &GraspContact::finger)
        .def_readonly("link", &GraspContact::link)
        .def_property_readonly("point", [](const GraspContact &c) { return Eigen::Vector3d(c.point); })
        .def_property_readonly("normal", [](const GraspContact &c) { return Eigen::Vector3d(c.normal); })
        .def_readonly("force", &GraspContact::force, "desired normal force, N")
        .def_readonly("active", &GraspContact::active)
        .def("__repr__",
            [](const GraspContact &c) { return "<Contact " + c.finger + " " + std::to_string(c.force) + " N>"; });

    py::class_<GraspWaypoint>(m, "Waypoint")
        .def_readonly("phase", &GraspWaypoint::phase)
        .def_readonly("time", &GraspWaypoint::time)
        .def_readonly("joints", &GraspWaypoint::joints)
        .def_property_readonly("wrist", [](const GraspWaypoint &w) { return Eigen::Matrix4d(w.wrist.matrix()); })
        .def("__repr__", [](const GraspWaypoint &w) { return "<Waypoint " + w.phase + ">"; });

    py::class_<Grasp>(m, "Grasp")
        .def_readonly("name", &Grasp::name)
        .def_readonly("type", &Grasp::type)
        .def_readonly("hand", &Grasp::hand)
        .def_readonly("preshape", &Grasp::preshape)
        .def_property_readonly(
            "wrist", [](const Grasp &g) { return Eigen::Matrix4d(g.wrist.matrix()); },
            "the hand's base in the object's frame, 4 x 4")
        .def_readonly("joints", &Grasp::joints, "the closed configuration, by joint name")
        .def_readonly("path", &Grasp::path)
        .def_readonly("contacts", &Grasp::contacts)
        .def_readonly("algorithm", &Grasp::algorithm)
        .def_property_readonly("provenance", [](const Grasp &g) { return g.provenance.method; })
        .def_property_readonly("validation",
            [](const Grasp &g) -> py::object {
                return g.validation ? py::object(validationDict(*g.validation)) : py::none();
            })
        .def("__repr__", [](const Grasp &g) { return "<Grasp '" + g.name + "' " + g.type + " for " + g.hand + ">"; });

    py::class_<QueryHit>(m, "Hit", py::dynamic_attr())
        .def_property_readonly("name", [](const QueryHit &h) { return h.entry.name; })
        .def_property_readonly("family", [](const QueryHit &h) { return h.entry.family; })
        .def_readonly("distance", &QueryHit::distance)
        .def_property_readonly("grasps", [](const QueryHit &h) { return h.entry.grasps; })
        .def_property_readonly(
            "grasp",
            [](const QueryHit &h) -> py::object {
                return h.entry.grasps.empty() ? py::none() : py::cast(h.entry.grasps.front());
            },
            "the entry's first grasp, or None")
        .def("__repr__",
            [](const QueryHit &h) { return "<Hit " + h.entry.name + " " + std::to_string(h.distance) + ">"; });

    py::class_<Database>(m, "Database")
        .def_static(
            "open",
            [](const std::filesystem::path &path, int cacheMb) {
                return Database::open(path, std::size_t(cacheMb) << 20);
            },
            py::arg("path"), py::arg("cache_mb") = 256, "a database folder (index.xml) or a .gwdb.xml file")
        .def_property_readonly("name", &Database::name)
        .def_property_readonly("hand", &Database::handName)
        .def_property_readonly("hand_file", &Database::handFile)
        .def_property_readonly("descriptor", [](const Database &d) { return d.options().descriptor; })
        .def("__len__", &Database::size)
        .def(
            "query",
            [](const Database &d, const std::filesystem::path &object, int k, const std::string &type) {
                return hits(
                    d.query(describe(object, d.options().descriptor), queryOptions(k, type)).hits, d.components());
            },
            py::arg("object"), py::arg("k") = 5, py::arg("type") = "",
            "the k entries nearest to an object (a mesh, a URDF or an object description), nearest first")
        .def(
            "query_descriptor",
            [](const Database &d, const std::vector<float> &descriptor, int k, const std::string &type) {
                return hits(d.query(descriptor, queryOptions(k, type)).hits, d.components());
            },
            py::arg("descriptor"), py::arg("k") = 5, py::arg("type") = "",
            "the k entries nearest to a descriptor of the database's method (graspwright.describe)")
        .def(
            "entry",
            [](const Database &d, const std::string &name) -> py::object {
                const std::optional<DatabaseEntry> e = d.find(name);
                return e ? py::cast(e->grasps) : py::none();
            },
            py::arg("name"), "the grasps of the entry of that name, or None");

    py::class_<GraspLibrary>(m, "Library")
        .def_static("open", &GraspLibrary::open, py::arg("path"),
            "a library file (graspwright db export-lib): opened without parsing, queried like a Database")
        .def_property_readonly("name", &GraspLibrary::name)
        .def_property_readonly("hand", &GraspLibrary::handName)
        .def_property_readonly("hand_file", &GraspLibrary::handFile)
        .def_property_readonly("descriptor", &GraspLibrary::descriptor)
        .def("__len__", &GraspLibrary::size)
        .def(
            "query",
            [](const GraspLibrary &l, const std::filesystem::path &object, int k, const std::string &type) {
                return hits(l.query(describe(object, l.descriptor()), queryOptions(k, type)).hits, l.components());
            },
            py::arg("object"), py::arg("k") = 5, py::arg("type") = "",
            "the k entries nearest to an object (a mesh, a URDF or an object description), nearest first")
        .def(
            "query_descriptor",
            [](const GraspLibrary &l, const std::vector<float> &descriptor, int k, const std::string &type) {
                return hits(l.query(descriptor, queryOptions(k, type)).hits, l.components());
            },
            py::arg("descriptor"), py::arg("k") = 5, py::arg("type") = "",
            "the k entries nearest to a descriptor of the library's method")
        .def(
            "entry",
            [](const GraspLibrary &l, const std::string &name) -> py::object {
                const std::optional<DatabaseEntry> e = l.find(name);
                return e ? py::cast(e->grasps) : py::none();
            },
            py::arg("name"), "the grasps of the entry of that name, or None");

    py::class_<Hand>(m, "Hand")
        .def_readonly("name", &Hand::name)
        .def_property_readonly("joints",
            [](const Hand &h) {
                std::vector<std::string> names;
                for (int j : h.model->actuatedJoints())
                    names.push_back(h.model->joints()[j].name);
                return names;
            })
        .def_property_readonly("fingers",
            [](const Hand &h) {
                std::vector<std::string> names;
                for (const Finger &f : h.fingers)
                    names.push_back(f.name);
                return names;
            })
        .def(
            "fk",
            [](const Hand &h, const std::map<std::string, double> &q) {
                KinematicState state(*h.model);
                forwardKinematics(*h.model, state, configuration(h, q));
                const std::vector<Eigen::Vector3d> tips = fingertipPoints(h, state);
                py::dict out;
                for (std::size_t f = 0; f < h.fingers.size(); ++f)
                    out[py::str(h.fingers[f].name)] = tips[f];
                return out;
            },
            py::arg("q") = std::map<std::string, double>{},
            "each finger's contact point (in the hand's root frame) for joint values by name, the others neutral");

    m.def("describe", &describe, py::arg("object"), py::arg("method") = "shape-distributions",
        "the descriptor of an object file (a mesh, a URDF or an object description) by a descriptor method");
    m.def(
        "load_hand", [](const std::filesystem::path &path) { return loadHand(path, PackagePath::fromEnvironment()); },
        py::arg("path"), "a hand from a URDF or a hand description (.gwhand.xml)");
    m.def(
        "load_grasp",
        [](const std::filesystem::path &path) {
            GraspFile f = loadGraspFile(path);
            return py::make_tuple(f.grasp, f.hand.empty() ? py::object(py::none()) : py::cast(f.hand),
                f.object.empty() ? py::object(py::none()) : py::cast(f.object));
        },
        py::arg("path"), "a grasp file (.gwgrasp.xml): (grasp, hand file or None, object file or None)");
}
