// The compact library file. Layout (little-endian, blocks 8-byte aligned):
//   "GWLIB\0\0\1", then the header: u32 dims, u64 entries, u64 nodes, u64 offsets of the node,
//   descriptor, type-mask, record-offset and record blocks, then name, hand, hand file (relative to
//   the library's folder), descriptor method, the components (name, offset, size) and the weights;
//   nodes: {u32 leaf, u32 0, u64 begin, u64 end, f32 radius, f32 0, dims x f32 centre}, breadth
//   first from the root, a branch's children and a leaf's entries contiguous [begin, end);
//   descriptors: entries x dims f32, in the leaves' order; type masks: a byte per entry (1
//   fingertip, 2 whole-hand); record offsets: entries + 1 u64 into the record block.
#include "model/database/grasp_library.h"

#include "database/entry_binary.h"
#include "model/core/atomic_file.h"
#include "model/core/errors.h"
#include "model/matching/descriptor.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <queue>

namespace gw::model {

namespace {

namespace fs = std::filesystem;
constexpr char kMagic[8] = { 'G', 'W', 'L', 'I', 'B', '\0', '\0', '\1' };
constexpr std::size_t kNodeHeader = 32;

template <class T> void put(std::string &out, T v)
{
    out.append(reinterpret_cast<const char *>(&v), sizeof v);
}
void putString(std::string &out, const std::string &s)
{
    put<std::uint32_t>(out, std::uint32_t(s.size()));
    out += s;
}
void align(std::string &out)
{
    while (out.size() % 8)
        out += '\0';
}

std::uint8_t typeMask(const DatabaseEntry &e)
{
    std::uint8_t m = 0;
    for (const Grasp &g : e.grasps)
        m |= g.type == "whole-hand" ? 2 : g.type == "fingertip" ? 1 : 0;
    return m;
}

} // namespace

void exportLibrary(const Database &db, const fs::path &file)
{
    const std::size_t dims = std::size_t(db.dimensions());
    std::string nodes, descriptors, masks, offsets, records;
    std::size_t entries = 0, nodeCount = 0;
    // Breadth first: a branch's children get consecutive places after every node queued before them.
    std::deque<NodeInfo> queue;
    if (const std::optional<NodeInfo> root = db.root())
        queue.push_back(*root);
    std::size_t next = queue.size();
    while (!queue.empty()) {
        const NodeInfo n = queue.front();
        queue.pop_front();
        std::size_t begin = 0, end = 0;
        if (n.leaf) {
            begin = entries;
            for (const DatabaseEntry &e : db.entries(n.path)) {
                if (e.descriptor.size() != dims)
                    throw SaveError(file.string() + ": entry " + e.name + " has a descriptor of another size");
                descriptors.append(reinterpret_cast<const char *>(e.descriptor.data()), dims * sizeof(float));
                masks += char(typeMask(e));
                put<std::uint64_t>(offsets, records.size());
                binary::writeEntry(records, e);
                ++entries;
            }
            end = entries;
        } else {
            const std::vector<NodeInfo> kids = db.children(n.path);
            begin = next;
            end = next + kids.size();
            next = end;
            queue.insert(queue.end(), kids.begin(), kids.end());
        }
        put<std::uint32_t>(nodes, n.leaf ? 1 : 0);
        put<std::uint32_t>(nodes, 0);
        put<std::uint64_t>(nodes, begin);
        put<std::uint64_t>(nodes, end);
        // Rounded up, so the float radius covers what the double did.
        put<float>(nodes, std::nextafter(float(n.radius), INFINITY));
        put<float>(nodes, 0.0f);
        for (std::size_t d = 0; d < dims; ++d)
            put<float>(nodes, d < n.centre.size() ? n.centre[d] : 0.0f);
        ++nodeCount;
    }
    put<std::uint64_t>(offsets, records.size());

    std::string header;
    put<std::uint32_t>(header, std::uint32_t(dims));
    put<std::uint64_t>(header, entries);
    put<std::uint64_t>(header, nodeCount);
    const std::size_t offsetSlots = header.size();
    for (int i = 0; i < 5; ++i)
        put<std::uint64_t>(header, 0);
    putString(header, db.name());
    putString(header, db.handName());
    const fs::path folder = fs::absolute(file).parent_path();
    putString(header, fs::absolute(db.handFile()).lexically_normal().lexically_relative(folder).generic_string());
    putString(header, db.options().descriptor);
    put<std::uint32_t>(header, std::uint32_t(db.components().size()));
    for (const DescriptorComponent &c : db.components()) {
        putString(header, c.name);
        put<std::uint32_t>(header, std::uint32_t(c.offset));
        put<std::uint32_t>(header, std::uint32_t(c.size));
    }
    for (float w : db.weights())
        put<float>(header, w);

    std::string out(kMagic, 8);
    out += header;
    std::uint64_t at[5];
    for (std::string *block : { &nodes, &descriptors, &masks, &offsets, &records }) {
        align(out);
        at[block == &nodes              ? 0
                : block == &descriptors ? 1
                : block == &masks       ? 2
                : block == &offsets     ? 3
                                        : 4]
            = out.size();
        out += *block;
    }
    std::memcpy(out.data() + 8 + offsetSlots, at, sizeof at);
    writeFileAtomically(file, out);
}

struct GraspLibrary::Impl {
    fs::path file;
    const char *data = nullptr;
    std::size_t size = 0;
    std::size_t dims = 0, entries = 0, nodes = 0;
    std::uint64_t at[5] = {};
    std::string name, hand, handFile, descriptor;
    std::vector<DescriptorComponent> components;
    std::vector<float> weights;

