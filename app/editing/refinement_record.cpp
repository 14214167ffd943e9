// The one place a refinement record is made and given back: from a refinement's result, from a
// stored grasp, and into the grasp the document makes.
#include "editing/refinement_record.h"

#include "model/bodies/hand.h"
#include "sim/refinement/refinement.h"

#include <QCoreApplication>

namespace gw::app {

namespace {

std::vector<double> values(const Eigen::VectorXd &q)
{
    return { q.data(), q.data() + q.size() };
}

std::vector<double> values(const Eigen::Isometry3d &wrist)
{
    const Eigen::Matrix4d w = wrist.matrix();
    return { w.data(), w.data() + 16 };
}

QString tr(const char *text)
{
    return QCoreApplication::translate("gw::app::RefinementRecord", text);
}

} // namespace

bool RefinementRecord::describes(const Eigen::VectorXd &configuration, const Eigen::Isometry3d &wristPose) const
{
    return q == values(configuration) && wrist == values(wristPose);
}

void RefinementRecord::stamp(const Eigen::VectorXd &configuration, const Eigen::Isometry3d &wristPose)
{
    q = values(configuration);
    wrist = values(wristPose);
}

void RefinementRecord::storeInto(model::Grasp &grasp) const
{
    grasp.contacts = contacts;
    grasp.quality = quality;
    grasp.validation = validation;
}

RefinementRecord recordOfGrasp(const model::Grasp &grasp, const Eigen::VectorXd &q, const Eigen::Isometry3d &wrist)
{
    RefinementRecord r;
    if (!grasp.quality)
        return r;
    r.contacts = grasp.contacts;
    r.quality = grasp.quality;
    r.validation = grasp.validation;
    r.contactsBefore = int(grasp.contacts.size());
    r.stamp(q, wrist);
    return r;
}

RefinementRecord recordOfRefinement(const sim::RefinementResult &result, const model::Grasp &stored,
    const model::Hand &hand, double friction, int coneEdges)
{
    RefinementRecord r;
    r.contacts = stored.contacts;
    r.before = sim::qualityRecord(result.before, friction, coneEdges);
    r.quality = stored.quality;
    r.validation = stored.validation;
    for (const std::string &line : result.log)
        r.log << QString::fromStdString(line);
    r.contactsBefore = result.contactsBefore;
    if (result.wholeHand) {
        const sim::ForceControlResult &w = *result.wholeHand;
        const QString finger = QString::fromStdString(hand.fingers[w.active].name);
        r.wholeHand = w.holds ? tr("Whole-hand force control holds: %1 pushes %2 N of %3 N, the object is at rest.")
                                    .arg(finger)
                                    .arg(w.meanActiveReading, 0, 'f', 2)
                                    .arg(w.targetForce, 0, 'f', 2)
                              : tr("Whole-hand force control does not hold: %1 pushes %2 N of %3 N, the object "
                                   "moves at %4 mm/s.")
                                    .arg(finger)
                                    .arg(w.meanActiveReading, 0, 'f', 2)
                                    .arg(w.targetForce, 0, 'f', 2)
                                    .arg(w.finalSpeed * 1000.0, 0, 'f', 1);
    }
    return r;
}

} // namespace gw::app
