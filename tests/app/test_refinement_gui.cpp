// The Refine action as a supervisor uses it: it runs off the GUI thread with progress, can be
// cancelled, shows quality before and after, forces and the validation in its panel (a row per
// direction of gravity), draws the forces in the viewport, leaves the hand closed on the object and
// is one undo step; its panel plots each direction's run and replays it in the 3D view. On the
// paper's hand and the YCB golf ball.
#include "editing/document.h"
#include "refinement/refinement_controller.h"
#include "window/main_window.h"

#include "model/kinematics/kinematics.h"
#include "scene/scene_view.h"
#include "widgets/panels/joint_panel.h"
#include "widgets/refinement/refinement_panel.h"
#include "widgets/viewport/viewport.h"

#include <QAction>
#include <QCategoryAxis>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <filesystem>

using namespace gw;

namespace {

/// The chart's line series whose object names start with `prefix`, in the order they were added.
QList<QLineSeries *> seriesOf(QChartView *view, const QString &prefix)
{
    QList<QLineSeries *> out;
    for (QAbstractSeries *s : view->chart()->series())
        if (s->objectName().startsWith(prefix))
            out.push_back(qobject_cast<QLineSeries *>(s));
    return out;
}

/// The phases named along the top of a chart.
QStringList phaseLabels(QChartView *view)
{
    for (QAbstractAxis *a : view->chart()->axes(Qt::Horizontal))
        if (auto *c = qobject_cast<QCategoryAxis *>(a))
            return c->categoriesLabels();
    return {};
}

/// The waypoint of a grasp's path with this phase, null when there is none.
const model::GraspWaypoint *waypoint(const model::Grasp &g, const std::string &phase)
{
    for (const model::GraspWaypoint &w : g.path)
        if (w.phase == phase)
            return &w;
    return nullptr;
}

/// How far apart two poses are: metres plus radians.
double poseError(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b)
{
    return (a.translation() - b.translation()).norm() + Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

} // namespace

class TestRefinementGui : public QObject {
    Q_OBJECT

private:
    const QString m_world = QStringLiteral(GW_SOURCE_DIR "/tests/scripts/worlds/sdh_golf_ball.gwworld.xml");
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
    std::unique_ptr<app::Document> m_document;
    std::unique_ptr<app::MainWindow> m_window;

private slots:
    void init()
    {
        if (!std::filesystem::exists(GW_SHARED_DATA "/hands/schunk_sdh"))
            QSKIP("the shared hands and objects are not beside the project");
        m_settings = std::make_unique<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
        m_settings->clear();
        m_document = std::make_unique<app::Document>(model::PackagePath{});
        m_window = std::make_unique<app::MainWindow>(m_document.get(), m_settings.get(), false);
        m_window->resize(1200, 760);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->openFile(m_world));
    }

    void cleanup()
    {
        m_window.reset();
        m_document.reset();
    }

    void refineRunsInTheBackgroundAndIsOneUndoStep()
    {
        widgets::RefinementPanel *panel = m_window->refinementPanel();
        QSignalSpy finished(m_window->refinement(), &app::RefinementController::finished);
        const Eigen::VectorXd q0 = m_document->hand()->state.q;
        const Eigen::Isometry3d wrist0 = m_document->wristPose();
        const int steps = m_document->undoStack()->count();
        m_window->findChild<QAction *>("actionRefine")->trigger();
        QVERIFY(m_window->refinement()->isRunning());
        QVERIFY(panel->isRunning());
        QVERIFY(!panel->findChild<QPushButton *>("RefineButton")->isEnabled());
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().at(0).toBool(), true);
        QVERIFY(!panel->isRunning());

        QCOMPARE(m_document->undoStack()->count(), steps + 1);
        QCOMPARE(m_document->undoStack()->undoText(), QStringLiteral("Refine the grasp"));
        QCOMPARE(panel->qualityText(0, 1), QStringLiteral("3"));   // contacts after
        QCOMPARE(panel->qualityText(1, 1), QStringLiteral("yes")); // force closure after
        QCOMPARE(panel->qualityText(5, 1), QStringLiteral("6"));   // rank
        QVERIFY(panel->qualityText(2, 1).toDouble() >= panel->qualityText(2, 0).toDouble());
        QCOMPARE(panel->forceRows(), 3);
        QVERIFY2(panel->validationText().startsWith(
                     "Validation passed: held in 6 of 6 directions of gravity; the object drifted at most "),
            qPrintable(panel->validationText()));
        const app::RefinementRecord &r = m_document->refinement();
        QVERIFY(r.quality && r.quality->forceClosure);
        QVERIFY(r.validation && r.validation->passed);
        QCOMPARE(int(r.contacts.size()), 3);
        for (const model::GraspContact &c : r.contacts)
            QVERIFY(c.appliedForce.has_value());

