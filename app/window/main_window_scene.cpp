// The main window's 3D view kept in step with the document: the scene rebuilt from the world, the
// hand's pose, the overlays (contacts, forces, frames, handles) and the replay of a validation.
#include "window/main_window.h"

#include "editing/document.h"
#include "refinement/refinement_controller.h"

#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"
#include "scene/scene_view.h"
#include "sim/validation/validation.h"
#include "widgets/panels/joint_panel.h"
#include "widgets/panels/object_panel.h"
#include "widgets/panels/pose_panels.h"
#include "widgets/refinement/refinement_panel.h"
#include "widgets/viewport/viewport.h"

#include <QLabel>
#include <QStatusBar>

namespace gw::app {

void MainWindow::syncOverlays()
{
    scene::SceneView &view = m_viewport->view();
    if (m_replaying) { // handles, contacts and forces belong to the grasp, not to a moment of its run
        m_viewport->setHandles({}, 0.008);
        view.setContacts({}, 0.03);
        view.setFrames({}, 0.05);
        view.setForces({}, 0.004, 0.5, 0.012);
        return;
    }
    const model::Body *hand = m_document->hand();
    std::vector<Eigen::Vector3d> handles;
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> contacts;
    std::vector<Eigen::Isometry3d> frames;
    if (hand && hand->hand) {
        for (std::size_t f = 0; f < hand->hand->fingers.size(); ++f) {
            const model::Finger &finger = hand->hand->fingers[f];
            const Eigen::Isometry3d tip = model::linkWorldPose(hand->state, finger.tipLink);
            handles.push_back(tip * finger.contactPoint);
            contacts.push_back({ tip * finger.contactPoint, tip.linear() * finger.contactNormal });
        }
        const Eigen::Isometry3d palm = model::linkWorldPose(hand->state, hand->hand->palmLink);
        handles.push_back(palm.translation()); // the wrist handle
        frames.push_back(palm);
    }
    if (!m_document->world().objects.empty())
        frames.push_back(m_document->objectPose());
    m_viewport->setHandles(m_handlesAction->isChecked() ? handles : std::vector<Eigen::Vector3d>{}, 0.008);
    view.setContacts(m_contactsAction->isChecked() ? contacts : decltype(contacts){}, 0.03);
    view.setFrames(m_framesAction->isChecked() ? frames : std::vector<Eigen::Isometry3d>{}, 0.05);
    // The refined forces on the object over their friction cones, with the contacts.
    std::vector<scene::ForceArrow> forces;
    const RefinementRecord &refined = m_document->refinement();
    if (m_contactsAction->isChecked() && !m_document->world().objects.empty()) {
        const Eigen::Isometry3d object = m_document->objectPose();
        for (const model::GraspContact &c : refined.contacts)
            forces.push_back({ object * c.point, object.linear() * c.normal,
                object.linear() * c.appliedForce.value_or(c.force * c.normal) });
    }
    view.setForces(forces, 0.004, refined.quality ? refined.quality->friction : 0.5, 0.012);
}

void MainWindow::rebuildScene()
{
    using Role = scene::SceneView::Role;
    m_replaying = false; // the bodies it showed are gone
    m_refinementPanel->endReplay();
    scene::SceneView &view = m_viewport->view();
    view.clearBodies();
    m_handBody = -1;
    const model::World &world = m_document->world();
    if (world.hand)
        m_handBody = view.addBody(world.hand->model, world.hand->state, Role::Hand);
    m_bodies.clear();
    for (const model::Body &o : world.objects)
        m_bodies.emplace_back(view.addBody(o.model, o.state, Role::Object), &o);
    for (const model::Body &e : world.environment)
        m_bodies.emplace_back(view.addBody(e.model, e.state, Role::Environment), &e);
    view.viewAll();
    m_jointPanel->setModel(world.hand ? world.hand->model : nullptr);
    QStringList fingers, preshapes;
    if (world.hand && world.hand->hand) {
        for (const model::Finger &f : world.hand->hand->fingers)
            fingers << QString::fromStdString(f.name);
        for (const model::Preshape &p : world.hand->hand->preshapes)
            preshapes << QString::fromStdString(p.name);
    }
    m_fingertipPanel->setFingers(fingers);
    m_graspPanel->setPreshapes(preshapes);
    syncGrasp();
    m_objectPanel->setObject(m_document->object());
    syncHand();
    if (world.hand) {
        m_jointPanel->setConfiguration(world.hand->state.q);
        m_handLabel->setText(tr("Hand: %1, %2 actuated joints")
                                 .arg(QString::fromStdString(world.hand->model->name))
                                 .arg(m_jointPanel->rowCount()));
    } else {
        m_handLabel->setText(tr("No hand"));
    }
    m_viewport->redraw();
}

void MainWindow::syncHand()
{
    const model::Body *hand = m_document->hand();
    if (!hand || m_handBody < 0)
        return;
    m_viewport->view().updateBody(m_handBody, hand->state);
    m_jointPanel->setConfiguration(hand->state.q);
    const Eigen::Isometry3d wrist = m_wristPanel->frame() == widgets::WristPosePanel::Object
        ? m_document->objectPose().inverse() * m_document->wristPose()
        : m_document->wristPose();
    Eigen::Matrix<double, 6, 1> v;
    v << wrist.translation(), model::rpyFromRotation(wrist.linear());
    m_wristPanel->setPose(v);
    if (hand->hand) {
        std::vector<Eigen::Vector3d> tips = m_document->fingertips();
        if (m_fingertipPanel->frame() == widgets::FingertipPanel::Palm) {
            const Eigen::Isometry3d toPalm = model::linkWorldPose(hand->state, hand->hand->palmLink).inverse();
            for (Eigen::Vector3d &t : tips)
                t = toPalm * t;
        }
        m_fingertipPanel->setPositions(tips);
    }
    syncOverlays();
    m_viewport->redraw();
}

void MainWindow::showReplayFrame(int frame)
{
    const sim::ValidationRun *run = m_refinement->plottedRun(); // the direction of gravity plotted
    if (!run || frame < 0 || frame >= static_cast<int>(run->frames.size()))
        return;
    const sim::ValidationFrame &f = run->frames[frame];
    showValidationFrame(f, m_refinement->validationHandBase(), f.object, tr("the validation"));
}

void MainWindow::showValidationFrame(const sim::ValidationFrame &f, const Eigen::Isometry3d &handBase,
    const Eigen::Isometry3d &objectPose, const QString &what)
{
    scene::SceneView &view = m_viewport->view();
    // Copies of the document's states, posed as in the frame: the hand at its joints on the base it
    // was validated on, the first object where the simulation had it.
    if (const model::Body *hand = m_document->hand(); hand && m_handBody >= 0 && f.q.size() == hand->model->nq()) {
        model::KinematicState state = hand->state;
        state.base = handBase;
        model::forwardKinematics(*hand->model, state, f.q);
        view.updateBody(m_handBody, state);
    }
    if (const model::World &world = m_document->world(); !world.objects.empty()) {
        model::KinematicState state = world.objects.front().state;
        state.base = objectPose;
        view.updateBody(sceneId(&world.objects.front()), state);
    }
    m_replaying = true;
    syncOverlays();
    m_viewport->redraw();
    statusBar()->showMessage(tr("Replaying %1: %2 s").arg(what).arg(f.time, 0, 'f', 2));
}

void MainWindow::endReplay()
{
    if (!m_replaying)
        return;
    m_replaying = false;
    for (const auto &[id, body] : m_bodies)
        m_viewport->view().updateBody(id, body->state);
    statusBar()->clearMessage();
    syncHand(); // the hand, the overlays and a redraw
}

int MainWindow::sceneId(const model::Body *body) const
{
    if (body && body == m_document->hand())
        return m_handBody;
    for (const auto &[id, b] : m_bodies)
        if (b == body)
            return id;
    return -1;
}

} // namespace gw::app
