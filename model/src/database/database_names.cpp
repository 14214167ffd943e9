// Name filters of a folder database (names.xml): a Bloom filter of entry names per subtree file, so
// that finding an entry by name, or checking a new name is free, reads only the files that may hold
// it instead of every file.
#include "database/database_impl.h"

#include "core/text_file.h"
#include "io/xml_sax.h"
#include "model/core/atomic_file.h"
#include "model/core/errors.h"
#include "model/io/xml_document.h"
#include "model/io/xml_writer.h"

#include <charconv>
#include <functional>
#include <unordered_map>

namespace gw::model {

namespace fs = std::filesystem;

namespace {

constexpr const char *kNamesFile = "names.xml";

std::uint64_t fnv1a(std::string_view text)
{
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::uint64_t mix(std::uint64_t x) // splitmix64's finaliser
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/// Calls `bit(i)` for each of the filter's bit positions of `name` (double hashing).
template <typename F> bool forEachBit(const NameFilter &f, std::string_view name, F &&bit)
{
    const std::uint64_t bits = 64 * f.words.size(), h1 = fnv1a(name), h2 = mix(h1) | 1;
    for (int i = 0; i < f.hashes; ++i)
        if (!bit((h1 + std::uint64_t(i) * h2) % bits))
            return false;
    return true;
}

/// The external nodes below `node` that the root file names (inline nodes only are walked).
void collectExternals(DbNode &node, std::unordered_map<std::string, DbNode *> &out)
{
    if (!node.href.empty()) {
        out.emplace(node.href, &node);
        return;
    }
    if (node.kids)
        for (const auto &c : node.kids->children)
            collectExternals(*c, out);
}

/// Every name in `kids` and the inline nodes below; false when an external node is below (its
/// names are in another file).
bool collectNames(const Kids &kids, std::vector<std::string_view> &out)
{
    for (const DatabaseEntry &e : kids.entries)
        out.push_back(e.name);
    for (const auto &c : kids.children)
        if (!c->href.empty() || !c->kids || !collectNames(*c->kids, out))
            return false;
    return true;
}

struct FileFilter {
    std::string href;
    NameFilter filter;
};

class NamesSink : public detail::XmlSink {
public:
    explicit NamesSink(std::string file)
        : m_file(std::move(file))
    {
    }
    std::vector<FileFilter> filters;
    std::size_t entries = 0;

    void startElement(std::string &name, Attributes &a, int line, int column) override
    {
        auto get = [&](const char *key) -> std::string & {
            for (auto &[k, v] : a)
                if (k == key)
                    return v;
            throw LoadError(m_file, line, column, std::string("no ") + key + "."); // the schema requires it
        };
        if (name == "nameFilters") {
            entries = std::stoull(get("entries"));
            return;
        }
        FileFilter f;
        f.href = std::move(get("href"));
        f.filter.entries = std::stoull(get("entries"));
        f.filter.hashes = std::stoi(get("hashes"));
        const std::string &hex = get("bits"); // 16 digits a word, by the schema's pattern
        for (std::size_t i = 0; i + 16 <= hex.size(); i += 16) {
            std::uint64_t w = 0;
            std::from_chars(hex.data() + i, hex.data() + i + 16, w, 16);
            f.filter.words.push_back(w);
        }
        filters.push_back(std::move(f));
    }
    void endElement(std::string &) override { }

private:
    std::string m_file;
};

} // namespace

NameFilter NameFilter::sizedFor(std::size_t names)
{
    NameFilter f;
    f.words.assign(std::max<std::size_t>(1, (names * kBitsPerName + 63) / 64), 0);
    return f;
}

void NameFilter::add(std::string_view name)
{
    forEachBit(*this, name, [this](std::uint64_t b) {
        words[b / 64] |= std::uint64_t(1) << (b % 64);
        return true;
    });
    ++entries;
}

bool NameFilter::mayContain(std::string_view name) const
{
    return forEachBit(*this, name, [this](std::uint64_t b) { return (words[b / 64] >> (b % 64)) & 1; });
}

void Database::Impl::loadNameFilters() const
{
    std::lock_guard lock(filterMutex);
    if (filtersTried)
        return;
    filtersTried = true;
    filtersUsable = false;
    filtersProblem.clear();
    if (!folder || !root)
        return;
    std::unordered_map<std::string, DbNode *> externals;
    collectExternals(*root, externals);
    const fs::path file = folderPath / kNamesFile;
    std::error_code ec;
    if (externals.empty() || !fs::exists(file, ec))
        return;
    NamesSink sink(file.string());
    const std::string unused = " It is not used: lookups by name read every subtree file; delete it, and the "
                               "next save that adds, renames or removes an entry writes it anew.";
    try { // a names.xml that does not load only costs speed
        const std::string content = readTextFile(file);
        const auto problems = detail::parseXmlInto(content, file.string(), false, &sink);
        if (!problems.empty()) {
            filtersProblem = file.string() + ":" + std::to_string(problems.front().line) + ":"
                + std::to_string(problems.front().column) + ": " + problems.front().message + unused;
            return;
        }
    } catch (const std::exception &e) {
        filtersProblem = std::string(e.what()) + unused;
        return;
    }
    // Filters of another state of the tree (a crash between saves, a file edited by hand) would
    // hide names: the counts must agree, else none is used.
    bool agree = sink.entries == root->count && sink.filters.size() == externals.size();
    for (const FileFilter &f : sink.filters) {
        auto it = externals.find(f.href);
        agree = agree && it != externals.end() && it->second->count == f.filter.entries && !f.filter.words.empty();
    }
    if (!agree) {
        filtersProblem = file.string() + ": its counts are not the database's." + unused;
        return;
    }
    for (FileFilter &f : sink.filters)
        externals[f.href]->names = std::make_shared<NameFilter>(std::move(f.filter));
    filtersUsable = true;
}

bool Database::Impl::mayHold(const DbNode &node, const std::string &name) const
{
    return node.href.empty() || !filtersUsable || !node.names || node.names->mayContain(name);
}

bool Database::Impl::nameInUse(const std::string &name)
{
    if (namesComplete)
        return names.count(name) > 0;
    loadNameFilters();
    if (filtersUsable)
        return locate(name).has_value();
    loadNames();
    return names.count(name) > 0;
}

void Database::Impl::noteName(const std::vector<DbNode *> &chain, const std::string &name)
{
    namesDirty = true;
    for (DbNode *n : chain)
        if (!n->href.empty() && n->names)
            n->names->add(name);
}

static std::shared_ptr<NameFilter> filterOf(const std::vector<std::string_view> &names)
{
    auto f = std::make_shared<NameFilter>(NameFilter::sizedFor(names.size()));
    for (std::string_view name : names)
        f->add(name);
    return f;
}

void Database::Impl::refreshNameFilter(DbNode &node)
{
    std::vector<std::string_view> inFile;
    if (!node.href.empty() && node.names && node.kids && collectNames(*node.kids, inFile))
        node.names = filterOf(inFile);
}

std::optional<std::string> Database::Impl::nameFilters()
{
    std::unordered_map<std::string, DbNode *> externals;
    if (root)
        collectExternals(*root, externals);
    std::vector<std::pair<std::string, std::shared_ptr<NameFilter>>> filters;
    for (const auto &[href, n] : externals) {
        std::shared_ptr<Kids> k;
        {
            std::lock_guard lock(cacheMutex);
            k = n->kids;
        }
        std::vector<std::string_view> inFile;
        if (!k && !(filtersUsable && n->names && n->names->entries == n->count)) {
            // Its names are not known (a database without names.xml): read its file once, not
            // into the cache.
            try {
                k = readDatabaseFile(folderPath / href, folderPath, dims, header.options.fileHeight, nullptr).kids;
            } catch (const LoadError &) {
                k.reset(); // the next load reports it; without its names there are no filters
            }
        }
        if (k && collectNames(*k, inFile)) {
            n->names = filterOf(inFile);
        } else if (!(filtersUsable && n->names && n->names->entries == n->count)) {
            n->names.reset(); // its names are not known without reading its file
        }
        if (!n->names)
            return std::nullopt;
        filters.emplace_back(href, n->names);
    }
    std::sort(filters.begin(), filters.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    XmlWriter w;
    w.startElement("nameFilters");
    w.attribute("xmlns", kXmlNamespace);
    w.attribute("version", "1");
    w.attribute("entries", std::to_string(root ? root->count : 0));
    for (const auto &[href, f] : filters) {
        w.startElement("filter");
        w.attribute("href", href);
        w.attribute("entries", std::to_string(f->entries));
        w.attribute("hashes", std::to_string(f->hashes));
        std::string hex(16 * f->words.size(), '0');
        for (std::size_t i = 0; i < f->words.size(); ++i) {
            char digits[17];
            std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(f->words[i]));
            hex.replace(16 * i, 16, digits);
        }
        w.attribute("bits", hex);
        w.endElement();
    }
    w.endElement();
    return w.finish();
}

void Database::Impl::nameFiltersSaved(bool written)
{
    if (written)
        namesDirty = false;
    std::lock_guard lock(filterMutex);
    filtersTried = true;
    filtersUsable = written;
}

} // namespace gw::model