    ~Impl()
    {
        if (data)
            ::munmap(const_cast<char *>(data), size);
    }
    [[noreturn]] void fail(const std::string &why) const { throw LoadError(file.string(), why); }

    std::size_t nodeBytes() const { return kNodeHeader + dims * sizeof(float); }
    const char *node(std::size_t i) const { return data + at[0] + i * nodeBytes(); }
    const float *centre(std::size_t i) const { return reinterpret_cast<const float *>(node(i) + kNodeHeader); }
    template <class T> T field(const char *p, std::size_t offset) const
    {
        T v;
        std::memcpy(&v, p + offset, sizeof v);
        return v;
    }
    const float *descriptorOf(std::size_t e) const { return reinterpret_cast<const float *>(data + at[1]) + e * dims; }
    std::string_view record(std::size_t e) const
    {
        const std::uint64_t b = field<std::uint64_t>(data + at[3], 8 * e),
                            f = field<std::uint64_t>(data + at[3], 8 * e + 8);
        if (b > f || f > size - at[4]) // at[4] <= size: checked at open
            fail("entry " + std::to_string(e) + "'s record lies outside the file");
        return { data + at[4] + b, std::size_t(f - b) };
    }
    std::string entryName(std::size_t e) const
    {
        const std::string_view r = record(e);
        std::uint32_t n = 0;
        if (r.size() >= 4)
            std::memcpy(&n, r.data(), 4);
        if (r.size() < 4 + std::size_t(n))
            fail("entry " + std::to_string(e) + "'s record is cut short");
        return std::string(r.substr(4, n));
    }
    DatabaseEntry entry(std::size_t e) const
    {
        try {
            DatabaseEntry out = binary::readEntry(record(e));
            out.descriptor.assign(descriptorOf(e), descriptorOf(e) + dims);
            return out;
        } catch (const std::runtime_error &x) {
            if (dynamic_cast<const LoadError *>(&x))
                throw;
            fail("entry " + std::to_string(e) + ": " + x.what());
        }
    }
    double distance(const float *a, const float *b) const
    {
        return componentDistance({ a, dims }, { b, dims }, weights, components);
    }
};

GraspLibrary::GraspLibrary(std::unique_ptr<Impl> impl)
    : m_impl(std::move(impl))
{
}
GraspLibrary::GraspLibrary(GraspLibrary &&) noexcept = default;
GraspLibrary &GraspLibrary::operator=(GraspLibrary &&) noexcept = default;
GraspLibrary::~GraspLibrary() = default;

GraspLibrary GraspLibrary::open(const fs::path &file)
{
    auto d = std::make_unique<Impl>();
    d->file = file;
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        d->fail(std::string("cannot open the file: ") + std::strerror(errno));
    struct stat st { };
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        d->fail("is not a regular file");
    }
    d->size = std::size_t(st.st_size);
    void *map = d->size >= 8 ? ::mmap(nullptr, d->size, PROT_READ, MAP_PRIVATE, fd, 0) : MAP_FAILED;
    ::close(fd);
    if (map == MAP_FAILED || std::memcmp(map, kMagic, 8) != 0) {
        if (map != MAP_FAILED)
            ::munmap(map, d->size);
        d->fail("is not a Graspwright library (graspwright db export-lib writes them)");
    }
    d->data = static_cast<const char *>(map);
    // The header, read with every length checked against the file.
    std::size_t p = 8;
    const auto take = [&](std::size_t n) {
        if (n > d->size - p)
            d->fail("the header is cut short");
        const char *at = d->data + p;
        p += n;
        return at;
    };
    const auto u32 = [&] { return std::size_t(d->field<std::uint32_t>(take(4), 0)); };
    const auto u64 = [&] { return d->field<std::uint64_t>(take(8), 0); };
    const auto str = [&] {
        const std::size_t n = u32();
        return std::string(take(n), n);
    };
    d->dims = u32();
    d->entries = std::size_t(u64());
    d->nodes = std::size_t(u64());
    for (std::uint64_t &a : d->at)
        a = u64();
    d->name = str();
    d->hand = str();
    d->handFile = str();
    d->descriptor = str();
    for (std::size_t i = 0, n = u32(); i < n; ++i) {
        DescriptorComponent c;
        c.name = str();
        const std::size_t offset = u32(), size = u32();
        if (offset > d->dims || size > d->dims - offset)
            d->fail("a descriptor component lies outside the descriptor");
        c.offset = int(offset);
        c.size = int(size);
        d->components.push_back(std::move(c));
    }
    for (std::size_t i = 0; i < d->dims; ++i)
        d->weights.push_back(d->field<float>(take(4), 0));
    // Each block is `count` items of `unit` bytes; compared by division, since the counts come from
    // the file and their products could pass the end of 64 bits (a fuzzer's file did).
    const std::size_t counts[5] = { d->nodes, d->entries, d->entries, d->entries, 0 };
    const std::size_t units[5] = { d->nodeBytes(), d->dims * 4, 1, 8, 0 };
    for (int b = 0; b < 5; ++b) {
        const std::size_t room = d->at[b] <= d->size ? d->size - d->at[b] : 0;
        // The record offsets' block holds one offset more than there are entries.
        const bool fits = units[b] == 0 || (b == 3 ? counts[b] < room / units[b] : counts[b] <= room / units[b]);
        if (d->at[b] % (b == 2 ? 1 : 4) || d->at[b] > d->size || !fits)
            d->fail("a block of the file lies outside it (cut short?)");
    }
    if (d->field<std::uint64_t>(d->data + d->at[3], 8 * d->entries) > d->size - d->at[4])
        d->fail("a block of the file lies outside it (cut short?)");
    for (std::size_t i = 0; i < d->nodes; ++i) {
        const std::uint64_t b = d->field<std::uint64_t>(d->node(i), 8), e = d->field<std::uint64_t>(d->node(i), 16);
        const bool leaf = d->field<std::uint32_t>(d->node(i), 0) != 0;
        if (b > e || e > (leaf ? d->entries : d->nodes) || (!leaf && b <= i))
            d->fail("node " + std::to_string(i) + " points outside the tree");
    }
    return GraspLibrary(std::move(d));
}

