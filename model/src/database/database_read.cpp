// Reading database files: a streaming SAX2 sink that builds the tree's nodes directly (no element
// tree for a whole file), validated against the schema as it goes.
#include "database/database_tree.h"

#include "core/text_file.h"
#include "io/xml_sax.h"
#include "io/xml_values.h"
#include "model/core/errors.h"
#include "model/grasp/grasp_xml.h"
#include "model/kinematics/pose.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace gw::model {

namespace fs = std::filesystem;

namespace {

/// The deepest nesting of branches a file may have (a tree of a billion entries with the smallest
/// branches is 30 levels deep).
constexpr int kMaxNodeDepth = 64;

std::vector<float> floats(const std::string &text)
{
    std::vector<float> out;
    const char *p = text.c_str();
    char *end = nullptr;
    for (;;) {
        const float v = std::strtof(p, &end);
        if (end == p)
            break;
        out.push_back(v);
        p = end;
    }
    return out;
}

const std::string *find(const detail::XmlSink::Attributes &attributes, std::string_view key)
{
    for (const auto &[k, v] : attributes)
        if (k == key)
            return &v;
    return nullptr;
}

class DatabaseSink : public detail::XmlSink {
public:
    DatabaseSink(std::string file, fs::path folder, int dims, int fileHeight, DbHeader *header)
        : m_file(std::move(file))
        , m_folder(std::move(folder))
        , m_dims(dims)
        , m_fileHeight(fileHeight)
        , m_header(header)
    {
    }

    ParsedFile result;

    void startElement(std::string &name, Attributes &a, int line, int column) override
    {
        m_line = line;
        m_column = column;
        if (m_graspDepth > 0) { // inside a <grasp>: collect the element for readGrasp()
            XmlElement e{ std::move(name), std::move(a), {}, line, column, {} };
            m_graspStack.push_back(std::move(e));
            ++m_graspDepth;
            m_kinds.push_back(Kind::Grasp);
            return;
        }
        if (m_kinds.empty()) {
            startRoot(name, a);
            return;
        }
        if (name == "metric")
            metric(a);
        else if (name == "meta") {
            if (m_header)
                m_header->metadata.emplace_back(*find(a, "name"), *find(a, "value"));
        } else if (name == "branch" || name == "leaf")
            startNode(name == "leaf", a);
        else if (name == "object")
            startEntry(a);
        else if (name == "shape")
            shape(a);
        else if (name == "surface")
            surface(a);
        else if (name == "mass")
            m_entry.mass = xml::number(find(a, "value"), 0.0);
        else if (name == "grasp") {
            m_graspStack.push_back(XmlElement{ std::move(name), std::move(a), {}, line, column, {} });
            m_graspDepth = 1;
            m_kinds.push_back(Kind::Grasp);
            return;
        }
        m_kinds.push_back(kindOf(name));
    }

    void endElement(std::string &text) override
    {
        const Kind kind = m_kinds.back();
        m_kinds.pop_back();
        if (kind == Kind::Grasp) {
            XmlElement e = std::move(m_graspStack.back());
            e.text = std::move(text);
            m_graspStack.pop_back();
            --m_graspDepth;
            if (m_graspStack.empty())
                m_entry.grasps.push_back(readGrasp(e, m_file));
            else
                m_graspStack.back().children.push_back(std::move(e));
            return;
        }
        if (kind == Kind::Node)
            endNode();
        else if (kind == Kind::Entry)
            endEntry();
        else if (kind == Kind::Root && m_isSubtree)
            endSubtree();
    }

private:
    enum class Kind { Root, Node, Entry, Grasp, Other };

    static Kind kindOf(const std::string &name)
    {
        if (name == "branch" || name == "leaf")
            return Kind::Node;
        if (name == "object")
            return Kind::Entry;
        return Kind::Other;
    }

    [[noreturn]] void fail(int line, int column, const std::string &sentence) const
    {
        throw LoadError(m_file, line, column, sentence);
    }
    [[noreturn]] void fail(const std::string &sentence) const { fail(m_line, m_column, sentence); }

