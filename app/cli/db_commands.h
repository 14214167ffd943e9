#pragma once

#include <QStringList>

#include <optional>

namespace gw::app {

/// The `graspwright db ...` commands (docs/cli.md): new, check, stats, query, add, generate.
/// `arguments` is without the program name and starts with "db". Returns nullopt when it is no db
/// command, else the exit code: 0 done, 1 bad input or failed work, 2 a wrong command line. JSON
/// on standard output, messages on standard error.
std::optional<int> runDbCommand(const QStringList &arguments);

} // namespace gw::app
