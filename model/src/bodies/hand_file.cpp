// The hand description file (.gwhand.xml): which links are the palm and the fingertips, their
// contact points, weights and strengths, and the named preshapes, over a URDF.
#include "model/bodies/hand.h"

#include "bodies/hand_detection.h"
#include "io/xml_values.h"
#include "model/core/errors.h"
#include "model/io/xml_document.h"
#include "model/io/xml_writer.h"

#include <algorithm>

namespace gw::model {

namespace fs = std::filesystem;

Hand loadHand(const fs::path &file, const PackagePath &packages)
{
    if (!file.string().ends_with(".gwhand.xml"))
        return detectHand(importUrdf(file, packages), file);

    const XmlElement root = readXmlFile(file);
    const std::string where = file.string();
    if (root.name != "handDescription")
        throw LoadError(
            where, root.line, root.column, "expected a <handDescription> document, found <" + root.name + ">.");
    const fs::path urdf = (fs::absolute(file).parent_path() / *root.attribute("urdf")).lexically_normal();
    Hand hand = detectHand(importUrdf(urdf, packages), urdf);
    hand.descriptionFile = fs::absolute(file).lexically_normal();
    if (const std::string *name = root.attribute("name"))
        hand.name = *name;
    const KinematicModel &m = *hand.model;

    auto linkNamed = [&](const XmlElement &e, const char *attribute) {
        const std::string &name = *e.attribute(attribute);
        const int l = m.linkIndex(name);
        if (l < 0)
            throw LoadError(where, e.line, e.column, "the URDF has no link '" + name + "'.");
        return l;
    };
    if (root.attribute("palm"))
        hand.palmLink = linkNamed(root, "palm");

    std::vector<Finger> fingers;
    std::vector<bool> explicitNormal;
    for (const XmlElement &e : root.children) {
        if (e.name == "finger") {
            Finger f;
            f.name = *e.attribute("name");
            f.tipLink = linkNamed(e, "tip");
            f.chain = detail::chainBetween(m, hand.palmLink, f.tipLink);
            if (f.chain.empty())
                throw LoadError(where, e.line, e.column,
                    "finger '" + f.name + "': link '" + *e.attribute("tip") + "' is not below the palm '"
                        + m.links()[hand.palmLink].name + "'.");
            f.thumb = xml::boolean(e.attribute("thumb"), false);
            f.weight = xml::number(e.attribute("weight"), 1.0);
            f.maxForce = xml::number(e.attribute("maxForce"), 10.0);
            f.contactPoint = detail::farEnd(m.links()[f.tipLink]);
            explicitNormal.push_back(false);
            if (const XmlElement *contact = e.child("contact")) {
                if (contact->attribute("xyz"))
                    f.contactPoint = xml::vector3(contact->attribute("xyz"));
                if (contact->attribute("normal")) {
                    const Eigen::Vector3d n = xml::vector3(contact->attribute("normal"));
                    if (n.norm() < 1e-9)
                        throw LoadError(where, contact->line, contact->column,
                            "finger '" + f.name + "': the contact normal has no length.");
                    f.contactNormal = n.normalized();
                    explicitNormal.back() = true;
                }
            }
            fingers.push_back(std::move(f));
        } else if (e.name == "preshape") {
            Preshape p{ *e.attribute("name"), {} };
            for (const XmlElement &j : e.children) {
                const std::string &joint = *j.attribute("name");
                const int index = m.jointIndex(joint);
                if (index < 0 || m.joints()[index].qSize != 1)
                    throw LoadError(where, j.line, j.column,
                        "preshape '" + p.name + "': the hand has no actuated joint '" + joint + "'.");
                p.joints[joint] = xml::number(j.attribute("value"), 0.0);
            }
            auto same = std::find_if(
                hand.preshapes.begin(), hand.preshapes.end(), [&](const Preshape &o) { return o.name == p.name; });
            if (same != hand.preshapes.end())
                *same = std::move(p);
            else
                hand.preshapes.push_back(std::move(p));
        }
    }
    if (!fingers.empty()) {
        hand.fingers = std::move(fingers);
        // Fingers described without a normal get the estimate for the described fingers.
        Hand estimate = hand;
        detail::estimateNormals(estimate);
        for (std::size_t i = 0; i < hand.fingers.size(); ++i)
            if (!explicitNormal[i])
                hand.fingers[i].contactNormal = estimate.fingers[i].contactNormal;
    }
    return hand;
}

std::string writeHandDescription(const Hand &hand, const fs::path &descriptionFile)
{
    const fs::path folder = fs::absolute(descriptionFile).lexically_normal().parent_path();
    const KinematicModel &m = *hand.model;
    XmlWriter w;
    w.startElement("handDescription");
    w.attribute("xmlns", kXmlNamespace);
    w.attribute("version", "1");
    w.attribute("name", hand.name);
    w.attribute("urdf", fs::absolute(hand.urdfFile).lexically_normal().lexically_relative(folder).generic_string());
    w.attribute("palm", m.links()[hand.palmLink].name);
    for (const Finger &f : hand.fingers) {
        w.startElement("finger");
        w.attribute("name", f.name);
        w.attribute("tip", m.links()[f.tipLink].name);
        if (f.thumb)
            w.attribute("thumb", "true");
        w.attribute("weight", f.weight);
        w.attribute("maxForce", f.maxForce);
        w.startElement("contact");
        w.attribute("xyz", f.contactPoint);
        w.attribute("normal", f.contactNormal);
        w.endElement();
        w.endElement();
    }
    for (const Preshape &p : hand.preshapes) {
        w.startElement("preshape");
        w.attribute("name", p.name);
        for (const auto &[joint, value] : p.joints) {
            w.startElement("joint");
            w.attribute("name", joint);
            w.attribute("value", value);
            w.endElement();
        }
        w.endElement();
    }
    w.endElement();
    return w.finish();
}

} // namespace gw::model