    void startRoot(const std::string &name, const Attributes &a)
    {
        m_kinds.push_back(Kind::Root);
        if (name == "subtree") {
            if (m_header)
                fail("expected a <database> document, found <subtree>; open the database's index.xml.");
            m_isSubtree = true;
            m_subtree = std::make_shared<Kids>();
            return;
        }
        if (name != "database")
            fail("expected a <database> document, found <" + name + ">.");
        if (!m_header)
            fail("expected a <subtree> document, found <database>.");
        DbHeader &h = *m_header;
        auto text = [&](const char *key) { return find(a, key) ? *find(a, key) : std::string(); };
        h.name = text("name");
        h.hand = text("hand");
        h.handName = text("handName");
        h.options.name = h.name;
        h.options.leafCapacity = std::stoi(*find(a, "leafCapacity"));
        h.options.nodeCapacity = std::stoi(*find(a, "nodeCapacity"));
        h.options.splitEntries = std::stoull(*find(a, "splitEntries"));
        h.options.fileHeight = std::stoi(*find(a, "fileHeight"));
        m_fileHeight = h.options.fileHeight;
    }

    void metric(const Attributes &a)
    {
        m_header->descriptor = *find(a, "descriptor");
        m_header->options.descriptor = m_header->descriptor;
        m_header->weights = floats(*find(a, "weights"));
        if (m_dims <= 0)
            m_dims = int(m_header->weights.size());
        for (float w : m_header->weights)
            if (w < 0)
                fail("metric weights must not be negative.");
    }

    void checkKey(const std::vector<float> &v, const char *what)
    {
        if (int(v.size()) != m_dims)
            fail(std::string(what) + " has " + std::to_string(v.size()) + " values; the database's descriptor has "
                + std::to_string(m_dims) + ".");
        for (float x : v)
            if (!std::isfinite(x))
                fail(std::string(what) + " has a value too large for a descriptor.");
    }

    void startNode(bool leaf, const Attributes &a)
    {
        if (int(m_nodes.size()) >= kMaxNodeDepth)
            fail("branches nest deeper than " + std::to_string(kMaxNodeDepth) + " levels.");
        auto node = std::make_unique<DbNode>();
        node->line = m_line;
        node->column = m_column;
        node->centre = floats(*find(a, "centre"));
        checkKey(node->centre, "the centre");
        const double r = std::strtod(find(a, "radius")->c_str(), nullptr);
        node->radius = static_cast<float>(r);
        if (!std::isfinite(node->radius))
            fail("the radius is too large.");
        if (const std::string *v = find(a, "radii")) {
            node->componentRadii = floats(*v);
            for (float r : node->componentRadii)
                if (!std::isfinite(r))
                    fail("the radii have a value too large for a radius.");
        }
        node->count = std::stoull(*find(a, "entries"));
        if (const std::string *v = find(a, "family"))
            node->family = *v;
        if (const std::string *v = find(a, "shape"))
            node->shape = *v;
        if (const std::string *v = find(a, "minSize"))
            node->minSize = std::strtod(v->c_str(), nullptr);
        if (const std::string *v = find(a, "maxSize"))
            node->maxSize = std::strtod(v->c_str(), nullptr);
        if (const std::string *v = find(a, "href")) {
            const fs::path href(*v);
            if (href.is_absolute() || v->find("..") != std::string::npos || v->find(':') != std::string::npos)
                fail("href '" + *v + "' must name a file inside the database's folder.");
            node->href = *v;
            node->height = m_fileHeight;
        } else {
            node->kids = std::make_shared<Kids>();
            node->height = leaf ? 0 : -1; // a branch's height comes from its children
        }
        DbNode *raw = node.get();
        if (!m_nodes.empty()) {
            if (!m_nodes.back()->href.empty())
                fail("a branch with an href has its children in that file, not here.");
            m_nodes.back()->kids->children.push_back(std::move(node));
        } else if (m_isSubtree)
            m_subtree->children.push_back(std::move(node));
        else {
            if (result.root)
                fail("a database has one root node.");
            result.root = std::move(node);
        }
        m_nodes.push_back(raw);
    }

    /// Checks what the schema cannot: heights, counts, children of an external branch.
    void endNode()
    {
        DbNode &n = *m_nodes.back();
        m_nodes.pop_back();
        if (!n.href.empty()) {
            return;
        }
        std::size_t count = 0;
        if (n.height == 0) {
            count = n.kids->entries.size();
        } else {
            if (n.kids->children.empty())
                fail(n.line, n.column, "a branch needs children or an href.");
            const int h = n.kids->children.front()->height;
            for (const auto &c : n.kids->children) {
                if (c->height != h)
                    fail(c->line, c->column,
                        "the tree is not balanced: this node is at height " + std::to_string(c->height)
                            + " and its first sibling at " + std::to_string(h) + ".");
                count += c->count;
            }
            n.height = h + 1;
        }
        if (count != n.count)
            fail(n.line, n.column,
                "the node says it holds " + std::to_string(n.count) + " entries but holds " + std::to_string(count)
                    + ".");
    }

