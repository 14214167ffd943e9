#pragma once

#include "model/package_path.h"

#include <QStringList>

#include <optional>

namespace gw::app {

/// Where package:// meshes are looked for: GRASPWRIGHT_PACKAGE_PATH, then ROS_PACKAGE_PATH.
model::PackagePath packagePathFromEnvironment();

/// The batch commands of the command line (../shared/CLI.md) that need no display: `hand info`,
/// `hand fk`, `hand ik` and `object info`. JSON on standard output, messages on standard error.
/// Returns nullopt when `arguments` (without the program name) is no batch command, else the exit
/// code: 0 done, 1 bad input or failed work, 2 a wrong command line.
std::optional<int> runBatchCommand(const QStringList &arguments);

} // namespace gw::app
