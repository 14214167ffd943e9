#include "cli/command_table.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <system_error>

namespace gw::app {

namespace {

const CommandOption kGravity{ "--gravity", "six|down",
    "six directions of gravity (the default), or the paper's single lift" };
const CommandOption kJobs{ "--jobs", "N", "worker threads (default 2); the answer is the same for any N" };
const CommandOption kCacheMb{ "--cache-mb", "M", "the byte budget of the subtree cache, MiB (default 256)" };

std::vector<CommandOption> treeOptions(std::vector<CommandOption> first)
{
    for (CommandOption o : std::vector<CommandOption>{ { "--name", "NAME", "the database's name" },
             { "--leaf-capacity", "N", "entries per leaf (default 64)" },
             { "--node-capacity", "N", "children per branch (default 16)" },
             { "--split-entries", "N", "past this many entries, subtrees in files of their own (default 2000)" },
             { "--descriptor", "NAME", "the descriptor method: shape-distributions (default) or extents-d2" } })
        first.push_back(std::move(o));
    return first;
}

std::vector<Command> makeCommands()
{
    const CommandOption hand{ "--hand", "HAND", "the hand: a URDF or a hand description (.gwhand.xml)" };
    const CommandOption object{ "--object", "OBJ", "the object: a URDF, a mesh or an object description" };
    const CommandOption grasp{ "--grasp", "GRASP.xml", "the grasp file (.gwgrasp.xml)" };
    return {
        { "hand info", { "HAND" }, "a hand's links, joints, fingers, preshapes and meshes", {} },
        { "hand fk", { "HAND --joints J.json" }, "fingertip and link poses for the joint values given",
            { { "--joints", "J.json", "joint values by name, radians or metres" } } },
        { "hand ik", { "HAND --targets T.json [--solver graspwright|kdl] [--repeat N] [--seed S]" },
            "the joint values that put the fingertips on targets",
            { { "--targets", "T.json", "fingertip targets, in the world or the palm frame" },
                { "--solver", "graspwright|kdl", "the solver (default graspwright)" },
                { "--repeat", "N", "also solve N times from seeded random starts, and time it" },
                { "--seed", "S", "the seed of those starts (default 1)" } } },
        { "object info", { "OBJECT" }, "an object's extents, axes, volume, mass and descriptor", {} },
        { "quality", { "--contacts C.json" }, "force closure and epsilon of a set of contacts",
            { { "--contacts", "C.json", "the contacts, friction and cone edges" } } },
        { "refine",
            { "--hand HAND --object OBJ --grasp GRASP.xml [--out OUT.xml] [--no-validate] [--iterations N] "
              "[--no-search] [--jobs N] [--gravity six|down]" },
            "position and force refinement of a grasp, then validation",
            { hand, object, grasp, { "--out", "OUT.xml", "write the refined grasp, naming its hand and object" },
                { "--no-validate", "", "refine without the validation in the simulation" },
                { "--iterations", "N", "moves of the position refinement" },
                { "--no-search", "", "refine the grasp given alone, even when it fails" }, kJobs, kGravity } },
        { "study",
            { "--hand HAND --object OBJ --grasp GRASP.xml [--grid paper|FILE] [--monte-carlo N] [--jobs N] "
              "[--csv F] [--palm-offset MM] [--follow] [--out OUT.xml] [--gravity six|down]",
                "--db DB --entry NAME [--index I] [the same options]" },
            "the parametric study of a grasp: how far the object may be off before it fails",
            { hand, object, grasp, { "--grid", "paper|FILE", "the paper's 100 trials (default), or a JSON grid" },
                { "--monte-carlo", "N", "N random trials instead of a grid" },
                { "--seed", "S", "the seed of the random trials" },
                { "--sigma-mm", "MM", "their offset's standard deviation per axis (default 10)" },
                { "--sigma-deg", "DEG", "their angle's standard deviation (default 5)" },
                { "--friction-spread", "F", "their friction within +-F of the object's (default 0.3)" },
                { "--mass-range", "MIN,MAX", "their mass between MIN and MAX times the object's (default 0.5,2)" },
                kJobs, { "--csv", "F", "write one row per trial" },
                { "--palm-offset", "MM", "study the grasp with its palm moved MM back along the approach" },
                { "--follow", "", "the hand re-aims at the object's new place" },
                { "--out", "OUT.xml", "write the grasp with the study kept in its validation" },
                { "--db", "DB", "study a grasp of a database's entry, and keep the study there" },
                { "--entry", "NAME", "the entry (with --db)" }, { "--index", "I", "the entry's grasp (default 0)" },
                kGravity } },
        { "export",
            { "OUT --db DB [--entry NAME] [--validated] [--format F] [--hand HAND] [--srdf F.srdf] [--end-effector "
              "NAME]",
                "OUT --grasp GRASP.xml [--format F] [--hand HAND] [--srdf F.srdf] [--end-effector NAME]" },
            "grasps to MoveIt YAML, Simox XML, DexGraspBench arrays or ACRONYM HDF5",
            { { "--format", "F", "moveit, simox, dexgraspbench or acronym (default: by OUT's extension)" },
                { "--db", "DB", "the grasps of a database's entries" }, { "--entry", "NAME", "only this entry's" },
                { "--validated", "", "only grasps whose validation passed" }, grasp,
                { "--hand", "HAND", "the hand (default: the database's, or the grasp file's)" },
                { "--srdf", "F.srdf", "the hand's SRDF: its end effector's parent link and group states" },
                { "--end-effector", "NAME", "the SRDF's end effector, when it has several" }, kCacheMb } },
        { "import",
            { "IN --db DB [--entry NAME] [--format F] [--hand HAND] [--srdf F.srdf] [--end-effector NAME]",
                "IN --hand HAND --out GRASP.xml [--object OBJ] [--index I] [--format F] [--srdf F.srdf]" },
            "grasps from those formats, into a database's entries or a grasp file",
            { { "--format", "F", "moveit, simox, dexgraspbench or acronym (default: by IN's extension)" },
                { "--db", "DB", "add them to the entries of their objects' names" },
                { "--entry", "NAME", "add them all to this entry" },
                { "--out", "GRASP.xml", "write one as a grasp file, naming its hand and object" },
                { "--object", "OBJ", "the object the grasp file names" },
                { "--index", "I", "which grasp of the file (default 0)" },
                { "--hand", "HAND", "the hand (default: the database's)" },
                { "--srdf", "F.srdf", "the hand's SRDF: its end effector's parent link and group states" },
                { "--end-effector", "NAME", "the SRDF's end effector, when it has several" }, kCacheMb } },
        { "db new",
            { "DB --hand HAND [--name NAME] [--leaf-capacity N] [--node-capacity N] [--split-entries N] "
              "[--descriptor NAME]" },
            "an empty grasp database for a hand", treeOptions({ hand }) },
        { "db check", { "DB" }, "schema validation and consistency, every problem as FILE:LINE:COLUMN", { kCacheMb } },
        { "db stats", { "DB" }, "entries, objects, grasps, branches, depth, files and bytes", { kCacheMb } },
        { "db query",
            { "DB --object OBJ [--type fingertip|whole-hand] [-k N] [--repeat N] [--linear] [--out G.xml] "
              "[--refine] [--jobs N] [--no-interpolate] [--epsilon E] [--max-leaves N] [--gravity six|down]" },
            "the most similar objects, and their best grasp transferred onto OBJ",
            { object, { "--type", "fingertip|whole-hand", "only entries with a grasp of this type" },
                { "-k", "N", "how many nearest entries (default 5)" },
                { "--repeat", "N", "run the query N more times and time it" },
                { "--linear", "", "answer by scanning every entry, to compare with the tree" },
                { "--out", "G.xml", "write the grasp for OBJ, naming its hand and object" },
                { "--refine", "", "refine and validate the grasp for OBJ" }, kJobs,
                { "--no-interpolate", "", "the nearest entry's grasp alone, not blended with the next" },
                { "--epsilon", "E", "approximate: stop when nothing left beats the k-th by a factor 1 + E" },
                { "--max-leaves", "N", "approximate: stop after N leaves" }, kGravity, kCacheMb } },
        { "db add", { "DB --object OBJ [--grasp GRASP.xml] [--family NAME] [--name NAME]" },
            "add an object with a grasp, or the hand's template grasp for it",
            { object, grasp, { "--family", "NAME", "the entry's family" },
                { "--name", "NAME", "the entry's name (default: the object's)" }, kCacheMb } },
        { "db generate",
            { "DB --hand HAND --entries N [--seed S] [--computed N] [--leaf-capacity N] [--node-capacity N] "
              "[--split-entries N] [--descriptor NAME]" },
            "a reproducible synthetic database, for benchmarks and tests",
            treeOptions({ hand, { "--entries", "N", "how many entries" },
                { "--seed", "S", "the seed (the same seed gives the same bytes)" },
                { "--computed", "N", "descriptors computed for the first N; the rest are variants of them" } }) },
        { "db refine", { "DB [--entry NAME] [--jobs N] [--gravity six|down]" },
            "refine and validate every grasp (or one entry's), written back",
            { { "--entry", "NAME", "only this entry's grasps" }, kJobs, kGravity, kCacheMb } },
        { "db export-lib", { "DB OUT.gwlib" },
            "a compact read-only library file of the database, for robot programs (C++ and Python)", { kCacheMb } },
    };
}

/// The words that begin commands of several words ("db", "hand", "object").
std::vector<std::string> commandGroups()
{
    std::vector<std::string> groups;
    for (const Command &c : commands())
        if (const std::size_t space = c.name.find(' '); space != std::string::npos)
            if (std::find(groups.begin(), groups.end(), c.name.substr(0, space)) == groups.end())
                groups.push_back(c.name.substr(0, space));
    return groups;
}

std::string padded(const std::string &s, std::size_t width)
{
    return s.size() >= width ? s + "  " : s + std::string(width - s.size(), ' ');
}

} // namespace

const std::vector<Command> &commands()
{
    static const std::vector<Command> table = makeCommands();
    return table;
}

std::optional<std::pair<const Command *, int>> findCommand(const std::vector<std::string> &arguments)
{
    for (const Command &c : commands()) {
        std::istringstream words(c.name);
        std::string word;
        int n = 0;
        bool match = true;
        while (words >> word)
            match = match && n < int(arguments.size()) && arguments[std::size_t(n++)] == word;
        if (match)
            return std::pair{ &c, n };
    }
    return std::nullopt;
}

std::string programHelp()
{
    std::ostringstream o;
    o << "Usage:\n  graspwright [--offscreen] [--script F.js] [--screenshot F.png] [--size WxH]\n"
         "              [--device SPEC]... [--hand HAND] [--object OBJ] [FILE...]\n"
         "  graspwright COMMAND [ARGS] [--help]\n"
         "  graspwright --help | --version\n\n"
         "Without a command it is the application: it opens the databases (a folder or .gwdb.xml), worlds\n"
         "(.gwworld.xml), grasp files (.gwgrasp.xml), hands (URDF) and objects (URDF or mesh) given.\n\n"
         "  --offscreen        run without a display; the 3D view renders into images\n"
         "  --script F.js      run a JavaScript file against the application and exit with its status\n"
         "  --screenshot F.png write a PNG of the main window and exit\n"
         "  --size WxH         the main window's size in pixels (default 1280x800)\n"
         "  --device SPEC      connect an input device (repeatable): spacenav, spacenav-hid, p5,\n"
         "                     polhemus:PORT, cyberglove:PORT or replay:FILE\n"
         "  --hand HAND        the hand of a grasp file: where it names none, or in place of its own\n"
         "  --object OBJ       the object of a grasp file, in place of the one it names\n\n"
         "The batch commands need no display; they print JSON on standard output:\n\n";
    for (const Command &c : commands())
        o << "  " << padded(c.name, 15) << c.summary << "\n";
    o << "\n'graspwright COMMAND --help' shows a command's options; docs/cli.md has them in full.\n";
    return o.str();
}

std::string commandHelp(const Command &c)
{
    std::ostringstream o;
    std::string summary = c.summary;
    summary[0] = char(std::toupper(static_cast<unsigned char>(summary[0])));
    o << usageOf(c.name) << "\n\n" << summary << ".\n";
    if (!c.options.empty()) {
        o << "\n";
        for (const CommandOption &opt : c.options)
            o << "  " << padded(opt.name + (opt.value.empty() ? "" : " " + opt.value), 26) << opt.help << "\n";
    }
    return o.str();
}

/// A synopsis after `lead`, wrapped before 100 columns between its words and bracketed groups, the
/// lines after the first indented under its start.
std::string wrapped(const std::string &lead, const std::string &synopsis)
{
    std::vector<std::string> units;
    int depth = 0;
    std::string unit;
    for (char ch : synopsis) {
        if (ch == ' ' && depth == 0) {
            if (!unit.empty())
                units.push_back(unit);
            unit.clear();
            continue;
        }
        depth += ch == '[' ? 1 : ch == ']' ? -1 : 0;
        unit += ch;
    }
    if (!unit.empty())
        units.push_back(unit);
    std::string out = lead, line = lead;
    for (const std::string &u : units) {
        if (line.size() > lead.size() && line.size() + 1 + u.size() > 100) {
            out += "\n" + std::string(lead.size(), ' ');
            line = std::string(lead.size(), ' ');
        } else if (line.size() > lead.size()) {
            out += ' ';
            line += ' ';
        }
        out += u;
        line += u;
    }
    return out;
}

std::string usageOf(std::string_view word)
{
    std::ostringstream o;
    o << "Usage:";
    for (const Command &c : commands())
        if (c.name == word || c.name.starts_with(std::string(word) + " "))
            for (const std::string &s : c.synopses)
                o << "\n" << wrapped("  graspwright " + c.name + " ", s);
    return o.str();
}

std::string commandsMarkdown()
{
    std::ostringstream o;
    o << "| command | what it does |\n| --- | --- |\n";
    for (const Command &c : commands())
        o << "| `graspwright " << c.name << "` | " << c.summary << " |\n";
    return o.str();
}

std::string nearest(std::string_view word, const std::vector<std::string> &names)
{
    auto distance = [](std::string_view a, std::string_view b) {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j)
            row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j) {
                const std::size_t up = row[j];
                row[j] = std::min({ row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1) });
                diagonal = up;
            }
        }
        return row[b.size()];
    };
    std::string best;
    std::size_t bestDistance = 0;
    for (const std::string &n : names) {
        const std::size_t d = distance(word, n);
        const std::size_t allowed = std::max<std::size_t>(2, std::max(word.size(), n.size()) / 3);
        if (d <= allowed && (best.empty() || d < bestDistance)) {
            best = n;
            bestDistance = d;
        }
    }
    return best;
}