    void endSubtree()
    {
        if (m_subtree->children.empty())
            fail(1, 1, "a subtree file holds no nodes.");
        const int h = m_subtree->children.front()->height;
        std::size_t count = 0;
        for (const auto &c : m_subtree->children) {
            if (c->height != h)
                fail(c->line, c->column,
                    "the tree is not balanced: this node is at height " + std::to_string(c->height)
                        + " and its first sibling at " + std::to_string(h) + ".");
            count += c->count;
        }
        result.kids = m_subtree;
        result.height = h + 1;
        result.count = count;
    }

    void startEntry(const Attributes &a)
    {
        if (m_nodes.empty() || m_nodes.back()->height != 0)
            fail("an <object> belongs in a <leaf>.");
        m_entry = DatabaseEntry{};
        m_entryLine = m_line;
        m_entryColumn = m_column;
        m_entry.name = *find(a, "name");
        if (const std::string *v = find(a, "family"))
            m_entry.family = *v;
        if (const std::string *v = find(a, "href"))
            m_entry.href = *v;
        m_entry.descriptor = floats(*find(a, "descriptor"));
        checkKey(m_entry.descriptor, "the descriptor");
    }

    void endEntry()
    {
        if (m_entry.href.empty() && !m_entry.shape)
            fail(m_entryLine, m_entryColumn, "object '" + m_entry.name + "' needs an href or a <shape>.");
        m_nodes.back()->kids->entries.push_back(std::move(m_entry));
    }

    void shape(const Attributes &a)
    {
        ParametricShape s;
        s.kind = *shapeKindFromName(*find(a, "kind")); // the schema's enumeration
        const std::string &size = *find(a, "size");
        const char *p = size.c_str();
        for (char *end = nullptr;; p = end) {
            const double v = std::strtod(p, &end);
            if (end == p)
                break;
            s.size.push_back(v);
        }
        if (int(s.size.size()) != shapeSizeCount(s.kind))
            fail("a " + std::string(shapeKindName(s.kind)) + " takes " + std::to_string(shapeSizeCount(s.kind))
                + " sizes, not " + std::to_string(s.size.size()) + ".");
        for (double v : s.size)
            if (!(v > 0))
                fail("shape sizes must be positive.");
        XmlElement e{ "shape", a, {}, m_line, m_column, {} };
        s.pose = readPlacement(e, m_file);
        m_entry.shape = std::move(s);
    }

    void surface(const Attributes &a)
    {
        SurfaceProperties &s = m_entry.surface;
        s.friction = xml::number(find(a, "friction"), s.friction);
        s.soft = find(a, "softness") && *find(a, "softness") == "soft";
        s.stiffness = xml::number(find(a, "stiffness"), 0.0);
        s.fragile = xml::boolean(find(a, "fragile"), false);
        if (s.soft && s.stiffness <= 0)
            fail("a soft surface needs a stiffness in N/m.");
    }

    std::string m_file;
    fs::path m_folder;
    int m_dims;
    int m_fileHeight;
    DbHeader *m_header;
    int m_line = 0, m_column = 0;
    std::vector<Kind> m_kinds;
    std::vector<DbNode *> m_nodes;
    bool m_isSubtree = false;
    std::shared_ptr<Kids> m_subtree;
    DatabaseEntry m_entry;
    int m_entryLine = 0, m_entryColumn = 0;
    int m_graspDepth = 0;
    std::vector<XmlElement> m_graspStack;
};

} // namespace

bool insideFolder(const fs::path &file, const fs::path &folder)
{
    std::error_code ec;
    const fs::path f = fs::weakly_canonical(file, ec), d = fs::weakly_canonical(folder, ec);
    return std::mismatch(d.begin(), d.end(), f.begin(), f.end()).first == d.end();
}

ParsedFile readDatabaseFile(const fs::path &file, const fs::path &folder, int dims, int fileHeight, DbHeader *header)
{
    if (!header && !folder.empty() && !insideFolder(file, folder)) {
        std::error_code ec;
        throw LoadError(file.string(),
            "a symbolic link out of the database's folder (to " + fs::read_symlink(file, ec).string()
                + "): a database reads only its own files.");
    }
    const std::string content = readTextFile(file);
    DatabaseSink sink(file.string(), folder, dims, fileHeight, header);
    const auto problems = detail::parseXmlInto(content, file.string(), false, &sink);
    if (!problems.empty())
        throw LoadError(file.string(), problems.front().line, problems.front().column, problems.front().message);
    if (header && header->weights.empty())
        throw LoadError(file.string(), 1, 1, "the database has no metric.");
    return std::move(sink.result);
}

} // namespace gw::model
