// `db check` (Database::check): every file against the schema, every entry within the covering
// radii of the nodes above it, names unique and in their file's filter; and for a folder database
// the folder itself: subtree files no branch names (orphans), temporary files a stopped save left,
// subtree files that are symbolic links out of the folder, and a names.xml that cannot be used.
#include "database/database_impl.h"

#include "core/text_file.h"
#include "model/core/errors.h"
#include "model/io/xml_document.h"

#include <algorithm>
#include <functional>
#include <set>
#include <unordered_set>

namespace gw::model {

namespace fs = std::filesystem;

namespace {

/// The folder's own problems: what it holds that the tree does not name (`named`: the subtree
/// files' paths relative to it), or should not be there.
void auditFolder(const fs::path &folder, const std::set<std::string> &named, std::vector<std::string> &problems)
{
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path path = it->path();
        const std::string name = path.filename().string();
        const std::string relative = path.lexically_relative(folder).generic_string();
        if (const std::size_t tmp = name.rfind(".tmp-"); tmp != std::string::npos && tmp + 5 < name.size()
            && name.find_first_not_of("0123456789", tmp + 5) == std::string::npos)
            problems.push_back(path.string()
                + ": a temporary file a save left when it was stopped; the database does not use it: delete it.");
        else if (it->is_symlink(ec) && !insideFolder(path, folder))
            problems.push_back(path.string() + ": a symbolic link out of the database's folder (to "
                + fs::read_symlink(path, ec).string() + "); a database's files are its own.");
        else if (name.ends_with(".gwdb.xml") && !named.count(relative))
            problems.push_back(path.string()
                + ": an orphaned subtree file: no branch of the database names it, so its entries are not in the "
                  "database.");
    }
    // Without subtree files names.xml is never read: a broken one would go unseen.
    const fs::path names = folder / "names.xml";
    if (named.empty() && fs::exists(names, ec)) {
        std::vector<std::string> found;
        try {
            found = validateXml(readTextFile(names), names.string());
        } catch (const LoadError &e) {
            found.push_back(e.what());
        }
        problems.insert(problems.end(), found.begin(), found.end());
    }
}

} // namespace

std::vector<std::string> Database::check() const
{
    ReadLock lock(*m_impl);
    const Impl &impl = *m_impl;
    std::vector<std::string> problems;
    std::unordered_set<std::string> seen;
    std::set<std::string> named; // the subtree files the tree names, relative to the folder
    struct Bound {
        const float *centre;
        float radius;
        const std::vector<float> *radii; ///< per component, or empty
        std::string where;
    };
    std::vector<double> share(impl.components.size());
    // every entry below a node within its radius, and within each of its radii per component
    auto outside = [&](const Bound &b, const DatabaseEntry &e) -> std::string {
        auto over = [](double d, float r) { return d > double(r) * (1 + 1e-6) + 1e-6; };
        const double d = impl.distance(b.centre, e.descriptor.data(), share);
        if (over(d, b.radius))
            return b.where + "entry '" + e.name + "' lies " + std::to_string(d)
                + " from the centre, outside the covering radius " + std::to_string(b.radius) + ".";
        for (std::size_t c = 0; c < b.radii->size(); ++c)
            if (over(share[c], (*b.radii)[c]))
                return b.where + "entry '" + e.name + "' lies " + std::to_string(share[c])
                    + " from the centre in component '" + impl.components[c].name + "', outside its radius "
                    + std::to_string((*b.radii)[c]) + ".";
        return {};
    };
    std::vector<Bound> bounds;
    auto at = [](const std::string &file, const DbNode &n) {
        return file + ":" + std::to_string(n.line) + ":" + std::to_string(n.column) + ": ";
    };
    impl.loadNameFilters();
    if (!impl.filtersProblem.empty())
        problems.push_back(impl.filtersProblem);
    const DbNode *inFile = nullptr; // the external node whose file is being walked
    std::function<void(DbNode &, const std::string &)> walk = [&](DbNode &n, const std::string &file) {
        const DbNode *outer = inFile;
        if (!n.href.empty()) {
            inFile = &n;
            named.insert(fs::path(n.href).lexically_normal().generic_string());
        }
        std::shared_ptr<Kids> k;
        try {
            k = impl.kids(n);
        } catch (const LoadError &e) {
            problems.push_back(e.what());
            inFile = outer;
            return;
        }
        const std::string inner = n.href.empty() ? file : (impl.folderPath / n.href).string();
        bounds.push_back({ n.centre.data(), n.radius, &n.componentRadii, at(file, n) });
        for (const DatabaseEntry &e : k->entries) {
            if (!seen.insert(e.name).second)
                problems.push_back(at(inner, n) + "entry '" + e.name + "' appears twice in the database.");
            if (inFile && !impl.mayHold(*inFile, e.name))
                problems.push_back((impl.folderPath / "names.xml").string() + ": the filter of " + inFile->href
                    + " does not hold entry '" + e.name
                    + "': names.xml is out of date; delete it, and the next save that adds, renames or removes an "
                      "entry writes it anew.");
            for (const Bound &b : bounds)
                if (std::string problem = outside(b, e); !problem.empty()) {
                    problems.push_back(std::move(problem));
                    break;
                }
        }
        for (const auto &c : k->children)
            walk(*c, inner);
        bounds.pop_back();
        inFile = outer;
    };
    if (impl.root)
        walk(*impl.root, impl.rootFile.string());
    if (impl.folder) {
        // Files an unsaved edit has let go of are removed by the next save: not orphans yet.
        for (const std::string &f : impl.orphanFiles)
            named.insert(fs::path(f).lexically_normal().generic_string());
        auditFolder(impl.folderPath, named, problems);
    }
    return problems;
}

} // namespace gw::model