const std::string &GraspLibrary::name() const
{
    return m_impl->name;
}
const std::string &GraspLibrary::handName() const
{
    return m_impl->hand;
}
fs::path GraspLibrary::handFile() const
{
    return (fs::absolute(m_impl->file).parent_path() / m_impl->handFile).lexically_normal();
}
const std::string &GraspLibrary::descriptor() const
{
    return m_impl->descriptor;
}
const std::vector<DescriptorComponent> &GraspLibrary::components() const
{
    return m_impl->components;
}
std::size_t GraspLibrary::size() const
{
    return m_impl->entries;
}

std::size_t GraspLibrary::dimensions() const
{
    return m_impl->dims;
}

QueryResult GraspLibrary::query(const std::vector<float> &q, const QueryOptions &options) const
{
    const Impl &d = *m_impl;
    if (q.size() != d.dims)
        throw std::invalid_argument("the query has " + std::to_string(q.size()) + " values; the library's descriptors "
            + std::to_string(d.dims));
    QueryResult result;
    const std::size_t k = std::size_t(std::max(options.k, 0));
    const std::uint8_t want = options.type == "whole-hand" ? 2 : options.type == "fingertip" ? 1 : 0;
    // Best first by each node's bound (its centre's distance less its radius); the k best so far
    // by (distance, name), so that ties come out by name as the database gives them.
    struct Best {
        double distance;
        std::string name;
        std::size_t entry;
        bool operator<(const Best &o) const
        {
            return distance < o.distance || (distance == o.distance && name < o.name);
        }
    };
    std::vector<Best> best;
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    if (d.nodes && k)
        open.push({ 0.0, 0 });
    while (!open.empty()) {
        const auto [bound, n] = open.top();
        open.pop();
        if (best.size() == k && bound > best.back().distance)
            break;
        ++result.stats.visitedNodes;
        const char *node = d.node(n);
        const std::uint64_t begin = d.field<std::uint64_t>(node, 8), end = d.field<std::uint64_t>(node, 16);
        if (d.field<std::uint32_t>(node, 0) == 0) {
            for (std::uint64_t c = begin; c < end; ++c) {
                const double dc = d.distance(q.data(), d.centre(c));
                ++result.stats.distances;
                open.push({ std::max(bound, dc - double(d.field<float>(d.node(c), 24))), c });
            }
            continue;
        }
        for (std::uint64_t e = begin; e < end; ++e) {
            if (want && !(static_cast<std::uint8_t>(d.data[d.at[2] + e]) & want))
                continue;
            const double dist = d.distance(q.data(), d.descriptorOf(e));
            ++result.stats.distances;
            if (best.size() == k && dist > best.back().distance)
                continue;
            Best b{ dist, d.entryName(e), e };
            best.insert(std::upper_bound(best.begin(), best.end(), b), std::move(b));
            if (best.size() > k)
                best.pop_back();
        }
    }
    for (const Best &b : best) {
        QueryHit h;
        h.entry = d.entry(b.entry);
        h.distance = b.distance;
        h.components = componentDistances(q, h.entry.descriptor, d.weights, d.components);
        result.hits.push_back(std::move(h));
    }
    return result;
}

std::optional<DatabaseEntry> GraspLibrary::find(const std::string &entryName) const
{
    for (std::size_t e = 0; e < m_impl->entries; ++e)
        if (m_impl->entryName(e) == entryName)
            return m_impl->entry(e);
    return std::nullopt;
}

} // namespace gw::model
