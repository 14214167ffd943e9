// The grasp database on generated databases of 1e4, 1e5 and 1e6 entries (--quick: 2,000): k = 5
// query medians, warm, against a linear scan of every entry in the same process and an in-memory
// nanoflann KD-tree over the same (weighted) descriptors as the upper bound; growth from the
// smallest to the largest (of the warm median, of the median with each query's data in cache, and
// of the distances computed: the memory's share of the growth and the search's own; then again with
// the smallest and largest open together, their queries in alternating blocks, exact and
// approximate, so that a machine whose speed drifts cannot bend the ratio); time to open a
// database and show its root; and peak RSS of 1,000 queries on the largest with a cache budget ten
// times smaller than the database (in a child process, so the figure is its own); a rename by name
// with and without the name filters. --sizes A,B,... picks the sizes; --computed N computes N
// descriptors (default: all) and jitters copies of them for the rest. The approximate modes
// (epsilon, a budget of leaves) and an in-memory HNSW graph over the same metric (up to --hnsw-max
// N entries, default 1e5; --hnsw-m and --hnsw-ef-construction shape it, default 32 and 400) are
// measured by recall@5 against the exact answer. --skip-rename leaves out the rename baseline,
// which reads every subtree file; --skip-rss the peak-RSS run; --keep DIR keeps the databases in
// DIR and reuses them on the next run (gen s is then the time to find one); --jittered-queries
// queries jittered copies of 200 shapes, as before; --leaf-capacity N and --node-capacity N shape
// the tree (default 32 and 16).
#include "bench_support.h"
#include "model/bodies/hand.h"
#include "model/database/database.h"
#include "model/database/database_generator.h"
#include "model/kinematics/kinematics.h"
#include "model/matching/descriptor.h"

#include <hnswlib/hnswlib.h>
#include <nanoflann.hpp>

#include <algorithm>
#include <array>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <unistd.h>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

using gw::bench::medianMicros;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// --jittered-queries: queries are 200 computed shapes jittered to `n` by the descriptor's sampling
/// noise (the figures before 2026-12-18); by default each query is a fresh random shape, computed.
bool jitteredQueries = false;

/// Query descriptors of fresh random shapes (not in the database).
std::vector<std::vector<float>> queries(int n)
{
    std::mt19937 rng(12345);
    std::vector<std::vector<float>> base;
    for (int i = 0; i < (jitteredQueries ? 200 : n); ++i) {
        const auto m = shapeModel(randomShape(rng));
        KinematicState s(*m);
        forwardKinematics(*m, s, m->neutralConfiguration());
        base.push_back(defaultDescriptorMethod().compute(*m, s));
    }
    if (!jitteredQueries)
        return base;
    std::vector<std::vector<float>> out;
    for (int i = 0; i < n; ++i) {
        const double scale = 0.95 + 0.1 * std::uniform_real_distribution<double>()(rng);
        out.push_back(defaultDescriptorMethod().variant(base[std::size_t(i) % base.size()], scale, {}, rng));
    }
    return out;
}

std::size_t folderBytes(const fs::path &dir)
{
    std::size_t b = 0;
    for (const auto &f : fs::recursive_directory_iterator(dir))
        if (f.is_regular_file())
            b += f.file_size();
    return b;
}

long peakRssKb()
{
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmHWM:", 0) == 0)
            return std::stol(line.substr(6));
    return -1;
}

/// Every descriptor of the database (and, when asked, its entry's name), through the browser's API.
void collect(const Database &db, const NodePath &path, bool leaf, std::vector<float> &out,
    std::vector<std::string> *names = nullptr)
{
    if (leaf) {
        for (const DatabaseEntry &e : db.entries(path)) {
            out.insert(out.end(), e.descriptor.begin(), e.descriptor.end());
            if (names)
                names->push_back(e.name);
        }
        return;
    }
    for (const NodeInfo &c : db.children(path))
        collect(db, c.path, c.leaf, out, names);
}

