// DexGraspBench's grasp data: a .npy of one pickled dict, as np.save(path, dict) writes it and
// DexGraspBench reads it (np.load(path, allow_pickle=True).item()). Each qpos is the wrist
// (x, y, z, qw, qx, qy, qz: metres, in the object's frame) then the hand's joints. The pickle is
// written and read here by a small machine of its own for the opcodes NumPy's pickles use.
#include "exchange/exchange_private.h"
#include "exchange/format_writers.h"
#include "exchange/pickle.h"

#include "core/text_file.h"
#include "model/bodies/hand.h"
#include "model/core/errors.h"

#include <cmath>
#include <cstring>

namespace gw::model::exchange::detail {

namespace {

/// The qpos of a wrist and joints: position, quaternion (w first), joints in `names`' order.
std::vector<double> qpos(const Eigen::Isometry3d &wrist, const std::vector<double> &joints)
{
    const Eigen::Quaterniond r(wrist.linear());
    std::vector<double> out{ wrist.translation().x(), wrist.translation().y(), wrist.translation().z(), r.w(), r.x(),
        r.y(), r.z() };
    out.insert(out.end(), joints.begin(), joints.end());
    return out;
}

} // namespace

std::string writeDexGraspBench(const ObjectGrasps &object, const ExchangeHand &hand)
{
    const Hand &h = *hand.hand;
    const std::vector<std::string> names = postureJoints(h);
    const std::size_t width = 7 + names.size(), n = object.grasps.size();
    std::vector<double> pre, grasp, squeeze;
    std::vector<std::string> graspNames;
    for (const Grasp &g : object.grasps) {
        const JointValues preshape = preshapeJoints(g, h);
        const std::vector<GraspWaypoint> closing = closingPostures(g);
        const auto add = [&](std::vector<double> &to, const JointValues &joints) {
            const std::vector<double> q = qpos(g.wrist, postureValues(names, joints, preshape));
            to.insert(to.end(), q.begin(), q.end());
        };
        add(pre, preshape);
        add(grasp, closing.front().joints);
        add(squeeze, closing.back().joints);
        graspNames.push_back(g.name);
    }
    // One grasp: (7 + J,), as DexGraspBench's evaluation reads a file; several: (N, 7 + J).
    const std::vector<std::size_t> shape
        = n == 1 ? std::vector<std::size_t>{ width } : std::vector<std::size_t>{ n, width };
    pickle::Writer w;
    w.beginDict();
    w.key("obj_pose");
    w.array({ 7 }, { 0, 0, 0, 1, 0, 0, 0 });
    w.key("obj_scale");
    w.scalar(object.scale);
    w.key("obj_path");
    w.string(object.objectFile.string());
    w.key("pregrasp_qpos");
    w.array(shape, pre);
    w.key("grasp_qpos");
    w.array(shape, grasp);
    w.key("squeeze_qpos");
    w.array(shape, squeeze);
    // Graspwright's own keys, which DexGraspBench passes over: the qpos columns' joints, the
    // grasps' names and the hand's.
    w.key("joint_names");
    w.strings(names);
    w.key("grasp_names");
    w.strings(graspNames);
    w.key("hand");
    w.string(h.name);
    w.key("obj_name");
    w.string(object.object);
    w.endDict();
    return pickle::npyObjectFile(w.bytes());
}

ObjectGrasps readDexGraspBench(const std::filesystem::path &file, const ExchangeHand &hand)
{
    const Hand &h = *hand.hand;
    const pickle::Dict d = pickle::readNpyDict(readTextFile(file), file.string());
    ObjectGrasps out;
    out.object = d.string("obj_name", file.stem().string());
    out.objectFile = d.string("obj_path", "");
    out.scale = d.number("obj_scale", 1.0);
    const pickle::Array pre = d.array("pregrasp_qpos"), grasp = d.array("grasp_qpos"),
                        squeeze = d.array("squeeze_qpos");
    std::vector<std::string> names = d.strings("joint_names");
    if (names.empty())
        names = postureJoints(h);
    const std::size_t width = 7 + names.size();
    for (const pickle::Array *a : { &pre, &grasp, &squeeze })
        if (a->columns() != width || a->rows() != pre.rows())
            throw LoadError(file.string(),
                a->name + " has " + std::to_string(a->columns()) + " columns; hand '" + h.name + "' with "
                    + std::to_string(names.size()) + " joints needs 7 + " + std::to_string(names.size()));
    for (const std::string &n : names)
        if (const int j = h.model->jointIndex(n); j < 0 || h.model->joints()[j].qSize != 1)
            throw LoadError(file.string(), "joint '" + n + "' is no joint of hand '" + h.name + "' that moves");
    const std::vector<std::string> graspNames = d.strings("grasp_names");
    for (std::size_t i = 0; i < pre.rows(); ++i) {
        const auto wrist = [&](const pickle::Array &a) {
            const double *r = a.row(i);
            const Eigen::Quaterniond q(r[3], r[4], r[5], r[6]);
            if (std::abs(q.norm() - 1.0) > 1e-4)
                throw LoadError(
                    file.string(), a.name + " row " + std::to_string(i) + ": the wrist's quaternion is not a unit");
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.linear() = q.normalized().toRotationMatrix();
            t.translation() = Eigen::Vector3d(r[0], r[1], r[2]);
            return t;
        };
        const auto joints = [&](const pickle::Array &a) {
            JointValues out;
            for (std::size_t j = 0; j < names.size(); ++j)
                out[names[j]] = a.row(i)[7 + j];
            return out;
        };
        Grasp g;
        g.hand = h.name;
        g.name = i < graspNames.size() ? graspNames[i] : "grasp-" + std::to_string(i);
        g.wrist = wrist(grasp);
        g.joints = joints(squeeze);
        g.path = { { "preshape", 1.0, joints(pre), wrist(pre) }, { "grasp", 2.0, joints(grasp), g.wrist },
            { "squeeze", 2.3, g.joints, wrist(squeeze) } };
        g.provenance.method = "imported";
        g.provenance.note = "DexGraspBench grasp data from " + file.filename().string();
        out.grasps.push_back(std::move(g));
    }
    return out;
}

} // namespace gw::model::exchange::detail