std::optional<std::string> unknownOption(const Command &c, const std::vector<std::string> &arguments)
{
    std::vector<std::string> names;
    for (const CommandOption &o : c.options)
        names.push_back(o.name);
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string &a = arguments[i];
        const auto known
            = std::find_if(c.options.begin(), c.options.end(), [&](const CommandOption &o) { return o.name == a; });
        if (known != c.options.end()) {
            i += known->value.empty() ? 0 : 1;
            continue;
        }
        if (a.size() < 2 || a[0] != '-' || (a[1] >= '0' && a[1] <= '9') || a[1] == '.')
            continue; // a file, or a negative number
        std::string message = "unknown option '" + a + "' for '" + c.name + "'";
        if (const std::string n = nearest(a, names); !n.empty())
            message += "; did you mean '" + n + "'?";
        return message;
    }
    return std::nullopt;
}

/// What a command line that names no command is: the application's (options and files), or a
/// command that does not exist, which is exit 2 with the nearest ("did you mean 'study'?"); `help`,
/// a group's help, and `COMMAND --help` print and exit 0. Nullopt: the application runs.
std::optional<int> helpOrUnknownCommand(const std::vector<std::string> &args)
{
    auto isHelp = [](const std::string &a) { return a == "--help" || a == "-h"; };
    if (args[0] == "help") {
        if (args.size() == 1 || (args.size() == 2 && isHelp(args[1]))) {
            std::cout << programHelp();
            return 0;
        }
        if (args.size() == 2 && args[1] == "--markdown") {
            std::cout << commandsMarkdown();
            return 0;
        }
        if (const auto c = findCommand({ args.begin() + 1, args.end() })) {
            std::cout << commandHelp(*c->first);
            return 0;
        }
        // `help db` is the group's help; `help frob` names no command.
        std::vector<std::string> rest(args.begin() + 1, args.end());
        if (rest.size() == 1)
            rest.push_back("--help");
        if (const std::optional<int> code = helpOrUnknownCommand(rest))
            return code;
        std::cerr << "graspwright: '" << rest[0] << "' is no command\nRun 'graspwright --help' for the commands."
                  << std::endl;
        return 2;
    }
    std::vector<std::string> names;
    for (const Command &c : commands())
        names.push_back(c.name);
    const std::vector<std::string> groups = commandGroups();
    const bool group = std::find(groups.begin(), groups.end(), args[0]) != groups.end();
    if (group && (args.size() == 1 || isHelp(args[1]))) {
        std::string list;
        for (const Command &c : commands())
            if (c.name.starts_with(args[0] + " "))
                list += "  " + c.name + (c.name.size() < 14 ? std::string(14 - c.name.size(), ' ') : "  ") + c.summary
                    + "\n";
        (args.size() == 1 ? std::cerr : std::cout)
            << (args.size() == 1 ? "graspwright: '" + args[0] + "' needs a command\n" : "") << usageOf(args[0])
            << "\n\n"
            << list;
        return args.size() == 1 ? 2 : 0;
    }
    std::string word = args[0];
    std::error_code missing; // a name too long or a folder not to be read is no file either
    if (group)
        word += " " + args[1];
    else if (word == "help" || word.empty() || word[0] == '-' || word.find_first_of("./") != std::string::npos
        || std::filesystem::exists(word, missing))
        return std::nullopt; // the application's options and files
    std::string message = "graspwright: unknown command '" + word + "'";
    std::vector<std::string> candidates;
    for (const std::string &n : names)
        if (!group || n.starts_with(args[0] + " "))
            candidates.push_back(n);
    if (const std::string n = nearest(word, candidates); !n.empty())
        message += "; did you mean '" + n + "'?";
    std::cerr << message << "\n"
              << (group ? usageOf(args[0]) : "Run 'graspwright --help' for the commands.") << std::endl;
    return 2;
}

} // namespace gw::app
