#include "model/bodies/mount.h"

#include <set>
#include <stdexcept>

namespace gw::model {

Hand mountOnArm(const KinematicModel &arm, const std::string &flange, const Hand &hand, const Eigen::Isometry3d &offset)
{
    const int flangeLink = arm.linkIndex(flange);
    if (flangeLink < 0)
        throw std::invalid_argument("the arm '" + arm.name + "' has no link '" + flange + "' to mount the hand on");
    const KinematicModel &h = *hand.model;
    std::set<std::string> armNames;
    for (const Link &l : arm.links())
        armNames.insert(l.name);
    for (const Joint &j : arm.joints())
        armNames.insert(j.name);
    auto rename = [&](const std::string &n) { return armNames.count(n) ? "hand/" + n : n; };

    auto combined = std::make_shared<KinematicModel>();
    combined->name = arm.name + "+" + h.name;
    const int linkShift = static_cast<int>(arm.links().size());
    const int jointShift = static_cast<int>(arm.joints().size()) + 1;
    for (const Link &l : arm.links())
        combined->addLink(l);
    for (Link l : h.links()) {
        l.name = rename(l.name);
        combined->addLink(std::move(l));
    }
    for (const Joint &j : arm.joints())
        combined->addJoint(j);
    Joint mount;
    mount.name = rename(flange + "_to_" + h.links()[h.rootLink()].name);
    mount.type = JointType::Fixed;
    mount.parentLink = flangeLink;
    mount.childLink = h.rootLink() + linkShift;
    mount.origin = offset;
    combined->addJoint(mount);
    for (Joint j : h.joints()) {
        j.name = rename(j.name);
        j.parentLink += linkShift;
        j.childLink += linkShift;
        if (j.mimic)
            j.mimic->joint += jointShift;
        combined->addJoint(std::move(j));
    }
    combined->finalize();

    Hand out = hand;
    out.model = combined;
    out.palmLink = hand.palmLink + linkShift;
    for (Finger &f : out.fingers) {
        f.tipLink += linkShift;
        for (int &j : f.chain)
            j += jointShift;
    }
    for (Preshape &p : out.preshapes) {
        std::map<std::string, double> renamed;
        for (const auto &[joint, value] : p.joints)
            renamed[rename(joint)] = value;
        p.joints = std::move(renamed);
    }
    return out;
}

} // namespace gw::model
