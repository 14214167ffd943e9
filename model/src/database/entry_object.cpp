// An entry's object: the geometry a database entry names (a parametric shape or a file beside the
// database), measured and weighed, to seed, refine and validate its grasps on.
#include "model/database/entry_object.h"

#include "model/bodies/parametric_shape.h"
#include "model/kinematics/kinematics.h"

namespace gw::model {

ShapeMeasures entryMeasures(
    const DatabaseEntry &entry, const std::filesystem::path &folder, const PackagePath &packages)
{
    std::shared_ptr<const KinematicModel> model;
    if (entry.shape)
        model = shapeModel(*entry.shape, entry.name);
    else
        return loadObject((folder / entry.href).lexically_normal(), packages).measures;
    KinematicState state(*model);
    forwardKinematics(*model, state, model->neutralConfiguration());
    return measureShape(*model, state);
}

GraspObject entryObject(const DatabaseEntry &entry, const std::filesystem::path &folder, const PackagePath &packages)
{
    GraspObject object;
    if (entry.shape) {
        object.name = entry.name;
        object.model = shapeModel(*entry.shape, entry.name);
        KinematicState state(*object.model);
        forwardKinematics(*object.model, state, object.model->neutralConfiguration());
        object.measures = measureShape(*object.model, state);
        const double mass = entry.mass.value_or(kDefaultDensity * object.measures.volume);
        object.mass.mass = mass;
        object.mass.centerOfMass = object.measures.centroid;
        object.mass.inertia = object.measures.unitInertia * (mass / object.measures.volume);
        object.mass.source = entry.mass ? "given" : "default density";
    } else {
        object = loadObject((folder / entry.href).lexically_normal(), packages);
        if (entry.mass)
            object = withMass(std::move(object), *entry.mass);
    }
    object.surface = entry.surface;
    return object;
}

} // namespace gw::model
