// The JSON inputs of the batch commands (quality --contacts, hand fk --joints, hand ik --targets):
// read only from regular files within the limits, their numbers checked strictly.
#include "cli/cli_commands.h"

#include "model/core/limits.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace gw::app {

namespace {

/// A JSON value as the file has it, for a sentence: 2.5, "8", true, null.
std::string jsonText(const QJsonValue &v)
{
    const QByteArray a = QJsonDocument(QJsonArray{ v }).toJson(QJsonDocument::Compact);
    return a.mid(1, a.size() - 2).toStdString();
}

} // namespace

QJsonObject readJson(const QString &path)
{
    model::limits::checkRegularFile(path.toStdString(), model::limits::kTextFileBytes); // not a FIFO that never ends
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw Failure{ path.toStdString() + ": cannot open the file: " + f.errorString().toStdString() };
    const QByteArray text = f.readAll();
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError) {
        const QByteArray before = text.left(error.offset);
        const int line = before.count('\n') + 1;
        const int column = error.offset - (before.lastIndexOf('\n') + 1) + 1;
        throw Failure{ path.toStdString() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": "
            + error.errorString().toStdString() };
    }
    if (!doc.isObject())
        throw Failure{ path.toStdString() + ": expected a JSON object" };
    return doc.object();
}

/// `key` of `o` as a number within [lowest, highest] (and whole when asked); `fallback` when the
/// key is absent. Anything else ("8", 2.5 for a count, -1e308) is a Failure naming the file and key.
double jsonNumber(const QJsonObject &o, const char *key, const std::string &file, double fallback, double lowest,
    double highest, bool whole)
{
    if (!o.contains(key))
        return fallback;
    const QJsonValue v = o[key];
    const double x = v.toDouble();
    if (!v.isDouble() || !std::isfinite(x) || x < lowest || x > highest || (whole && x != std::floor(x)))
        throw Failure{ file + ": \"" + key + "\" must be " + (whole ? "a whole number" : "a number") + " from "
            + QString::number(lowest).toStdString() + " to " + QString::number(highest).toStdString() + ", not "
            + jsonText(v) };
    return x;
}

} // namespace gw::app
