#pragma once

#include <QStringList>

#include <optional>

namespace gw::app {

/// `graspwright refine --hand HAND --object OBJ --grasp GRASP.xml [--out OUT.xml] [--no-validate]
/// [--iterations N]`: position and force refinement of a grasp file on the object (at the origin,
/// the grasp's wrist in its frame), then validation; the refined grasp goes to OUT.xml and a JSON
/// report to standard output. Returns nullopt when the arguments are no refine command, else the
/// exit code (0 done, 1 bad input or failed work, 2 a wrong command line).
std::optional<int> runRefineCommand(const QStringList &arguments);

} // namespace gw::app
