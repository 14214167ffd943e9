#pragma once

#include <QStringList>

#include <optional>

namespace gw::app {

/// `graspwright export OUT --format F (--db DB [--entry NAME] | --grasp G.xml) ...` and `graspwright
/// import IN --hand HAND (--db DB | --out G.xml) ...`: grasps to and from the formats of MoveIt,
/// Simox, DexGraspBench and ACRONYM (docs/file-formats.md), with a JSON report on standard output.
/// nullopt when the arguments are neither command, else the exit code (0, 1 bad input, 2 usage).
std::optional<int> runExchangeCommand(const QStringList &arguments);

} // namespace gw::app
