#pragma once
// Every command of the command line in one table: `graspwright --help`, `graspwright COMMAND
// --help`, the usage after a wrong command line, the check of a command's options, and the command
// list of docs/cli.md (`graspwright help --markdown`) all come from it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gw::app {

struct CommandOption {
    std::string name;  ///< "--jobs", "-k"
    std::string value; ///< its value's placeholder ("N"), empty for a flag
    std::string help;  ///< one line
};

struct Command {
    std::string name;                   ///< "refine", "db query"
    std::vector<std::string> synopses;  ///< what follows the name, one line per form
    std::string summary;                ///< one line, for the list
    std::vector<CommandOption> options; ///< every option it takes
};

/// The batch commands, in the order the help lists them.
const std::vector<Command> &commands();

/// The command `arguments` (without the program name) begin with, and how many words its name
/// takes; nullopt when they begin with none.
std::optional<std::pair<const Command *, int>> findCommand(const std::vector<std::string> &arguments);

/// `graspwright --help`: the application's options, then every command with its summary.
std::string programHelp();
/// `graspwright COMMAND --help`: its usage, summary and options.
std::string commandHelp(const Command &command);
/// "Usage:" and the synopsis lines of a command ("  graspwright refine --hand HAND ..."), or of
/// every command whose name begins with `word` ("db": all the db commands).
std::string usageOf(std::string_view word);
/// docs/cli.md's list of commands, a Markdown table, as `graspwright help --markdown` prints it.
std::string commandsMarkdown();

/// The name nearest to `word` among `names` (edit distance at most a third of the longer, at least
/// 2), or empty: "did you mean 'study'?".
std::string nearest(std::string_view word, const std::vector<std::string> &names);

/// A command line (without the program name) that begins with no command: `help [COMMAND]` and
/// `GROUP [--help]` print and give 0 (2 for a group without its command), a command that does not
/// exist is 2 with the nearest suggested on standard error; nullopt for the application's options
/// and files.
std::optional<int> helpOrUnknownCommand(const std::vector<std::string> &arguments);

/// A wrong command line: the first argument that is no option of `command` ("unknown option
/// '--jbos' for 'db refine'; did you mean '--jobs'?"), or nullopt. A value after an option that
/// takes one is never taken for an option (`--palm-offset -3`).
std::optional<std::string> unknownOption(const Command &command, const std::vector<std::string> &arguments);

} // namespace gw::app