struct Cloud {
    std::vector<float> points; ///< scaled by sqrt(weight): plain L2 is the database's metric
    int dims;
    std::size_t kdtree_get_point_count() const { return points.size() / std::size_t(dims); }
    float kdtree_get_pt(std::size_t i, std::size_t d) const { return points[i * std::size_t(dims) + d]; }
    template <class B> bool kdtree_get_bbox(B &) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, -1>;

/// The database's metric (the sum of the components' weighted Euclidean distances) as an hnswlib
/// space, so the in-memory HNSW graph answers the same question as the tree.
class ComponentSpace : public hnswlib::SpaceInterface<float> {
public:
    explicit ComponentSpace(const Database &db)
        : m_params{ db.weights(), db.components(), std::size_t(db.dimensions()) }
    {
    }
    std::size_t get_data_size() override { return m_params.dims * sizeof(float); }
    hnswlib::DISTFUNC<float> get_dist_func() override { return &distance; }
    void *get_dist_func_param() override { return &m_params; }

private:
    struct Params {
        std::vector<float> weights;
        std::vector<DescriptorComponent> components;
        std::size_t dims;
    };
    static float distance(const void *a, const void *b, const void *params)
    {
        const Params &p = *static_cast<const Params *>(params);
        return float(componentDistance(std::span(static_cast<const float *>(a), p.dims),
            std::span(static_cast<const float *>(b), p.dims), p.weights, p.components));
    }
    Params m_params;
};

/// The fraction of the exact answer's names found in another answer.
double recall(const QueryResult &exact, const std::vector<std::string> &found)
{
    std::size_t hit = 0;
    for (const QueryHit &h : exact.hits)
        hit += std::find(found.begin(), found.end(), h.entry.name) != found.end();
    return exact.hits.empty() ? 1.0 : double(hit) / double(exact.hits.size());
}

/// The growth from the smallest database to the largest with both open in one process, every query
/// run on one and then on the other, in rounds (the order swapped each round): on a shared machine
/// whose speed drifts over minutes, both medians then come from the same stretch of time, where the
/// sizes measured one after another are minutes apart. Each database has the caches to itself for a
/// whole round (blocks of 100 queries in turn made the small one's median 15 % slower: the large
/// one's block had pushed it out of cache). Exact, and the approximate modes with their recall@5
/// against each database's exact answer.
void interleavedGrowth(const std::array<fs::path, 2> &dirs, const std::array<std::size_t, 2> &sizes,
    const std::vector<std::vector<float>> &qs)
{
    constexpr int kRounds = 6;
    std::array<Database, 2> dbs{ Database::open(dirs[0], std::size_t(16) << 30),
        Database::open(dirs[1], std::size_t(16) << 30) };
    std::array<std::vector<QueryResult>, 2> exact;
    for (std::size_t s = 0; s < 2; ++s) {
        dbs[s].queryLinear(qs[0], { 5, "" }); // every subtree loaded
        for (const auto &q : qs)
            exact[s].push_back(dbs[s].query(q, { 5, "" }));
    }
    std::vector<std::pair<std::string, QueryOptions>> modes{ { "exact", { 5, "" } } };
    for (double eps : { 0.1, 0.25 }) {
        char label[40];
        std::snprintf(label, sizeof label, "epsilon %.2f", eps);
        modes.push_back({ label, { 5, "", eps } });
    }
    for (int budget : { 8, 10, 12, 16, 24 }) {
        QueryOptions o;
        o.maxLeaves = budget;
        modes.push_back({ std::to_string(budget) + " leaves at most", o });
    }
    std::printf("growth from %zu to %zu entries, the two open together (the %zu queries on one, then on the other, "
                "%d rounds):\n",
        sizes[0], sizes[1], qs.size(), kRounds);
    std::printf("%20s %9s %9s %8s %10s %10s\n", "mode", "small us", "large us", "growth", "recall s", "recall l");
    for (const auto &[label, options] : modes) {
        std::array<std::vector<double>, 2> us;
        std::array<double, 2> found{ 0, 0 };
        for (int round = 0; round < kRounds; ++round)
            for (std::size_t turn = 0; turn < 2; ++turn) {
                const std::size_t s = (turn + std::size_t(round)) % 2;
                for (std::size_t i = 0; i < qs.size(); ++i) {
                    const auto t0 = Clock::now();
                    const QueryResult r = dbs[s].query(qs[i], options);
                    us[s].push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
                    if (round == 0) {
                        std::vector<std::string> got;
                        for (const QueryHit &h : r.hits)
                            got.push_back(h.entry.name);
                        found[s] += recall(exact[s][i], got);
                    }
                }
            }
        std::array<double, 2> median{};
        for (std::size_t s = 0; s < 2; ++s) {
            std::nth_element(us[s].begin(), us[s].begin() + std::ptrdiff_t(us[s].size() / 2), us[s].end());
            median[s] = us[s][us[s].size() / 2];
        }
        std::printf("%20s %9.1f %9.1f %7.2fx %10.3f %10.3f\n", label.c_str(), median[0], median[1],
            median[1] / median[0], found[0] / double(qs.size()), found[1] / double(qs.size()));
        std::fflush(stdout);
    }
}

/// The child: open with a budget, run the queries, print peak RSS.
int rssRun(const fs::path &dir, std::size_t budget, int n)
{
    const auto qs = queries(n);
    const long before = peakRssKb();
    Database db = Database::open(dir, budget);
    std::size_t files = 0;
    const double us = medianMicros(n, [&](int i) {
        files += db.query(qs[std::size_t(i)], { 5, "" }).stats.loadedFiles;
    });
    const CacheStats c = db.cacheStats();
    std::printf("%ld %ld %zu %zu %.1f %zu\n", before, peakRssKb(), c.bytesUsed, files, us, c.evictions);
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        jitteredQueries = jitteredQueries || std::strcmp(argv[i], "--jittered-queries") == 0;
    if (argc >= 5 && std::strcmp(argv[1], "--rss-run") == 0)
        return rssRun(argv[2], std::stoull(argv[3]), std::atoi(argv[4]));
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    std::vector<std::size_t> sizes
        = quick ? std::vector<std::size_t>{ 2000 } : std::vector<std::size_t>{ 10000, 100000, 1000000 };
    std::size_t computed = GenerateOptions{}.computedShapes; // --computed N: descriptors computed, not jittered copies
    std::size_t hnswLimit = 100000; // --hnsw-max N: the largest database an HNSW graph is built for
    // --hnsw-m M, --hnsw-ef-construction E: the graph's links a node and its build-time beam. At
    // M 16 and E 100 the graph misses whole clusters (recall@5 0.956 at 1e5 even at ef 64: the
    // surface properties split the shapes into groups it does not link); M 32 and E 400 find them.
    std::size_t hnswM = 32, hnswConstruction = 400;
    bool skipRename = false; // --skip-rename: no rename baseline (it reads every file: minutes at 1e6)
    bool skipRss = false;    // --skip-rss: no peak-RSS run (cold queries under a small budget: minutes)
    for (int i = 1; i < argc; ++i) {
        skipRename = skipRename || std::strcmp(argv[i], "--skip-rename") == 0;
        skipRss = skipRss || std::strcmp(argv[i], "--skip-rss") == 0;
    }
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--sizes") == 0) {
            sizes.clear();
            for (char *s = std::strtok(argv[i + 1], ","); s; s = std::strtok(nullptr, ","))
                sizes.push_back(std::stoull(s));
        } else if (std::strcmp(argv[i], "--computed") == 0) {
            computed = std::stoull(argv[i + 1]);
        } else if (std::strcmp(argv[i], "--hnsw-max") == 0) {
            hnswLimit = std::stoull(argv[i + 1]);
        } else if (std::strcmp(argv[i], "--hnsw-m") == 0) {
            hnswM = std::stoull(argv[i + 1]);
        } else if (std::strcmp(argv[i], "--hnsw-ef-construction") == 0) {
            hnswConstruction = std::stoull(argv[i + 1]);
        }
    }
    const fs::path handFile = fs::path(GW_RESOURCES) / "hands/trident/trident.gwhand.xml";
    const Hand hand = loadHand(handFile);
    fs::path keep;        // --keep DIR: the databases are made in DIR and kept; one made before is reused
    DatabaseOptions tree; // --leaf-capacity N, --node-capacity N: the tree's shape
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--keep") == 0)
            keep = argv[i + 1];
        else if (std::strcmp(argv[i], "--leaf-capacity") == 0)
            tree.leafCapacity = std::stoi(argv[i + 1]);
        else if (std::strcmp(argv[i], "--node-capacity") == 0)
            tree.nodeCapacity = std::stoi(argv[i + 1]);
    const fs::path root
        = keep.empty() ? fs::temp_directory_path() / ("gw_bench_database_" + std::to_string(::getpid())) : keep;
    fs::create_directories(root);
    const int nq = quick ? 50 : 1000;
    const auto qs = queries(nq);

    std::printf("k = 5, medians over %d queries of new random shapes; trident hand; leaves of %d, branches of %d\n", nq,
        tree.leafCapacity, tree.nodeCapacity);
    std::printf("%9s %8s %7s %6s %9s %9s %8s %9s %9s %8s %7s %9s %9s\n", "entries", "gen s", "MB", "files", "open ms",
        "tree us", "visited", "linear us", "x linear", "kd us", "tree/kd", "cold us", "files/q");
    // What the growth from the smallest size to the largest is reported of.
    struct Growth {
        double warm, inCache, distances;
    };
    std::optional<Growth> smallest;
    Growth largest{};
    fs::path smallestDir, largestDir;
    std::size_t largestBytes = 0;
    for (std::size_t n : sizes) {
        const fs::path dir = root
            / ("db" + std::to_string(n) + "-computed" + std::to_string(std::min(n, computed)) + "-tree"
                + std::to_string(tree.leafCapacity) + "x" + std::to_string(tree.nodeCapacity));
        auto t0 = Clock::now();
        if (!fs::exists(dir / "index.xml")) {
            Database db = Database::create(dir, handFile, hand.name, tree);
            GenerateOptions g;
            g.entries = n;
            g.seed = 1;
            g.computedShapes = computed;
            generateEntries(db, hand, g);
            db.save();
        }
        const double genSeconds = since(t0) / 1000;
        const std::size_t bytes = folderBytes(dir);
        std::size_t files = 0;
        for (const auto &f : fs::recursive_directory_iterator(dir))
            files += f.is_regular_file();

        // Open to first view: the root file read and the root's children listed.
        std::vector<double> opens;
        for (int i = 0; i < 5; ++i) {
            t0 = Clock::now();
            Database db = Database::open(dir);
            const auto r = db.root();
            const auto c = db.children({});
            opens.push_back(since(t0));
            if (!r || c.empty())
                return 1;
        }
        std::sort(opens.begin(), opens.end());

        // An edit by name on a database just opened: find the entry and check the new name is free,
        // twice (a rename and back). The baseline in the same process is the same edit without
        // names.xml, which has to read every subtree file.
        std::string victim;
        {
            Database db = Database::open(dir);
            victim = db.query(qs[0], { 1, "" }).hits[0].entry.name;
        }
        auto renameBy = [&](double *ms, std::size_t *read) {
            Database db = Database::open(dir);
            const auto start = Clock::now();
            db.rename(victim, victim + "-renamed");
            db.rename(victim + "-renamed", victim);
            *ms = since(start);
            *read = db.cacheStats().filesLoaded;
        };
        double filteredMs = 0, scanMs = 0;
        std::size_t filteredFiles = 0, scanFiles = 0;
        renameBy(&filteredMs, &filteredFiles);
        const fs::path namesFile = dir / "names.xml", aside = dir / "names.xml.aside";
        if (!skipRename && fs::exists(namesFile) && fs::exists(dir / "nodes")) { // a database with subtree files
            fs::rename(namesFile, aside);
            renameBy(&scanMs, &scanFiles);
            fs::rename(aside, namesFile);
            std::printf(
                "%9zu rename by name: %.2f ms reading %zu files with names.xml, %.1f ms reading %zu without: %.0fx\n",
                n, filteredMs, filteredFiles, scanMs, scanFiles, scanMs / filteredMs);
        }

        Database db = Database::open(dir, std::size_t(16) << 30);
        // Cold: the first pass loads the subtree files each query needs.
        std::size_t loaded = 0;
        const double cold = medianMicros(nq, [&](int i) {
            loaded += db.query(qs[std::size_t(i)], { 5, "" }).stats.loadedFiles;
        });
        std::size_t visited = 0, exactDistances = 0;
        const double warm = medianMicros(nq, [&](int i) {
            const QueryStats s = db.query(qs[std::size_t(i)], { 5, "" }).stats;
            visited += s.visitedNodes;
            exactDistances += s.distances;
        });
        // In cache: each query timed after three untimed runs of it, so what it reads is in the
        // caches. Against the warm median it separates the search's own growth from the memory's:
        // a database of 1e4 entries fits in the caches, one of 1e6 does not.
        const Growth here{ warm,
            medianMicros(
                nq,
                [&](int i) {
                    db.query(qs[std::size_t(i)], { 5, "" });
                },
                [&](int i) {
                    for (int r = 0; r < 3; ++r)
                        db.query(qs[std::size_t(i)], { 5, "" });
                }),
            double(exactDistances) / nq };
        const int linearRuns = n >= 1000000 ? 15 : n >= 100000 ? 50 : std::min(nq, 200);
        db.queryLinear(qs[0], { 5, "" }); // loads every subtree
        int agree = 0;
        const double linear = medianMicros(linearRuns, [&](int i) {
            const auto a = db.queryLinear(qs[std::size_t(i)], { 5, "" });
            const auto b = db.query(qs[std::size_t(i)], { 5, "" });
            agree += a.hits.size() == b.hits.size() && a.hits.back().entry.name == b.hits.back().entry.name;
        }) - warm;

        Cloud cloud;
        cloud.dims = db.dimensions();
        collect(db, {}, db.root()->leaf, cloud.points);
        for (std::size_t i = 0; i < cloud.points.size(); ++i)
            cloud.points[i] *= std::sqrt(db.weights()[i % std::size_t(cloud.dims)]);
        KdTree kd(cloud.dims, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
        kd.buildIndex();
        std::vector<float> scaled(std::size_t(cloud.dims));
        const double kdUs = medianMicros(nq, [&](int i) {
            for (int d = 0; d < cloud.dims; ++d)
                scaled[std::size_t(d)] = qs[std::size_t(i)][std::size_t(d)] * std::sqrt(db.weights()[std::size_t(d)]);
            std::size_t index[5];
            float dist[5];
            nanoflann::KNNResultSet<float> result(5);
            result.init(index, dist);
            kd.findNeighbors(result, scaled.data(), nanoflann::SearchParams());
        });
        std::printf("%9zu %8.1f %7.1f %6zu %9.2f %9.1f %8.1f %9.0f %9.0f %8.1f %7.1f %9.1f %8.2f%s\n", n, genSeconds,
            bytes / 1e6, files, opens[2], warm, double(visited) / nq, linear, linear / warm, kdUs, warm / kdUs, cold,
            double(loaded) / nq, agree == linearRuns ? "" : "  (tree and scan disagree!)");
        std::printf("%9zu exact: %.0f distances a query; %.1f us in cache (each query after three runs of it)\n", n,
            here.distances, here.inCache);
        std::fflush(stdout);

        // The approximate mode against the exact answer, and an in-memory HNSW graph (hnswlib,
        // M 32, ef_construction 400 unless told) over the same metric as the approximate upper bound.
        std::vector<QueryResult> exact;
        for (int i = 0; i < nq; ++i)
            exact.push_back(db.query(qs[std::size_t(i)], { 5, "" }));
        std::vector<std::pair<std::string, QueryOptions>> modes;
        for (double eps : { 0.1, 0.25, 0.5, 1.0 }) {
            char label[40];
            std::snprintf(label, sizeof label, "epsilon %.2f", eps);
            modes.push_back({ label, { 5, "", eps } });
        }
        for (int budget : { 4, 8, 16, 24, 32 }) {
            QueryOptions o;
            o.maxLeaves = budget;
            modes.push_back({ std::to_string(budget) + " leaves at most", o });
        }
        for (const auto &[label, options] : modes) {
            double found = 0;
            std::size_t computedDistances = 0;
            const double us = medianMicros(nq, [&](int i) {
                const QueryResult r = db.query(qs[std::size_t(i)], options);
                computedDistances += r.stats.distances;
                std::vector<std::string> names;
                for (const QueryHit &h : r.hits)
                    names.push_back(h.entry.name);
                found += recall(exact[std::size_t(i)], names);
            });
            std::printf("%9zu approximate, %s: %.1f us (%.2fx faster than exact), recall@5 %.3f, %.0f distances a "
                        "query\n",
                n, label.c_str(), us, warm / us, found / nq, double(computedDistances) / nq);
        }
        if (n <= hnswLimit) {
            ComponentSpace space(db);
            hnswlib::HierarchicalNSW<float> graph(&space, n, hnswM, hnswConstruction);
            const std::size_t count = cloud.points.size() / std::size_t(cloud.dims);
            const auto build = Clock::now();
            std::vector<float> raw;
            std::vector<std::string> entryNames;
            collect(db, {}, db.root()->leaf, raw, &entryNames);
            for (std::size_t i = 0; i < count; ++i)
                graph.addPoint(raw.data() + i * std::size_t(cloud.dims), i);
            const double buildS = since(build) / 1000;
            for (int ef : { 16, 64 }) {
                graph.setEf(std::size_t(ef));
                double found = 0;
                const double us = medianMicros(nq, [&](int i) {
                    auto top = graph.searchKnn(qs[std::size_t(i)].data(), 5);
                    std::vector<std::string> got;
                    for (; !top.empty(); top.pop())
                        got.push_back(entryNames[top.top().second]);
                    found += recall(exact[std::size_t(i)], got);
                });
                std::printf("%9zu HNSW (M %zu, ef_construction %zu, built in %.1f s), ef %d: %.1f us (tree exact / "
                            "HNSW %.2fx), recall@5 %.3f\n",
                    n, hnswM, hnswConstruction, buildS, ef, us, warm / us, found / nq);
            }
        }
        std::fflush(stdout);
        if (!smallest) {
            smallest = here;
            smallestDir = dir;
        }
        largest = here;
        largestDir = dir;
        largestBytes = bytes;
        if (n != sizes.back() && n != sizes.front() && keep.empty())
            fs::remove_all(dir);
    }
    if (sizes.size() > 1) {
        std::printf("growth from %zu to %zu entries: warm median %.2fx, in cache %.2fx, distances %.2fx\n",
            sizes.front(), sizes.back(), largest.warm / smallest->warm, largest.inCache / smallest->inCache,
            largest.distances / smallest->distances);
        interleavedGrowth({ smallestDir, largestDir }, { sizes.front(), sizes.back() }, qs);
    }

    // Peak RSS of 1,000 queries with a budget a tenth of the database's size on disk.
    const std::size_t budget = largestBytes / 10;
    const std::string command = std::string("'") + fs::canonical("/proc/self/exe").string() + "' --rss-run '"
        + largestDir.string() + "' " + std::to_string(budget) + " " + std::to_string(nq)
        + (jitteredQueries ? " --jittered-queries" : "");
    if (FILE *child = skipRss ? nullptr : ::popen(command.c_str(), "r")) {
        long before = 0, peak = 0;
        std::size_t used = 0, files = 0, evictions = 0;
        double us = 0;
        if (std::fscanf(child, "%ld %ld %zu %zu %lf %zu", &before, &peak, &used, &files, &us, &evictions) == 6)
            std::printf("budget %.1f MB (a tenth of %.1f MB): %d cold queries, median %.0f us, %zu files loaded, %zu "
                        "evictions; "
                        "peak RSS %.1f MB (%.1f MB before opening), cache %.1f MB at the end; RSS - budget = %.1f MB\n",
                budget / 1e6, largestBytes / 1e6, nq, us, files, evictions, peak / 1e3, before / 1e3, used / 1e6,
                peak / 1e3 - budget / 1e6);
        ::pclose(child);
    }
    if (keep.empty())
        fs::remove_all(root);
    return 0;
}
