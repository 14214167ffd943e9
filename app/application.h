#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace gw::app {

/// What the command line asks for (see ../shared/CLI.md and `graspwright --help`).
struct Options {
    bool offscreen = false;
    QString script;
    QString screenshot;
    std::optional<QSize> size;
    QStringList devices;  ///< --device SPEC, in order
    QString hand, object; ///< --hand and --object: for a grasp file that names none (or to override it)
    QStringList files;
};

/// Parses the arguments (without the program name). Returns nullopt with `error` set, and
/// `exitCode` 2, when the command line is wrong; with `exitCode` 0 and `output` set for --help and
/// --version.
std::optional<Options> parseCommandLine(const QStringList &arguments, QString *output, QString *error, int *exitCode);

/// The whole program: parses the command line, then runs the GUI or the offscreen mode.
int run(int argc, char **argv);

} // namespace gw::app