        // The editor shows the grasp closed on the object: the hand, its joint sliders and the 3D
        // view take the refined grasp's joints (its "grasp" waypoint), not the preshape it closed from.
        const std::optional<model::Grasp> &stored = m_window->refinement()->refinedGrasp();
        QVERIFY(stored);
        const model::GraspWaypoint *touched = waypoint(*stored, "grasp");
        const model::GraspWaypoint *open = waypoint(*stored, "preshape");
        QVERIFY(touched && open);
        QCOMPARE(touched->joints, stored->joints);
        const model::KinematicModel &km = *m_document->hand()->model;
        const Eigen::VectorXd &q = m_document->hand()->state.q;
        double opened = 0.0;
        int rows = 0;
        QCOMPARE(stored->joints.size(), std::size_t(km.actuatedJoints().size()));
        for (const auto &[name, value] : stored->joints) {
            const int j = km.jointIndex(name);
            QVERIFY2(j >= 0, name.c_str());
            const int qi = km.joints()[j].qIndex;
            QVERIFY2(std::abs(q[qi] - value) < 1e-9,
                qPrintable(QString("%1: %2, not %3").arg(name.c_str()).arg(q[qi]).arg(value)));
            opened = std::max(opened, std::abs(open->joints.at(name) - value));
            if (const QDoubleSpinBox *spin = m_window->jointPanel()->spinBox(qi)) { // mimic joints have none
                QVERIFY(std::abs(spin->value() - value * 180.0 / M_PI) <= 0.05 + 1e-9);
                ++rows;
            }
        }
        QCOMPARE(rows, m_window->jointPanel()->rowCount());
        QVERIFY(opened > 1e-3); // the closing moved the fingers: the preshape is another configuration
        const scene::SceneView &view = m_window->viewport()->view();
        const int tip = m_document->hand()->hand->fingers[0].tipLink;
        QVERIFY(poseError(view.linkPose(m_window->sceneId(m_document->hand()), tip),
                    model::linkWorldPose(m_document->hand()->state, tip))
            < 1e-12);

        // The viewport draws the forces and cones; one undo gives back the grasp and clears them.
        const QImage refined = m_window->viewport()->renderImage();
        m_document->undoStack()->undo();
        QVERIFY(m_document->hand()->state.q == q0);
        QVERIFY(m_document->wristPose().isApprox(wrist0, 0.0));
        QVERIFY(!m_document->refinement().quality);
        QCOMPARE(panel->forceRows(), 0);
        const QImage plain = m_window->viewport()->renderImage();
        QVERIFY(refined != plain);
        m_document->undoStack()->redo();
        QVERIFY(m_document->refinement().quality);

