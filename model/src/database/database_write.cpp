// Writing database files: deterministic (attributes in a fixed order, floats in their shortest
// round-trip form), so files diff well; and the memory estimate of loaded subtrees.
#include "database/database_tree.h"

#include "model/grasp/grasp_xml.h"
#include "model/io/xml_writer.h"
#include "model/kinematics/pose.h"

#include <charconv>
#include <cmath>

namespace gw::model {

namespace fs = std::filesystem;

std::string floatText(float value)
{
    if (value == 0.0f)
        return "0";
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
    return { buffer, r.ptr };
}

namespace {

std::string floatList(const std::vector<float> &values)
{
    std::string s;
    for (float v : values) {
        if (!s.empty())
            s += ' ';
        s += floatText(v);
    }
    return s;
}

void writeEntry(XmlWriter &w, const DatabaseEntry &e)
{
    w.startElement("object");
    w.attribute("name", e.name);
    if (!e.family.empty())
        w.attribute("family", e.family);
    w.attribute("descriptor", floatList(e.descriptor));
    if (!e.href.empty())
        w.attribute("href", e.href);
    if (e.shape) {
        w.startElement("shape");
        w.attribute("kind", shapeKindName(e.shape->kind));
        std::string size;
        for (double v : e.shape->size) { // (not "" + number: GCC 12 warns of a false overlap)
            if (!size.empty())
                size += ' ';
            size += XmlWriter::number(v);
        }
        w.attribute("size", size);
        writePlacement(w, e.shape->pose);
        w.endElement();
    }
    const SurfaceProperties &s = e.surface;
    const SurfaceProperties d;
    if (s.friction != d.friction || s.soft != d.soft || s.stiffness != d.stiffness || s.fragile != d.fragile) {
        w.startElement("surface");
        w.attribute("friction", s.friction);
        w.attribute("softness", s.soft ? "soft" : "rigid");
        if (s.soft || s.stiffness != 0)
            w.attribute("stiffness", s.stiffness);
        w.attribute("fragile", s.fragile ? "true" : "false");
        w.endElement();
    }
    if (e.mass) {
        w.startElement("mass");
        w.attribute("value", *e.mass);
        w.endElement();
    }
    for (const Grasp &g : e.grasps)
        writeGrasp(w, g);
    w.endElement();
}

void writeNode(XmlWriter &w, const DbNode &n)
{
    w.startElement(n.isLeaf() ? "leaf" : "branch");
    w.attribute("centre", floatList(n.centre));
    w.attribute("radius", floatText(n.radius));
    if (!n.componentRadii.empty())
        w.attribute("radii", floatList(n.componentRadii));
    w.attribute("entries", std::to_string(n.count));
    if (!n.family.empty())
        w.attribute("family", n.family);
    if (!n.shape.empty())
        w.attribute("shape", n.shape);
    if (n.minSize)
        w.attribute("minSize", *n.minSize);
    if (n.maxSize)
        w.attribute("maxSize", *n.maxSize);
    if (!n.href.empty()) {
        w.attribute("href", n.href);
    } else if (n.isLeaf()) {
        for (const DatabaseEntry &e : n.kids->entries)
            writeEntry(w, e);
    } else {
        for (const auto &c : n.kids->children)
            writeNode(w, *c);
    }
    w.endElement();
}

std::size_t stringBytes(const std::string &s)
{
    return s.capacity() > 15 ? s.capacity() + 32 : 0;
}

std::size_t graspBytes(const Grasp &g)
{
    constexpr std::size_t mapNode = 96;
    std::size_t b = sizeof(Grasp) + stringBytes(g.name) + stringBytes(g.hand) + stringBytes(g.preshape)
        + stringBytes(g.algorithm) + stringBytes(g.provenance.note) + stringBytes(g.provenance.author)
        + stringBytes(g.provenance.time);
    b += g.joints.size() * mapNode + g.parameters.size() * (mapNode + 32);
    for (const GraspWaypoint &w : g.path)
        b += sizeof(GraspWaypoint) + w.joints.size() * mapNode + 32;
    b += g.contacts.size() * (sizeof(GraspContact) + 32);
    if (g.validation) {
        b += g.validation->drift.size() * sizeof(DriftSample);
        for (const StudyRecord &s : g.validation->studies)
            b += sizeof(StudyRecord) + stringBytes(s.name) + stringBytes(s.time)
                + s.trials.size() * (sizeof(StudyTrialRecord) + 16);
    }
    return b;
}

} // namespace

std::size_t estimateBytes(const Kids &kids)
{
    std::size_t b = sizeof(Kids) + 64 + kids.search.bytes();
    for (const auto &c : kids.children) {
        b += sizeof(DbNode) + 32 + c->centre.capacity() * sizeof(float) + 32 + stringBytes(c->href)
            + stringBytes(c->family);
        if (c->kids && c->href.empty())
            b += estimateBytes(*c->kids);
    }
    for (const DatabaseEntry &e : kids.entries) {
        b += sizeof(DatabaseEntry) + stringBytes(e.name) + stringBytes(e.family) + stringBytes(e.href)
            + e.descriptor.capacity() * sizeof(float) + 32;
        if (e.shape)
            b += e.shape->size.capacity() * sizeof(double) + 32;
        for (const Grasp &g : e.grasps)
            b += graspBytes(g);
    }
    return b;
}

std::string writeDatabaseRoot(const DbHeader &h, const DbNode *root)
{
    XmlWriter w;
    w.startElement("database");
    w.attribute("xmlns", kXmlNamespace);
    w.attribute("version", kGraspFormatVersion);
    if (!h.name.empty())
        w.attribute("name", h.name);
    w.attribute("hand", h.hand);
    if (!h.handName.empty())
        w.attribute("handName", h.handName);
    w.attribute("leafCapacity", std::to_string(h.options.leafCapacity));
    w.attribute("nodeCapacity", std::to_string(h.options.nodeCapacity));
    w.attribute("splitEntries", std::to_string(h.options.splitEntries));
    w.attribute("fileHeight", std::to_string(h.options.fileHeight));
    w.startElement("metric");
    w.attribute("descriptor", h.descriptor);
    w.attribute("weights", floatList(h.weights));
    w.endElement();
    for (const auto &[k, v] : h.metadata) {
        w.startElement("meta");
        w.attribute("name", k);
        w.attribute("value", v);
        w.endElement();
    }
    if (root)
        writeNode(w, *root);
    w.endElement();
    return w.finish();
}

std::string writeSubtree(const DbNode &node)
{
    XmlWriter w;
    w.startElement("subtree");
    w.attribute("xmlns", kXmlNamespace);
    w.attribute("version", kGraspFormatVersion);
    for (const auto &c : node.kids->children)
        writeNode(w, *c);
    w.endElement();
    return w.finish();
}

} // namespace gw::model
