// The JSON inputs of the batch commands (quality --contacts, hand fk --joints, hand ik --targets):
// read only from regular files within the limits, their numbers checked strictly. Qt Core and the
// model library only, so that tests/fuzz/fuzz_json_inputs builds it without the rest of the app.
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

Eigen::Vector3d vector3(const QJsonValue &v, const std::string &what)
{
    const QJsonArray a = v.toArray();
    if (a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble())
        throw Failure{ what + ": expected three finite numbers" };
    const Eigen::Vector3d x(a[0].toDouble(), a[1].toDouble(), a[2].toDouble());
    if (!x.allFinite()) // Qt's parser refuses 1e400; a value that is not finite must not pass all the same
        throw Failure{ what + ": expected three finite numbers" };
    return x;
}

QualityInput readQualityInput(const QString &contactsFile)
{
    const std::string file = contactsFile.toStdString();
    const QJsonObject input = readJson(contactsFile);
    QualityInput in;
    std::vector<sim::Contact> &contacts = in.contacts;
    sim::QualityOptions &options = in.options;
    const QJsonArray list = input["contacts"].toArray();
    if (std::size_t(list.size()) > model::limits::kContacts)
        throw Failure{ file + ": " + std::to_string(list.size()) + " contacts are more than the "
            + std::to_string(model::limits::kContacts) + " a grasp may have (docs/file-formats.md, Limits)" };
    for (int i = 0; i < list.size(); ++i) {
        const QJsonObject c = list[i].toObject();
        const std::string where = file + ": contact " + std::to_string(i);
        const Eigen::Vector3d n = vector3(c["normal"], where + ": normal");
        const double length = n.stableNorm(); // 1e300 in each coordinate does not overflow
        if (!(length > 1e-12))
            throw Failure{ where + ": the normal has no length" };
        contacts.push_back({ vector3(c["point"], where + ": point"), n / length });
    }
    if (contacts.empty())
        throw Failure{ file + ": no contacts" };
    options.friction = jsonNumber(input, "friction", file, options.friction, 0.0, 10.0, false);
    options.coneEdges
        = int(jsonNumber(input, "coneEdges", file, options.coneEdges, 3, model::limits::kConeEdges, true));
    if (input.contains("center"))
        options.center = vector3(input["center"], file + ": center");
    if (input.contains("torqueScale"))
        options.torqueScale = jsonNumber(input, "torqueScale", file, 0.0, 1e-6, 1e6, false);
    if (contacts.size() * std::size_t(options.coneEdges) > model::limits::kContactWrenches)
        throw Failure{ file + ": " + std::to_string(contacts.size()) + " contacts of "
            + std::to_string(options.coneEdges) + " cone edges are more than the "
            + std::to_string(model::limits::kContactWrenches)
            + " contact wrenches a quality takes (docs/file-formats.md, Limits)" };
    return in;
}

} // namespace gw::app