        // The grasp the database would store carries the refinement while the hand stays put ...
        const model::Grasp refinedGrasp = m_document->grasp();
        QCOMPARE(refinedGrasp.provenance.method, std::string("refined"));
        QVERIFY(refinedGrasp.quality && refinedGrasp.quality->forceClosure);
        QVERIFY(refinedGrasp.validation && refinedGrasp.validation->passed);
        QCOMPARE(int(refinedGrasp.contacts.size()), 3);
        QVERIFY(refinedGrasp.contacts[0].appliedForce.has_value());
        // Its path is the closing as a robot executes it: the fingers' touch and squeeze come with it.
        for (const char *phase : { "preshape", "close", "grasp", "squeeze" }) {
            const model::GraspWaypoint *kept = waypoint(refinedGrasp, phase);
            const model::GraspWaypoint *made = waypoint(*stored, phase);
            QVERIFY2(kept && made, phase);
            for (const auto &[name, value] : made->joints)
                QVERIFY2(std::abs(kept->joints.at(name) - value) < 1e-9,
                    qPrintable(QString("%1 %2").arg(phase, name.c_str())));
        }
        // ... and not once a joint moves; putting the stored grasp back brings its record back.
        m_document->setJointValue(0, m_document->hand()->state.q[0] + 0.1);
        QVERIFY(!m_document->grasp().quality);
        QCOMPARE(m_document->grasp().provenance.method, std::string("supervised"));
        m_document->setGrasp(refinedGrasp, QStringLiteral("Load grasp"));
        QVERIFY(m_document->refinementIsCurrent());
        QCOMPARE(m_document->grasp().quality->epsilonL1, refinedGrasp.quality->epsilonL1);
        QCOMPARE(panel->forceRows(), 3);
    }

    void thePanelPlotsTheValidation()
    {
        QVERIFY(m_window->refinement()->runNow());
        const sim::ValidationResult *v = m_window->refinement()->validation();
        QVERIFY(v && v->passed);
        QCOMPARE(int(v->contacts.size()), 3);
        widgets::RefinementPanel *panel = m_window->refinementPanel();

        // One normal-force series per contact, named by its finger, a point per sample, over a
        // dashed line at its commanded force.
        auto *forces = panel->findChild<QChartView *>("ForceChart");
        QVERIFY(forces);
        const QList<QLineSeries *> force = seriesOf(forces, "force:");
        const QList<QLineSeries *> commanded = seriesOf(forces, "commanded:");
        QCOMPARE(force.size(), 3);
        QCOMPARE(commanded.size(), 3);
        const model::Hand &hand = *m_document->hand()->hand;
        for (int i = 0; i < 3; ++i) {
            const sim::ContactTrace &c = v->contacts[i];
            QVERIFY(c.samples.size() > 50);
            QCOMPARE(force[i]->count(), int(c.samples.size()));
            QCOMPARE(force[i]->name(), QString::fromStdString(hand.fingers[c.finger].name));
            QCOMPARE(force[i]->at(20).x(), c.samples[20].time);
            QCOMPARE(force[i]->at(20).y(), c.samples[20].normalForce);
            QCOMPARE(commanded[i]->count(), 2);
            QCOMPARE(commanded[i]->at(1).y(), c.commandedForce);
            QCOMPARE(commanded[i]->pen().style(), Qt::DashLine);
        }

        // The drift in mm and degrees to the validation's last sample, the tolerance on both axes
        // at one height, the phases named along the top.
        auto *drift = panel->findChild<QChartView *>("DriftChart");
        QVERIFY(drift);
        const QList<QLineSeries *> translation = seriesOf(drift, "translation");
        const QList<QLineSeries *> rotation = seriesOf(drift, "rotation");
        QCOMPARE(translation.size(), 1);
        QCOMPARE(rotation.size(), 1);
        QCOMPARE(translation[0]->count(), int(v->drift.size()));
        QCOMPARE(rotation[0]->count(), int(v->drift.size()));
        QCOMPARE(translation[0]->at(translation[0]->count() - 1).x(), v->drift.back().time);
        // The shown run's length (the validation's simulatedSeconds sums every direction's).
        QCOMPARE(translation[0]->at(translation[0]->count() - 1).x(), v->directions[v->shown].simulatedSeconds);
        QVERIFY(std::abs(translation[0]->at(10).y() - 1000.0 * v->drift[10].translation) < 1e-12);
        QVERIFY(std::abs(rotation[0]->at(10).y() - 180.0 / M_PI * v->drift[10].rotation) < 1e-12);
        const QList<QLineSeries *> tolerance = seriesOf(drift, "tolerance");
        QCOMPARE(tolerance.size(), 1);
        QCOMPARE(tolerance[0]->at(0).y(), 10.0);
        const QList<QAbstractAxis *> left = drift->chart()->axes(Qt::Vertical, translation[0]);
        const QList<QAbstractAxis *> right = drift->chart()->axes(Qt::Vertical, rotation[0]);
        QCOMPARE(left.size(), 1);
        QCOMPARE(right.size(), 1);
        QVERIFY(
            std::abs(static_cast<QValueAxis *>(left[0])->max() - static_cast<QValueAxis *>(right[0])->max()) < 1e-9);
        const QList<QAbstractAxis *> top = drift->chart()->axes(Qt::Horizontal);
        QCategoryAxis *phases = nullptr;
        for (QAbstractAxis *a : top)
            if (auto *c = qobject_cast<QCategoryAxis *>(a))
                phases = c;
        QVERIFY(phases);
        QCOMPARE(
            phases->categoriesLabels(), QStringList({ "settle", "lift", "hold", "shake x", "shake y", "shake z" }));
        QCOMPARE(phases->endValue("shake z"), v->phases.back().end);

        // Each contact's mean force, largest slip and whether it was lost.
        auto *table = panel->findChild<QTableWidget *>("ValidationContactsTable");
        QCOMPARE(table->rowCount(), 3);
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(table->item(i, 1)->text(), QString::number(v->contacts[i].meanForce, 'f', 2));
            QCOMPARE(table->item(i, 2)->text(), QString::number(v->contacts[i].maxSlip * 1000.0, 'f', 2));
            QCOMPARE(table->item(i, 3)->text(), QStringLiteral("held"));
        }

        // A row per direction of gravity, in the validation's order, with its verdict and drift;
        // the list above the plots starts at the shown run (every direction held: the first, -z).
        auto *gravity = panel->findChild<QTableWidget *>("GravityTable");
        auto *list = panel->findChild<QComboBox *>("GravityDirectionCombo");
        QVERIFY(gravity && list);
        QCOMPARE(int(v->directions.size()), 6);
        QCOMPARE(v->shown, 0);
        QCOMPARE(gravity->rowCount(), 6);
        const QStringList names = { "-z", "+z", "+x", "-x", "+y", "-y" };
        for (int i = 0; i < 6; ++i) {
            const sim::ValidationRun &d = v->directions[i];
            QCOMPARE(gravity->item(i, 0)->text(), names[i]);
            QCOMPARE(gravity->item(i, 1)->text(), QStringLiteral("yes"));
            QCOMPARE(gravity->item(i, 2)->text(), QString::number(d.maxTranslation * 1000.0, 'f', 1));
            QCOMPARE(gravity->item(i, 3)->text(), QString::number(d.maxRotation * 180.0 / M_PI, 'f', 1));
            QCOMPARE(gravity->item(i, 4)->text(), QString());
        }
        QCOMPARE(list->count(), 6);
        QCOMPARE(list->currentIndex(), 0);
        QCOMPARE(list->itemText(2), QStringLiteral("gravity along +x, held"));

        // Choosing +x plots its run: lift and hold without the shake, its own samples and forces.
        list->setCurrentIndex(2);
        const sim::ValidationRun &side = v->directions[2];
        QCOMPARE(m_window->refinement()->plottedRun(), &side);
        QCOMPARE(phaseLabels(drift), QStringList({ "settle", "lift", "hold" }));
        QCOMPARE(phaseLabels(forces), QStringList({ "settle", "lift", "hold" }));
        QCOMPARE(seriesOf(drift, "translation")[0]->count(), int(side.drift.size()));
        QCOMPARE(seriesOf(forces, "force:")[1]->at(20).y(), side.contacts[1].samples[20].normalForce);
        QCOMPARE(table->item(1, 1)->text(), QString::number(side.contacts[1].meanForce, 'f', 2));
        QCOMPARE(panel->findChild<QSlider *>("ReplaySlider")->maximum(), int(side.frames.size()) - 1);
        list->setCurrentIndex(0);
        QCOMPARE(m_window->refinement()->plottedRun()->direction, std::string("-z"));

        // Undone, the document's record is no longer this validation: no plots, no replay; redone,
        // they are back.
        m_document->undoStack()->undo();
        QVERIFY(!m_window->refinement()->validation());
        QCOMPARE(seriesOf(forces, "force:").size(), 0);
        QVERIFY(!panel->findChild<QSlider *>("ReplaySlider")->isEnabled());
        QVERIFY(!m_window->refinement()->plottedRun());
        m_document->undoStack()->redo();
        QCOMPARE(m_window->refinement()->validation(), v);
        QCOMPARE(seriesOf(forces, "force:").size(), 3);
    }

    void theReplayShowsAFrameWithoutEditingTheDocument()
    {
        QVERIFY(m_window->refinement()->runNow());
        const sim::ValidationResult *v = m_window->refinement()->validation();
        QVERIFY(v);
        widgets::RefinementPanel *panel = m_window->refinementPanel();
        auto *slider = panel->findChild<QSlider *>("ReplaySlider");
        QVERIFY(slider->isEnabled());
        QCOMPARE(slider->maximum(), int(v->frames.size()) - 1);
        // A frame at the start, then one at every drift sample.
        QCOMPARE(int(v->frames.size()), int(v->drift.size()) + 1);
        QCOMPARE(v->frames[1].time, v->drift[0].time);

        const model::Body &object = m_document->world().objects.front();
        const model::Body &hand = *m_document->hand();
        const int objectId = m_window->sceneId(&object), handId = m_window->sceneId(&hand);
        QVERIFY(objectId >= 0 && handId >= 0 && objectId != handId);
        const int tip = hand.hand->fingers[0].tipLink;
        const Eigen::Isometry3d objectPose = m_document->objectPose();
        const Eigen::VectorXd q = hand.state.q;
        const int steps = m_document->undoStack()->count();
        const scene::SceneView &view = m_window->viewport()->view();

        // A frame in the shaking: the object has moved off its pose in the document and the
        // fingers off their joints, so the comparisons below tell the two apart.
        const int k = int(v->frames.size()) - 5;
        const sim::ValidationFrame &f = v->frames[k];
        QVERIFY(poseError(f.object, objectPose) > 1e-5);
        QVERIFY((f.q - q).norm() > 1e-4);
        slider->setValue(k);
        QVERIFY(m_window->isReplaying());
        QCOMPARE(panel->replayFrame(), k);
        QVERIFY(poseError(view.linkPose(objectId, 0), f.object * object.state.linkPoses[0]) < 1e-9);
        model::KinematicState posed = hand.state;
        model::forwardKinematics(*hand.model, posed, f.q);
        QVERIFY(poseError(view.linkPose(handId, tip), model::linkWorldPose(posed, tip)) < 1e-9);
        QVERIFY(panel->findChild<QLabel *>("ReplayTimeLabel")
                    ->text()
                    .startsWith(QString::number(f.time, 'f', 2) + " s, shake z"));
        const QList<QLineSeries *> cursor = seriesOf(panel->findChild<QChartView *>("DriftChart"), "cursor");
        QCOMPARE(cursor.size(), 1);
        QCOMPARE(cursor[0]->count(), 2);
        QCOMPARE(cursor[0]->at(0).x(), f.time);
        // A display state: the document, its undo stack and the overlays' source are untouched.
        QCOMPARE(m_document->undoStack()->count(), steps);
        QVERIFY(m_document->objectPose().isApprox(objectPose, 0.0));
        QVERIFY(m_document->hand()->state.q == q);

        // Back to the grasp: the view shows the document again.
        auto *back = panel->findChild<QPushButton *>("BackToGraspButton");
        QVERIFY(back->isEnabled());
        back->click();
        QVERIFY(!m_window->isReplaying());
        QCOMPARE(panel->replayFrame(), -1);
        QVERIFY(!back->isEnabled());
        QCOMPARE(cursor[0]->count(), 0);
        QVERIFY(poseError(view.linkPose(objectId, 0), objectPose * object.state.linkPoses[0]) < 1e-12);
        QVERIFY(poseError(view.linkPose(handId, tip), model::linkWorldPose(hand.state, tip)) < 1e-12);

        // The replay follows the direction plotted: +z's frames, the object where that run had it.
        panel->findChild<QComboBox *>("GravityDirectionCombo")->setCurrentIndex(1);
        const sim::ValidationRun &up = v->directions[1];
        QCOMPARE(slider->maximum(), int(up.frames.size()) - 1);
        const int j = int(up.frames.size()) - 2;
        slider->setValue(j);
        QVERIFY(m_window->isReplaying());
        QVERIFY(poseError(view.linkPose(objectId, 0), up.frames[j].object * object.state.linkPoses[0]) < 1e-9);
        QVERIFY(panel->findChild<QLabel *>("ReplayTimeLabel")
                    ->text()
                    .startsWith(QString::number(up.frames[j].time, 'f', 2) + " s, hold"));
        // Choosing another direction ends it.
        panel->findChild<QComboBox *>("GravityDirectionCombo")->setCurrentIndex(0);
        QVERIFY(!m_window->isReplaying());
        QVERIFY(poseError(view.linkPose(objectId, 0), objectPose * object.state.linkPoses[0]) < 1e-12);

        // Any edit of the hand ends a replay too.
        slider->setValue(3);
        QVERIFY(poseError(view.linkPose(objectId, 0), v->frames[3].object * object.state.linkPoses[0]) < 1e-9);
        m_document->setJointValue(0, q[0] + 0.05);
        QVERIFY(!m_window->isReplaying());
        QCOMPARE(slider->value(), 0);
        QVERIFY(poseError(view.linkPose(objectId, 0), objectPose * object.state.linkPoses[0]) < 1e-12);
        QVERIFY(poseError(view.linkPose(handId, tip), model::linkWorldPose(m_document->hand()->state, tip)) < 1e-12);
    }

    void aWholeHandGraspIsHeldByTheThumbsForceControl()
    {
        m_document->setGraspType(QStringLiteral("whole-hand"));
        QVERIFY(m_window->refinement()->runNow());
        const QString text = m_window->refinementPanel()->validationText();
        const QRegularExpression holds("^Whole-hand force control holds: sdh_thumb\\S* pushes "
                                       "(\\d+\\.\\d\\d) N of (\\d+\\.\\d\\d) N, "
                                       "the object is at rest\\.\nValidation passed: ");
        const QRegularExpressionMatch m = holds.match(text);
        QVERIFY2(m.hasMatch(), qPrintable(text));
        QVERIFY(std::abs(m.captured(1).toDouble() - m.captured(2).toDouble()) <= 0.05 * m.captured(2).toDouble());
        QVERIFY(m_document->refinement().log.join("\n").contains("whole-hand force control: "));
        // A fingertip grasp has no force control to report.
        m_document->setGraspType(QStringLiteral("fingertip"));
        QVERIFY(m_window->refinement()->runNow());
        QVERIFY(m_window->refinementPanel()->validationText().startsWith("Validation passed: "));
    }

    void theSingleLiftIsTheOneDirectionDown()
    {
        m_window->refinement()->options().validation.directions = sim::GravityDirections::Down;
        QVERIFY(m_window->refinement()->runNow());
        widgets::RefinementPanel *panel = m_window->refinementPanel();
        QVERIFY2(panel->validationText().startsWith("Validation passed with gravity down only (the paper's single "
                                                    "lift): the object drifted "),
            qPrintable(panel->validationText()));
        QCOMPARE(m_document->refinement().validation->gravity, std::string("down"));
        auto *gravity = panel->findChild<QTableWidget *>("GravityTable");
        QCOMPARE(gravity->rowCount(), 1);
        QCOMPARE(gravity->item(0, 0)->text(), QStringLiteral("down"));
        QCOMPARE(gravity->item(0, 1)->text(), QStringLiteral("yes"));
        QVERIFY(!panel->findChild<QComboBox *>("GravityDirectionCombo")->isVisibleTo(panel));
        QCOMPARE(phaseLabels(panel->findChild<QChartView *>("DriftChart")),
            QStringList({ "settle", "lift", "hold", "shake x", "shake y", "shake z" }));
    }

    void cancelLeavesTheGraspAsItWas()
    {
        QSignalSpy finished(m_window->refinement(), &app::RefinementController::finished);
        const int steps = m_document->undoStack()->count();
        QVERIFY(m_window->refinement()->start());
        m_window->refinementPanel()->findChild<QPushButton *>("CancelRefineButton")->click();
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().at(0).toBool(), false);
        QCOMPARE(finished.first().at(1).toString(), QStringLiteral("Refinement cancelled"));
        QCOMPARE(m_document->undoStack()->count(), steps);
        QVERIFY(!m_document->refinement().quality);
    }

    void closingTheWindowWhileRefiningWaitsForItAndLosesNothing()
    {
        const int steps = m_document->undoStack()->count();
        QVERIFY(m_window->refinement()->start());
        QTest::qWait(50); // the work is under way, progress queued
        m_window.reset(); // cancels, waits for the thread, and drops what it would have applied
        QCOMPARE(m_document->undoStack()->count(), steps);
        QVERIFY(m_document->hand());
    }

    void openingAWorldStartsAFreshGrasp()
    {
        QVERIFY(m_window->refinement()->runNow());
        m_document->setGraspType(QStringLiteral("whole-hand"));
        QVERIFY(m_document->refinement().quality);
        QVERIFY(m_window->openFile(m_world));
        QCOMPARE(m_document->graspType(), QStringLiteral("fingertip"));
        QVERIFY(!m_document->refinement().quality);
        QCOMPARE(m_window->refinementPanel()->forceRows(), 0);
    }

    void refineWithoutAnObjectSaysWhy()
    {
        m_document->clear();
        QString error;
        QVERIFY(!m_window->refinement()->start(&error));
        QCOMPARE(error, QStringLiteral("there is no hand to refine"));
    }
};

QTEST_MAIN(TestRefinementGui)
#include "test_refinement_gui.moc"
