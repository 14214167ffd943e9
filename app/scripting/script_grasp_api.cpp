// `grasp` of the JavaScript API: the grasp being made, its type, alignment, finger path, contacts and
// refinement.
#include "scripting/script_api.h"
#include "scripting/script_values.h"

#include "database/database_controller.h"
#include "editing/document.h"
#include "refinement/refinement_controller.h"

#include <QJSEngine>

namespace gw::app {

GraspApi::GraspApi(Document *document, QJSEngine *engine, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_engine(engine)
{
}

QString GraspApi::type() const
{
    return m_document->graspType();
}

void GraspApi::setType(const QString &type)
{
    if (type != "fingertip" && type != "whole-hand")
        return m_engine->throwError(
            QJSValue::RangeError, tr("grasp.type is \"fingertip\" or \"whole-hand\", not \"%1\"").arg(type));
    m_document->setGraspType(type);
}

void GraspApi::align(const QString &kind, const QJSValue &targets)
{
    QString error;
    bool ok = false;
    if (kind == "spherical" || kind == "cylindrical") {
        ok = m_document->align(kind == "cylindrical", &error);
    } else if (kind == "points") {
        std::vector<Eigen::Vector3d> points;
        const int n = targets.property("length").toInt();
        for (int i = 0; i < n; ++i) {
            bool good = false;
            points.push_back(toVector(targets.property(quint32(i)), &good));
            if (!good)
                return m_engine->throwError(
                    QJSValue::TypeError, tr("grasp.align: target %1 is not three finite numbers").arg(i));
        }
        ok = m_document->alignToPoints(points, &error);
    } else {
        return m_engine->throwError(QJSValue::RangeError,
            tr("grasp.align: the kind is \"spherical\", \"cylindrical\" or \"points\", not \"%1\"").arg(kind));
    }
    if (!ok)
        m_engine->throwError(QJSValue::GenericError, tr("grasp.align: %1").arg(error));
}

void GraspApi::seedFromTemplate()
{
    QString error;
    if (!m_document->seedFromTemplate(&error))
        m_engine->throwError(QJSValue::GenericError, tr("grasp.seedFromTemplate: %1").arg(error));
}

int GraspApi::finger(const QString &name, const char *function)
{
    const model::Body *hand = m_document->hand();
    if (hand && hand->hand)
        for (std::size_t f = 0; f < hand->hand->fingers.size(); ++f)
            if (QString::fromStdString(hand->hand->fingers[f].name) == name)
                return static_cast<int>(f);
    m_engine->throwError(QJSValue::RangeError, tr("%1: the hand has no finger '%2'").arg(function, name));
    return -1;
}

void GraspApi::recordWaypoint(const QString &phase)
{
    if (!m_document->hand())
        return m_engine->throwError(QJSValue::GenericError, tr("grasp.recordWaypoint: no hand is loaded"));
    m_document->recordWaypoint(phase);
}

void GraspApi::removeWaypoint(int index)
{
    if (index < 0 || index >= static_cast<int>(m_document->fingerPath().size()))
        return m_engine->throwError(
            QJSValue::RangeError, tr("grasp.removeWaypoint: there is no waypoint %1").arg(index));
    m_document->removeWaypoint(index);
}

QJSValue GraspApi::waypoints()
{
    const auto &path = m_document->fingerPath();
    QJSValue list = m_engine->newArray(static_cast<uint>(path.size()));
    for (std::size_t i = 0; i < path.size(); ++i) {
        QJSValue w = m_engine->newObject();
        w.setProperty("phase", path[i].phase);
        w.setProperty("time", path[i].time);
        list.setProperty(quint32(i), w);
    }
    return list;
}

QJSValue GraspApi::jointsAt(double time)
{
    const model::Body *hand = m_document->hand();
    QJSValue out = m_engine->newObject();
    if (!hand)
        return out;
    const Eigen::VectorXd q = m_document->pathAt(time).first;
    for (int j : hand->model->actuatedJoints())
        if (hand->model->joints()[j].qSize == 1)
            out.setProperty(QString::fromStdString(hand->model->joints()[j].name), q[hand->model->joints()[j].qIndex]);
    return out;
}

void GraspApi::setContact(const QString &name, double force, bool active)
{
    const int f = finger(name, "grasp.setContact");
    if (f >= 0 && !m_document->setContact(f, { force, active }))
        m_engine->throwError(
            QJSValue::RangeError, tr("grasp.setContact: the force must be a finite number of newtons, 0 or more"));
}

QJSValue GraspApi::contact(const QString &name)
{
    const int f = finger(name, "grasp.contact");
    if (f < 0)
        return {};
    const ContactSetting c
        = f < static_cast<int>(m_document->contacts().size()) ? m_document->contacts()[f] : ContactSetting{};
    QJSValue o = m_engine->newObject();
    o.setProperty("force", c.force);
    o.setProperty("active", c.active);
    return o;
}

QJSValue GraspApi::refine(const QJSValue &options)
{
    if (!m_refinement) {
        m_engine->throwError(QJSValue::GenericError, tr("grasp.refine: no refinement manager"));
        return {};
    }
    sim::RefinementOptions &o = m_refinement->options();
    const sim::RefinementOptions saved = o;
    if (options.hasProperty("validate"))
        o.validate = options.property("validate").toBool();
    if (options.hasProperty("maxIterations"))
        o.maxIterations = options.property("maxIterations").toInt();
    QString error;
    const bool ok = m_refinement->runNow(&error);
    o = saved;
    if (!ok) {
        m_engine->throwError(QJSValue::GenericError, tr("grasp.refine: %1").arg(error));
        return {};
    }
    const RefinementRecord &r = m_document->refinement();
    QJSValue out = m_engine->newObject();
    out.setProperty("forceClosure", r.quality && r.quality->forceClosure);
    out.setProperty("epsilonBefore", r.before ? r.before->epsilonL1 : 0.0);
    out.setProperty("epsilonAfter", r.quality ? r.quality->epsilonL1 : 0.0);
    out.setProperty("contacts", int(r.contacts.size()));
    QJSValue forces = m_engine->newArray(uint(r.contacts.size()));
    for (std::size_t i = 0; i < r.contacts.size(); ++i) {
        const model::GraspContact &c = r.contacts[i];
        QJSValue f = m_engine->newObject();
        f.setProperty("finger", QString::fromStdString(c.finger));
        f.setProperty("normal", c.force);
        f.setProperty("force", toArray(m_engine, c.appliedForce.value_or(Eigen::Vector3d::Zero())));
        forces.setProperty(quint32(i), f);
    }
    out.setProperty("forces", forces);
    if (r.validation) {
        QJSValue v = m_engine->newObject();
        v.setProperty("passed", r.validation->passed);
        v.setProperty("reason", QString::fromStdString(r.validation->reason));
        v.setProperty("maxTranslation", r.validation->maxTranslation);
        v.setProperty("maxRotation", r.validation->maxRotation);
        // Every direction of gravity it ran in; the paper's single lift is one.
        const std::vector<model::GravityVerdict> &ran = r.validation->directions;
        int held = 0;
        for (const model::GravityVerdict &d : ran)
            held += d.passed;
        v.setProperty("directions", ran.empty() ? 1 : int(ran.size()));
        v.setProperty("directionsHeld", ran.empty() ? int(r.validation->passed) : held);
        out.setProperty("validation", v);
    }
    return out;
}

} // namespace gw::app

namespace gw::app {

QJSValue GraspApi::transferFrom(const QString &entry, int index, const QJSValue &options)
{
    auto error = [this](const QString &why) {
        m_engine->throwError(QJSValue::GenericError, tr("grasp.transferFrom: %1").arg(why));
        return QJSValue();
    };
    if (!m_database || !m_database->database())
        return error(tr("no database is open"));
    std::optional<model::DatabaseEntry> found;
    QString why;
    try {
        found = m_database->database()->find(entry.toStdString());
    } catch (const std::exception &e) {
        return error(QString::fromStdString(e.what()));
    }
    if (!found)
        return error(tr("the database has no entry '%1'").arg(entry));
    const bool refine = !options.hasProperty("refine") || options.property("refine").toBool();
    model::QueryHit hit;
    hit.entry = std::move(*found);
    TransferRequest request;
    request.grasp = std::size_t(std::max(0, index));
    request.interpolate = false;
    const std::optional<ProposedGrasp> p = m_database->propose({ hit }, request, refine, &why);
    if (!p)
        return error(why);
    m_database->useProposal(*p, entry);
    QJSValue out = m_engine->newObject();
    out.setProperty("entry", entry);
    out.setProperty("frame", QString::fromStdString(p->transfer.frame));
    out.setProperty("fit", p->transfer.fit);
    out.setProperty("scale", toArray(m_engine, p->transfer.scale));
    if (p->refinement) {
        const auto &v = p->refinement->result.validation;
        out.setProperty("passed", p->passed());
        out.setProperty("reason", QString::fromStdString(v ? v->reason : std::string()));
        out.setProperty("epsilon", p->refinement->result.after.epsilonL1);
    }
    return out;
}

} // namespace gw::app
