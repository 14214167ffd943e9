#pragma once

#include "model/io/package_path.h"

#include <Eigen/Core>

#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include <functional>
#include <limits>
#include <string>

#include <optional>

#include "sim/quality/grasp_quality.h"

namespace gw::sim {
struct ValidationOptions;
}

namespace gw::app {

/// Where package:// meshes are looked for: GRASPWRIGHT_PACKAGE_PATH, then ROS_PACKAGE_PATH.
model::PackagePath packagePathFromEnvironment();

/// A failure of the work or the input: exit 1 with the message.
struct Failure {
    std::string message;
};
/// A wrong command line: exit 2 with the message and the usage.
struct UsageError {
    std::string message;
};

/// The value after `--name` in `args`, removed from it; "" when absent. Throws UsageError when the
/// option is last, without its value.
QString takeOption(QStringList &args, const QString &name);
/// An option's value as a whole number of at least `minimum`; throws UsageError "--jobs expects a
/// whole number of at least 1, not 'x'" (`expected` in place of "a whole number of at least 1").
long long wholeNumber(
    const QString &text, const std::string &option, long long minimum, const std::string &expected = {});
/// An option's value as a finite number of at least `minimum`; throws UsageError "--seed expects a
/// number, not 'x'" ("a number of at least 0.5" when `minimum` is finite).
double realNumber(
    const QString &text, const std::string &option, double minimum = -std::numeric_limits<double>::infinity());
/// Applies `--gravity six|down` (its value, "" when absent: six) to validation options; throws
/// UsageError for any other value.
void applyGravityOption(const QString &value, sim::ValidationOptions &options);

/// A JSON file's object; throws Failure "FILE:LINE:COLUMN: what is wrong" (or "FILE: ..."), and
/// LoadError for a file that is no regular file or is past the limits (cli/json_input.cpp).
QJsonObject readJson(const QString &path);
/// `key` of `o` as a number within [lowest, highest] (and whole when asked); `fallback` when the
/// key is absent. Anything else ("8", 2.5 for a count, -1e308) is a Failure naming the file and key.
double jsonNumber(const QJsonObject &o, const char *key, const std::string &file, double fallback, double lowest,
    double highest, bool whole);

/// [x, y, z] of finite numbers; throws Failure "WHAT: expected three finite numbers".
Eigen::Vector3d vector3(const QJsonValue &v, const std::string &what);

/// The input of `quality --contacts C.json`: {"contacts": [{"point": [x,y,z], "normal": [x,y,z]}...],
/// "friction", "coneEdges", "center", "torqueScale"}, each within the limits (docs/file-formats.md).
/// Throws Failure naming the file (and the contact or key), LoadError for no regular file.
struct QualityInput {
    std::vector<sim::Contact> contacts;
    sim::QualityOptions options;
};
QualityInput readQualityInput(const QString &contactsFile);

/// A vector as a JSON array [x, y, z].
QJsonArray vec(const Eigen::Vector3d &v);

/// Prints a command's result on standard output as indented JSON.
void printJson(const QJsonObject &result);
/// Runs a batch command and returns its exit code; what it throws becomes the message on standard
/// error: a UsageError exit 2 with `usage` after it, a Failure or any other exception exit 1.
int reportCommand(const std::function<int()> &work, const std::string &usage);

/// The batch commands of the command line (../shared/CLI.md) that need no display: `hand info`,
/// `hand fk`, `hand ik` and `object info`. JSON on standard output, messages on standard error.
/// Returns nullopt when `arguments` (without the program name) is no batch command, else the exit
/// code: 0 done, 1 bad input or failed work, 2 a wrong command line.
std::optional<int> runBatchCommand(const QStringList &arguments);

} // namespace gw::app
