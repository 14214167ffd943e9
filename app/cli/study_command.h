#pragma once

#include <QStringList>

#include <optional>

namespace gw::app {

/// `graspwright study --hand HAND --object OBJ --grasp GRASP.xml [--grid paper|FILE] [--jobs N]
/// [--csv F]` or `... --monte-carlo N [--seed S] ...`: the parametric study of a grasp file on the
/// object (at the origin, the grasp's wrist in its frame). The table goes to standard error as
/// text, every trial to standard output as JSON. Returns nullopt when the arguments are no study
/// command, else the exit code (0 done, 1 bad input, 2 a wrong command line).
std::optional<int> runStudyCommand(const QStringList &arguments);

} // namespace gw::app
