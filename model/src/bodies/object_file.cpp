// The object description file (.gwobject.xml): a URDF or mesh with its surface (friction,
// softness) and its mass or density; a bare URDF or mesh loads with the URDF's inertia or water's
// density.
#include "model/bodies/object.h"

#include "io/xml_values.h"
#include "model/bodies/world.h"
#include "model/core/errors.h"
#include "model/io/xml_document.h"
#include "model/kinematics/kinematics.h"

#include <cmath>

namespace gw::model {

namespace fs = std::filesystem;

static MassProperties urdfMass(const KinematicModel &model, const KinematicState &state)
{
    MassProperties mp;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    for (std::size_t l = 0; l < model.links().size(); ++l) {
        mp.mass += model.links()[l].inertial.mass;
        first += model.links()[l].inertial.mass * (state.linkPoses[l] * model.links()[l].inertial.origin).translation();
    }
    if (mp.mass <= 0)
        return mp;
    mp.centerOfMass = first / mp.mass;
    for (std::size_t l = 0; l < model.links().size(); ++l) {
        const Inertial &in = model.links()[l].inertial;
        const Eigen::Isometry3d frame = state.linkPoses[l] * in.origin;
        const Eigen::Vector3d r = frame.translation() - mp.centerOfMass;
        mp.inertia += frame.linear() * in.inertia * frame.linear().transpose()
            + in.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    mp.source = "urdf";
    return mp;
}

GraspObject loadObject(const fs::path &file, const PackagePath &packages)
{
    GraspObject object;
    const XmlElement *surface = nullptr, *mass = nullptr, *density = nullptr;
    XmlElement root;
    if (file.string().ends_with(".gwobject.xml")) {
        root = readXmlFile(file);
        if (root.name != "objectDescription")
            throw LoadError(file.string(), root.line, root.column,
                "expected an <objectDescription> document, found <" + root.name + ">.");
        object.descriptionFile = fs::absolute(file).lexically_normal();
        object.file = (fs::absolute(file).parent_path() / *root.attribute("href")).lexically_normal();
        surface = root.child("surface");
        mass = root.child("mass");
        density = root.child("density");
    } else {
        object.file = fs::absolute(file).lexically_normal();
    }
    UrdfImport import = importBody(object.file, packages);
    object.model = std::move(import.model);
    object.meshes = std::move(import.meshes);
    object.name
        = root.attribute("name") ? *root.attribute("name") : meaningfulObjectName(object.model->name, object.file);

    if (surface) {
        object.surface.friction = xml::number(surface->attribute("friction"), object.surface.friction);
        object.surface.soft = surface->attribute("softness") && *surface->attribute("softness") == "soft";
        object.surface.stiffness = xml::number(surface->attribute("stiffness"), 0.0);
        object.surface.fragile = xml::boolean(surface->attribute("fragile"), false);
        if (object.surface.soft && object.surface.stiffness <= 0)
            throw LoadError(file.string(), surface->line, surface->column, "a soft surface needs a stiffness in N/m.");
    }

    KinematicState state(*object.model);
    forwardKinematics(*object.model, state, object.model->neutralConfiguration());
    object.measures = measureShape(*object.model, state);
    const ShapeMeasures &m = object.measures;
    auto fromDensity = [&](double rho, const char *source) {
        object.mass.mass = rho * m.volume;
        object.mass.centerOfMass = m.centroid;
        object.mass.inertia = rho * m.unitInertia;
        object.mass.source = source;
    };
    if (mass) {
        if (m.volume <= 0)
            throw LoadError(
                file.string(), mass->line, mass->column, "the object has no volume to spread its mass over.");
        fromDensity(xml::number(mass->attribute("value"), 0.0) / m.volume, "given");
    } else if (density) {
        fromDensity(xml::number(density->attribute("value"), kDefaultDensity), "density");
    } else {
        object.mass = urdfMass(*object.model, state);
        if (object.mass.mass <= 0)
            fromDensity(kDefaultDensity, "default density");
    }
    // A single triangle, an open sheet: nothing to weigh, to simulate or to describe by its volume.
    if (!(object.mass.mass > 0) || !std::isfinite(object.mass.mass) || !(m.volume > 0))
        throw LoadError(object.file.string(),
            "the object encloses no volume (an open surface, not a solid): an object needs a closed mesh or "
            "primitive shapes");
    return object;
}

} // namespace gw::model
