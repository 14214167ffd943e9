#include "scripting/script_database_api.h"
#include "scripting/script_values.h"

#include "database/database_controller.h"
#include "editing/document.h"

#include "widgets/database/database_browser.h"

#include <QJSEngine>
#include <QUndoStack>

namespace gw::app {

namespace {

/// A pose as its 16 matrix numbers, row by row: exact, so that entries compare bit for bit.
QJSValue matrix(QJSEngine *engine, const Eigen::Isometry3d &pose)
{
    QJSValue a = engine->newArray(16);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            a.setProperty(quint32(r * 4 + c), pose.matrix()(r, c));
    return a;
}

QJSValue joints(QJSEngine *engine, const model::JointValues &values)
{
    QJSValue o = engine->newObject();
    for (const auto &[name, value] : values)
        o.setProperty(QString::fromStdString(name), value);
    return o;
}

QJSValue graspValue(QJSEngine *engine, const model::Grasp &g)
{
    QJSValue o = engine->newObject();
    o.setProperty("name", QString::fromStdString(g.name));
    o.setProperty("type", QString::fromStdString(g.type));
    o.setProperty("hand", QString::fromStdString(g.hand));
    o.setProperty("wrist", matrix(engine, g.wrist));
    o.setProperty("preshape", QString::fromStdString(g.preshape));
    o.setProperty("joints", joints(engine, g.joints));
    QJSValue path = engine->newArray(static_cast<uint>(g.path.size()));
    for (std::size_t i = 0; i < g.path.size(); ++i) {
        QJSValue w = engine->newObject();
        w.setProperty("phase", QString::fromStdString(g.path[i].phase));
        w.setProperty("time", g.path[i].time);
        w.setProperty("joints", joints(engine, g.path[i].joints));
        w.setProperty("wrist", matrix(engine, g.path[i].wrist));
        path.setProperty(quint32(i), w);
    }
    o.setProperty("path", path);
    QJSValue contacts = engine->newArray(static_cast<uint>(g.contacts.size()));
    for (std::size_t i = 0; i < g.contacts.size(); ++i) {
        const model::GraspContact &c = g.contacts[i];
        QJSValue v = engine->newObject();
        v.setProperty("finger", QString::fromStdString(c.finger));
        v.setProperty("link", QString::fromStdString(c.link));
        v.setProperty("point", toArray(engine, c.point));
        v.setProperty("normal", toArray(engine, c.normal));
        v.setProperty("force", c.force);
        v.setProperty("active", c.active);
        contacts.setProperty(quint32(i), v);
    }
    o.setProperty("contacts", contacts);
    o.setProperty("algorithm", QString::fromStdString(g.algorithm));
    QJSValue parameters = engine->newObject();
    for (const auto &[key, value] : g.parameters)
        parameters.setProperty(QString::fromStdString(key), QString::fromStdString(value));
    o.setProperty("parameters", parameters);
    if (g.quality) {
        QJSValue q = engine->newObject();
        q.setProperty("forceClosure", g.quality->forceClosure);
        q.setProperty("epsilonL1", g.quality->epsilonL1);
        q.setProperty("volumeL1", g.quality->volumeL1);
        q.setProperty("rank", g.quality->graspMatrixRank);
        o.setProperty("quality", q);
    }
    if (g.validation) {
        QJSValue v = engine->newObject();
        v.setProperty("passed", g.validation->passed);
        v.setProperty("reason", QString::fromStdString(g.validation->reason));
        const auto &studies = g.validation->studies;
        QJSValue list = engine->newArray(uint(studies.size()));
        for (std::size_t i = 0; i < studies.size(); ++i) {
            const model::StudyRecord &s = studies[i];
            QJSValue study = engine->newObject();
            study.setProperty("name", QString::fromStdString(s.name));
            study.setProperty("kind", QString::fromStdString(s.kind));
            study.setProperty("time", QString::fromStdString(s.time));
            study.setProperty("handFollows", s.handFollows);
            study.setProperty("palmOffset", s.palmOffset);
            study.setProperty("count", int(s.trials.size()));
            study.setProperty("passed", s.passed);
            study.setProperty("low", s.low);
            study.setProperty("high", s.high);
            list.setProperty(quint32(i), study);
        }
        v.setProperty("studies", list);
        o.setProperty("validation", v);
    }
    QJSValue p = engine->newObject();
    p.setProperty("author", QString::fromStdString(g.provenance.author));
    p.setProperty("time", QString::fromStdString(g.provenance.time));
    p.setProperty("method", QString::fromStdString(g.provenance.method));
    p.setProperty("note", QString::fromStdString(g.provenance.note));
    o.setProperty("provenance", p);
    return o;
}

QJSValue entryValue(QJSEngine *engine, const model::DatabaseEntry &e)
{
    QJSValue o = engine->newObject();
    o.setProperty("name", QString::fromStdString(e.name));
    o.setProperty("family", QString::fromStdString(e.family));
    o.setProperty("href", QString::fromStdString(e.href));
    QJSValue d = engine->newArray(static_cast<uint>(e.descriptor.size()));
    for (std::size_t i = 0; i < e.descriptor.size(); ++i)
        d.setProperty(quint32(i), static_cast<double>(e.descriptor[i]));
    o.setProperty("descriptor", d);
    o.setProperty("surface", surfaceValue(engine, e.surface));
    o.setProperty("mass", e.mass ? QJSValue(*e.mass) : QJSValue(QJSValue::NullValue));
    o.setProperty("shape", e.shape.has_value());
    QJSValue grasps = engine->newArray(static_cast<uint>(e.grasps.size()));
    for (std::size_t i = 0; i < e.grasps.size(); ++i)
        grasps.setProperty(quint32(i), graspValue(engine, e.grasps[i]));
    o.setProperty("grasps", grasps);
    return o;
}

} // namespace

DatabaseApi::DatabaseApi(DatabaseController *controller, QJSEngine *engine, QObject *parent)
    : QObject(parent)
    , m_controller(controller)
    , m_engine(engine)
{
}

bool DatabaseApi::check(const char *function)
{
    if (m_controller->database())
        return true;
    m_engine->throwError(QJSValue::GenericError, tr("%1: no database is open").arg(function));
    return false;
}

void DatabaseApi::failed(bool ok, const QString &error)
{
    if (!ok)
        m_engine->throwError(QJSValue::GenericError, error);
}

QString DatabaseApi::name() const
{
    return m_controller->database() ? QString::fromStdString(m_controller->database()->name()) : QString();
}

QString DatabaseApi::path() const
{
    return m_controller->database() ? QString::fromStdString(m_controller->database()->rootFile().string()) : QString();
}

QString DatabaseApi::hand() const
{
    return m_controller->database() ? QString::fromStdString(m_controller->database()->handName()) : QString();
}

int DatabaseApi::size() const
{
    return m_controller->database() ? static_cast<int>(m_controller->database()->size()) : 0;
}

bool DatabaseApi::dirty() const
{
    return m_controller->isModified();
}

int DatabaseApi::undoCount() const
{
    return m_controller->undoStack()->count();
}

int DatabaseApi::undoIndex() const
{
    return m_controller->undoStack()->index();
}

void DatabaseApi::undo()
{
    if (check("database.undo"))
        m_controller->undoStack()->undo();
}

void DatabaseApi::redo()
{
    if (check("database.redo"))
        m_controller->undoStack()->redo();
}

QJSValue DatabaseApi::entries()
{
    if (!check("database.entries"))
        return {};
    std::vector<model::DatabaseEntry> all;
    try {
        all = m_controller->allEntries();
    } catch (const std::exception &e) {
        m_engine->throwError(QJSValue::GenericError, QString::fromStdString(e.what()));
        return {};
    }
    QJSValue list = m_engine->newArray(static_cast<uint>(all.size()));
    for (std::size_t i = 0; i < all.size(); ++i) {
        QJSValue o = m_engine->newObject();
        o.setProperty("name", QString::fromStdString(all[i].name));
        o.setProperty("family", QString::fromStdString(all[i].family));
        o.setProperty("grasps", static_cast<int>(all[i].grasps.size()));
        QStringList types;
        for (const model::Grasp &g : all[i].grasps)
            if (!types.contains(QString::fromStdString(g.type)))
                types << QString::fromStdString(g.type);
        o.setProperty("types", m_engine->toScriptValue(types));
        list.setProperty(quint32(i), o);
    }
    return list;
}

QJSValue DatabaseApi::entry(const QString &name)
{
    if (!check("database.entry"))
        return {};
    try {
        if (const std::optional<model::DatabaseEntry> e = m_controller->database()->find(name.toStdString()))
            return entryValue(m_engine, *e);
    } catch (const std::exception &e) {
        m_engine->throwError(QJSValue::GenericError, QString::fromStdString(e.what()));
        return {};
    }
    return QJSValue(QJSValue::NullValue);
}

QJSValue DatabaseApi::query(int k, const QString &type)
{
    if (!check("database.query"))
        return {};
    const model::GraspObject *object = m_controller->document()->object();
    if (!object) {
        m_engine->throwError(QJSValue::GenericError, tr("database.query: there is no object to match"));
        return {};
    }
    try {
        const model::QueryResult r = app::findSimilar(*m_controller->database(), *object, k, type.toStdString());
        QJSValue list = m_engine->newArray(static_cast<uint>(r.hits.size()));
        for (std::size_t i = 0; i < r.hits.size(); ++i) {
            QJSValue o = m_engine->newObject();
            o.setProperty("name", QString::fromStdString(r.hits[i].entry.name));
            o.setProperty("family", QString::fromStdString(r.hits[i].entry.family));
            o.setProperty("distance", r.hits[i].distance);
            list.setProperty(quint32(i), o);
        }
        return list;
    } catch (const std::exception &e) {
        m_engine->throwError(QJSValue::GenericError, QString::fromStdString(e.what()));
        return {};
    }
}

QJSValue DatabaseApi::findSimilar(int k)
{
    if (!check("database.findSimilar"))
        return {};
    model::QueryResult r;
    QString error;
    if (!m_controller->findSimilar(k, &r, &error)) {
        m_engine->throwError(QJSValue::GenericError, tr("database.findSimilar: %1").arg(error));
        return {};
    }
    const auto &components = m_controller->database()->components();
    QJSValue list = m_engine->newArray(static_cast<uint>(r.hits.size()));
    for (std::size_t i = 0; i < r.hits.size(); ++i) {
        const model::QueryHit &h = r.hits[i];
        QJSValue o = m_engine->newObject();
        o.setProperty("name", QString::fromStdString(h.entry.name));
        o.setProperty("family", QString::fromStdString(h.entry.family));
        o.setProperty("distance", h.distance);
        QJSValue parts = m_engine->newObject();
        for (std::size_t c = 0; c < h.components.size() && c < components.size(); ++c)
            parts.setProperty(QString::fromStdString(components[c].name), h.components[c]);
        o.setProperty("components", parts);
        QJSValue grasps = m_engine->newArray(uint(h.entry.grasps.size()));
        for (std::size_t g = 0; g < h.entry.grasps.size(); ++g) {
            QJSValue x = m_engine->newObject();
            x.setProperty("name", QString::fromStdString(h.entry.grasps[g].name));
            x.setProperty("type", QString::fromStdString(h.entry.grasps[g].type));
            x.setProperty("algorithm", QString::fromStdString(h.entry.grasps[g].algorithm));
            grasps.setProperty(quint32(g), x);
        }
        o.setProperty("grasps", grasps);
        list.setProperty(quint32(i), o);
    }
    return list;
}

QString DatabaseApi::addCurrentGrasp(const QString &family)
{
    if (!check("database.addCurrentGrasp"))
        return {};
    QString error, entry;
    const bool ok = m_controller->addCurrentGrasp(family, &error, &entry);
    failed(ok, error);
    return ok ? entry : QString();
}

int DatabaseApi::exportGrasps(const QString &path, const QString &format, const QString &entry)
{
    if (!check("database.exportGrasps"))
        return 0;
    QString error;
    int n = 0;
    const bool ok = m_controller->exportGrasps(path, format, entry, &error, &n);
    failed(ok, error);
    return n;
}

int DatabaseApi::importGrasps(const QString &path, const QString &format, const QString &entry)
{
    if (!check("database.importGrasps"))
        return 0;
    QString error;
    int n = 0;
    const bool ok = m_controller->importGrasps(path, format, entry, &error, &n);
    failed(ok, error);
    return n;
}

void DatabaseApi::select(const QString &entry, int grasp)
{
    if (!check("database.select"))
        return;
    if (!m_controller->browser()->reveal(entry, grasp))
        return m_engine->throwError(
            QJSValue::RangeError, tr("database.select: the database has no entry '%1'").arg(entry));
    if (grasp >= 0) {
        QString error;
        failed(m_controller->loadGrasp(entry, grasp, &error), error);
    }
}

void DatabaseApi::loadGrasp(const QString &entry, int grasp)
{
    QString error;
    if (check("database.loadGrasp"))
        failed(m_controller->loadGrasp(entry, grasp, &error), error);
}

void DatabaseApi::rename(const QString &from, const QString &to)
{
    QString error;
    if (check("database.rename"))
        failed(m_controller->renameEntry(from, to, &error), error);
}

void DatabaseApi::remove(const QString &name)
{
    QString error;
    if (check("database.remove"))
        failed(m_controller->removeEntry(name, &error), error);
}

void DatabaseApi::move(const QString &name, const QJSValue &leaf)
{
    if (!check("database.move"))
        return;
    model::NodePath path;
    const int n = leaf.property("length").toInt();
    for (int i = 0; i < n; ++i)
        path.push_back(leaf.property(quint32(i)).toInt());
    QString error;
    failed(m_controller->moveEntry(name, path, &error), error);
}

QJSValue DatabaseApi::leaves()
{
    if (!check("database.leaves"))
        return {};
    const auto all = m_controller->leaves();
    QJSValue list = m_engine->newArray(static_cast<uint>(all.size()));
    for (std::size_t i = 0; i < all.size(); ++i) {
        QJSValue o = m_engine->newObject();
        QJSValue p = m_engine->newArray(static_cast<uint>(all[i].first.size()));
        for (std::size_t j = 0; j < all[i].first.size(); ++j)
            p.setProperty(quint32(j), all[i].first[j]);
        o.setProperty("path", p);
        o.setProperty("label", all[i].second);
        list.setProperty(quint32(i), o);
    }
    return list;
}

void DatabaseApi::save()
{
    QString error;
    if (check("database.save"))
        failed(m_controller->save(&error), error);
}

void DatabaseApi::saveAs(const QString &path)
{
    QString error;
    if (check("database.saveAs"))
        failed(m_controller->saveAs(path, &error), error);
}

void DatabaseApi::revert()
{
    QString error;
    if (check("database.revert"))
        failed(m_controller->revert(&error), error);
}

void DatabaseApi::close()
{
    m_controller->close();
}

QJSValue DatabaseApi::cache()
{
    if (!check("database.cache"))
        return {};
    const model::CacheStats s = m_controller->database()->cacheStats();
    QJSValue o = m_engine->newObject();
    o.setProperty("used", static_cast<double>(s.bytesUsed) / (1024.0 * 1024.0));
    o.setProperty("budget", static_cast<double>(s.budget) / (1024.0 * 1024.0));
    o.setProperty("loadedSubtrees", static_cast<int>(s.loadedSubtrees));
    o.setProperty("evictions", static_cast<int>(s.evictions));
    o.setProperty("text", m_controller->cacheText());
    return o;
}

void DatabaseApi::setCacheBudget(int megabytes)
{
    if (megabytes < 1)
        return m_engine->throwError(QJSValue::RangeError, tr("database.setCacheBudget: the budget is 1 MB or more"));
    m_controller->setCacheBudgetMB(megabytes);
}

} // namespace gw::app
