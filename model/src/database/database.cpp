#include "database/database_impl.h"

#include "model/core/atomic_file.h"
#include "model/core/errors.h"
#include "model/matching/descriptor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace gw::model {

namespace fs = std::filesystem;

float coveringRadius(double r)
{
    float f = static_cast<float>(r);
    if (double(f) < r)
        f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

double Database::Impl::distance(const float *a, const float *b, double limit) const
{
    const std::size_t n = std::size_t(dims);
    return componentDistance({ a, n }, { b, n }, header.weights, components, limit);
}

double Database::Impl::distance(const float *a, const float *b, std::span<double> parts, double limit) const
{
    const std::size_t n = std::size_t(dims);
    return componentDistance({ a, n }, { b, n }, header.weights, components, parts, limit);
}

// ---- the public API -----------------------------------------------------------------------------

Database::Database(std::unique_ptr<Impl> impl)
    : m_impl(std::move(impl))
{
}
Database::Database(Database &&) noexcept = default;
Database &Database::operator=(Database &&) noexcept = default;
Database::~Database() = default;

static fs::path rootFileOf(const fs::path &path, bool *folder)
{
    const std::string s = path.string();
    *folder = !(s.ends_with(".xml"));
    return *folder ? path / "index.xml" : path;
}

Database Database::create(
    const fs::path &path, const fs::path &handFile, const std::string &handName, DatabaseOptions options)
{
    if (options.leafCapacity < 2 || options.nodeCapacity < 2)
        throw std::invalid_argument("leaf and node capacities must be at least 2");
    if (options.fileHeight < 1)
        throw std::invalid_argument("fileHeight must be at least 1");
    const DescriptorMethod &method = descriptorMethod(options.descriptor);
    if (options.weights.empty())
        options.weights = method.defaultWeights();
    if (int(options.weights.size()) != method.dimensions())
        throw std::invalid_argument("metric weights: expected " + std::to_string(method.dimensions()) + ", got "
            + std::to_string(options.weights.size()));
    auto impl = std::make_unique<Impl>();
    impl->rootFile = fs::absolute(rootFileOf(path, &impl->folder)).lexically_normal();
    impl->folderPath = impl->rootFile.parent_path();
    impl->dims = method.dimensions();
    impl->components = method.components();
    DbHeader &h = impl->header;
    h.name = options.name;
    h.handName = handName;
    h.hand = fs::absolute(handFile).lexically_normal().lexically_relative(impl->folderPath).generic_string();
    h.descriptor = method.name();
    for (double w : options.weights) {
        if (!(w >= 0) || !std::isfinite(w))
            throw std::invalid_argument("metric weights must be finite and not negative");
        h.weights.push_back(float(w));
    }
    h.options = options;
    impl->rootDirty = true;
    impl->namesComplete = true;
    return Database(std::move(impl));
}

Database Database::open(const fs::path &path, std::size_t budget)
{
    auto impl = std::make_unique<Impl>();
    std::error_code ec;
    const bool isDir = fs::is_directory(path, ec);
    impl->folder = isDir;
    impl->rootFile = fs::absolute(isDir ? path / "index.xml" : path).lexically_normal();
    impl->folderPath = impl->rootFile.parent_path();
    impl->budget = budget;
    if (isDir) {
        // A save that a kill cut short after its commit point: finished as it planned.
        try {
            finishCommit(impl->folderPath / kCommitLog);
        } catch (const SaveError &e) {
            throw LoadError(impl->rootFile.string(), e.what());
        }
    }
    ParsedFile parsed = readDatabaseFile(impl->rootFile, impl->folderPath, 0, 1, &impl->header);
    const DbHeader &h = impl->header;
    try {
        const DescriptorMethod &method = descriptorMethod(h.descriptor);
        if (int(h.weights.size()) != method.dimensions())
            throw LoadError(impl->rootFile.string(), 1, 1,
                "the metric has " + std::to_string(h.weights.size()) + " weights; descriptor '" + h.descriptor
                    + "' has " + std::to_string(method.dimensions()) + " values.");
        impl->components = method.components();
    } catch (const std::invalid_argument &e) {
        throw LoadError(impl->rootFile.string(), e.what());
    }
    impl->dims = int(h.weights.size());
    impl->root = std::move(parsed.root);
    if (impl->root)
        impl->prepare(*impl->root, impl->rootFile);
    impl->rootSaved = true;
    // New subtree files are numbered after the highest one in the folder.
    if (fs::is_directory(impl->folderPath / "nodes", ec))
        for (const auto &f : fs::directory_iterator(impl->folderPath / "nodes", ec)) {
            const std::string stem = f.path().filename().string();
            impl->nextFile = std::max(impl->nextFile, std::atoi(stem.c_str()) + 1);
        }
    return Database(std::move(impl));
}

const fs::path &Database::rootFile() const
{
    return m_impl->rootFile;
}
fs::path Database::folder() const
{
    return m_impl->folderPath;
}
bool Database::isFolder() const
{
    return m_impl->folder;
}
const std::string &Database::name() const
{
    return m_impl->header.name;
}
fs::path Database::handFile() const
{
    return (m_impl->folderPath / m_impl->header.hand).lexically_normal();
}
const std::string &Database::handName() const
{
    return m_impl->header.handName;
}
const DatabaseOptions &Database::options() const
{
    return m_impl->header.options;
}
const std::vector<float> &Database::weights() const
{
    return m_impl->header.weights;
}
int Database::dimensions() const
{
    return m_impl->dims;
}

const std::vector<DescriptorComponent> &Database::components() const
{
    return m_impl->components;
}

std::vector<std::pair<std::string, std::string>> Database::metadata() const
{
    ReadLock lock(*m_impl);
    return m_impl->header.metadata;
}

void Database::setMetadata(const std::string &key, const std::string &value)
{
    WriteLock lock(*m_impl);
    auto &m = m_impl->header.metadata;
    auto it = std::find_if(m.begin(), m.end(), [&](const auto &p) { return p.first == key; });
    if (it == m.end())
        m.emplace_back(key, value);
    else
        it->second = value;
    std::sort(m.begin(), m.end());
    m_impl->rootDirty = true;
}

std::size_t Database::size() const
{
    ReadLock lock(*m_impl);
    return m_impl->root ? m_impl->root->count : 0;
}

std::optional<NodeInfo> Database::root() const
{
    ReadLock lock(*m_impl);
    if (!m_impl->root)
        return std::nullopt;
    return m_impl->info(*m_impl->root, {});
}

/// The node at `path` and the kids that own it (kept alive while the caller uses it).
static std::pair<DbNode *, std::shared_ptr<Kids>> nodeAt(const Database::Impl &impl, const NodePath &path)
{
    if (!impl.root)
        throw std::out_of_range("the database is empty");
    DbNode *n = impl.root.get();
    std::shared_ptr<Kids> owner;
    for (int i : path) {
        if (n->isLeaf())
            throw std::out_of_range("the path goes below a leaf");
        owner = impl.kids(*n);
        if (i < 0 || std::size_t(i) >= owner->children.size())
            throw std::out_of_range("no child " + std::to_string(i));
        n = owner->children[std::size_t(i)].get();
    }
    return { n, owner };
}

std::vector<NodeInfo> Database::children(const NodePath &branch) const
{
    ReadLock lock(*m_impl);
    auto [n, owner] = nodeAt(*m_impl, branch);
    if (n->isLeaf())
        throw std::out_of_range("a leaf has entries, not children");
    const std::shared_ptr<Kids> k = m_impl->kids(*n);
    std::vector<NodeInfo> out;
    for (std::size_t i = 0; i < k->children.size(); ++i) {
        NodePath p = branch;
        p.push_back(int(i));
        out.push_back(m_impl->info(*k->children[i], std::move(p)));
    }
    return out;
}

std::vector<DatabaseEntry> Database::entries(const NodePath &leaf) const
{
    ReadLock lock(*m_impl);
    auto [n, owner] = nodeAt(*m_impl, leaf);
    if (!n->isLeaf())
        throw std::out_of_range("a branch has children, not entries");
    return m_impl->kids(*n)->entries;
}

std::optional<DatabaseEntry> Database::find(const std::string &entryName) const
{
    ReadLock lock(*m_impl);
    if (!m_impl->root)
        return std::nullopt;
    m_impl->loadNameFilters();
    std::function<std::optional<DatabaseEntry>(DbNode &)> walk = [&](DbNode &n) -> std::optional<DatabaseEntry> {
        const std::shared_ptr<Kids> k = m_impl->kids(n);
        for (const DatabaseEntry &e : k->entries)
            if (e.name == entryName)
                return e;
        for (const auto &c : k->children)
            if (m_impl->mayHold(*c, entryName))
                if (auto e = walk(*c))
                    return e;
        return std::nullopt;
    };
    return walk(*m_impl->root);
}

bool Database::isDirty() const
{
    ReadLock lock(*m_impl);
    return m_impl->rootDirty || !m_impl->orphanFiles.empty();
}

void Database::save()
{
    WriteLock lock(*m_impl);
    Impl &impl = *m_impl;
    EditScope scope{ impl };
    impl.noEvict = true;
    const bool split = impl.folder && impl.root && impl.root->count > impl.header.options.splitEntries;
    const int fileHeight = impl.header.options.fileHeight;
    std::vector<DbNode *> written;
    StagedFiles staged;
    impl.loadNameFilters(); // the filters of files this save does not read
    // New nodes at fileHeight get files of their own; then every dirty subtree file is written, the
    // subtrees before the index that names them.
    std::function<void(DbNode &, bool)> walk = [&](DbNode &n, bool isRoot) {
        std::shared_ptr<Kids> k;
        {
            std::lock_guard l(impl.cacheMutex);
            k = n.kids;
        }
        if (!k)
            return; // not loaded: not changed
        if (split && !isRoot && n.href.empty() && n.height == fileHeight) {
            char name[32];
            std::snprintf(name, sizeof name, "nodes/%06d.gwdb.xml", impl.nextFile++);
            n.href = name;
            n.dirty = true;
            impl.namesDirty = true; // a new file needs its filter
            impl.rootDirty = true;  // its parent changes; parents of fileHeight nodes are in the index
            n.bytes = 0;
        }
        for (const auto &c : k->children)
            walk(*c, false);
        if (!n.href.empty() && n.dirty) {
            fs::create_directories((impl.folderPath / n.href).parent_path());
            std::string text;
            try {
                text = writeSubtree(n);
            } catch (const std::invalid_argument &e) {
                throw SaveError((impl.folderPath / n.href).string() + ": " + e.what());
            }
            staged.stage(impl.folderPath / n.href, text);
            written.push_back(&n);
        }
    };
    if (impl.root)
        walk(*impl.root, true);
    if (impl.rootDirty || !impl.rootSaved) {
        std::string text;
        try {
            text = writeDatabaseRoot(impl.header, impl.root.get());
        } catch (const std::invalid_argument &e) {
            throw SaveError(impl.rootFile.string() + ": " + e.what());
        }
        fs::create_directories(impl.rootFile.parent_path());
        staged.stage(impl.rootFile, text);
    }
    // The name filters, when a name changed (a grasp added to an entry changes none): written
    // with the rest, or gone when some subtree's names are not known.
    const bool names = impl.folder && impl.namesDirty && !staged.empty();
    std::optional<std::string> filters;
    if (names) {
        filters = impl.nameFilters();
        if (filters)
            staged.stage(impl.folderPath / "names.xml", *filters);
        else
            staged.stageRemoval(impl.folderPath / "names.xml");
    }
    for (const std::string &f : impl.orphanFiles)
        staged.stageRemoval(impl.folderPath / f);
    // Everything is written beside its file; only now is anything replaced. A folder database's
    // commit is one step through its log (StagedFiles::commit): a kill at any moment leaves the
    // files as they were or as they are now, and a refused file has left every file as it was.
    if (!staged.empty())
        staged.commit(impl.folder ? impl.folderPath / kCommitLog : fs::path());
    if (impl.rootDirty || !impl.rootSaved) {
        impl.rootDirty = false;
        impl.rootSaved = true;
    }
    impl.orphanFiles.clear();
    if (names)
        impl.nameFiltersSaved(filters.has_value());
    // Saved subtrees are clean again: the cache may evict them.
    std::lock_guard l(impl.cacheMutex);
    for (DbNode *n : written) {
        n->dirty = false;
        const std::size_t b = estimateBytes(*n->kids);
        impl.bytesUsed = impl.bytesUsed - n->bytes + b;
        n->bytes = b;
        if (!n->inLru) {
            impl.lru.push_front(n);
            n->lru = impl.lru.begin();
            n->inLru = true;
        }
    }
}

CacheStats Database::cacheStats() const
{
    ReadLock lock(*m_impl);
    std::lock_guard l(m_impl->cacheMutex);
    CacheStats s;
    s.bytesUsed = m_impl->bytesUsed;
    s.budget = m_impl->budget;
    s.loadedSubtrees = 0;
    s.evictions = m_impl->evictions;
    s.filesLoaded = m_impl->filesLoaded;
    std::function<void(const DbNode &)> walk = [&](const DbNode &n) {
        if (!n.kids)
            return;
        if (!n.href.empty()) {
            ++s.loadedSubtrees;
            s.dirtySubtrees += n.dirty;
        }
        for (const auto &c : n.kids->children)
            walk(*c);
    };
    if (m_impl->root)
        walk(*m_impl->root);
    return s;
}

void Database::setCacheBudget(std::size_t bytes)
{
    WriteLock lock(*m_impl);
    std::lock_guard l(m_impl->cacheMutex);
    m_impl->budget = bytes;
    m_impl->evictOverBudget(nullptr);
}

DatabaseStats Database::stats() const
{
    ReadLock lock(*m_impl);
    const Impl &impl = *m_impl;
    DatabaseStats s;
    std::error_code ec;
    s.files = 1;
    s.bytes = fs::file_size(impl.rootFile, ec);
    if (ec)
        s.bytes = 0;
    std::function<void(DbNode &, int)> walk = [&](DbNode &n, int depth) {
        s.depth = std::max(s.depth, depth);
        if (!n.href.empty()) {
            ++s.files;
            const auto b = fs::file_size(impl.folderPath / n.href, ec);
            s.bytes += ec ? 0 : b;
        }
        const std::shared_ptr<Kids> k = impl.kids(n);
        if (n.isLeaf()) {
            ++s.leaves;
            s.entries += k->entries.size();
            for (const DatabaseEntry &e : k->entries)
                s.grasps += e.grasps.size();
        } else {
            ++s.branches;
            for (const auto &c : k->children)
                walk(*c, depth + 1);
        }
    };
    if (impl.root)
        walk(*impl.root, 1);
    return s;
}

} // namespace gw::model
