#pragma once

#include "sim/refinement/refinement.h"

#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

class QThread;

namespace gw::widgets {
class RefinementPanel;
}

namespace gw::app {

class Document;

/// The document's grasp as the refinement manager takes it: the hand and the first object, where
/// they are (world frame), and how the fingers close: from the hand's joints now toward the path's
/// "close" waypoint, else toward the hand's "closed" preshape in the joints that bring the
/// fingertips nearer the object.
struct DocumentGrasp {
    std::shared_ptr<const model::Hand> hand;
    std::shared_ptr<const model::GraspObject> object;
    Eigen::Isometry3d handBase = Eigen::Isometry3d::Identity(), objectPose = Eigen::Isometry3d::Identity();
    Eigen::VectorXd preshape, closed;
    bool wholeHand = false;
};
/// Where the closing starts: the hand's joints now (what Refine refines), or the path's "preshape"
/// waypoint when it has one (where a refinement's closing started: what a study reruns).
enum class ClosingStart { HandNow, PathPreshape };
/// Null with `error` set when there is no hand or no object.
std::optional<DocumentGrasp> documentGrasp(
    const Document &document, QString *error, ClosingStart start = ClosingStart::HandNow);

/// Runs the refinement manager on the document's grasp off the GUI thread, with progress and
/// cancel in the refinement panel; the result becomes one undo step of the document.
class RefinementController : public QObject {
    Q_OBJECT

public:
    RefinementController(Document *document, widgets::RefinementPanel *panel, QObject *parent = nullptr);
    ~RefinementController() override;

    /// Starts a refinement of the current hand on the first object. False with `error` set when
    /// there is nothing to refine or one runs already.
    bool start(QString *error = nullptr);
    /// Refines on the calling thread and applies the result (scripts and batch work).
    bool runNow(QString *error = nullptr);
    void cancel();
    bool isRunning() const;
    sim::RefinementOptions &options() { return m_options; }
    /// The grasp the last refinement made here wrote (sim::storeRefinement, object frame): its
    /// joints (the "grasp" waypoint) are where the fingers closed on the object, which the
    /// document's hand takes. Empty before any.
    const std::optional<model::Grasp> &refinedGrasp() const { return m_refined; }
    /// The validation of the last refinement made here, while the document's record is that
    /// refinement's (not after its undo, nor for a grasp loaded from a database): its contact
    /// traces, phases and replay frames. Null otherwise.
    const sim::ValidationResult *validation() const;
    /// The run of that validation whose plots the panel shows (the direction of gravity chosen
    /// there, at first the shown run): what the replay replays. Null as validation() is.
    const sim::ValidationRun *plottedRun() const;
    /// The hand base (world frame) that validation held the hand at.
    const Eigen::Isometry3d &validationHandBase() const { return m_validationBase; }

    struct Job; ///< one refinement's inputs and result

signals:
    /// A refinement ended: applied (false when cancelled or failed) with a sentence for the status bar.
    void finished(bool applied, const QString &message);

private:
    std::shared_ptr<Job> prepare(QString *error) const;
    bool apply(const Job &job);
    void showRecord();
    void showTrace();

    Document *m_document;
    QPointer<widgets::RefinementPanel> m_panel;
    sim::RefinementOptions m_options;
    std::shared_ptr<Job> m_running;
    QThread *m_thread = nullptr;
    std::optional<model::Grasp> m_refined;
    std::optional<sim::ValidationResult> m_validation;
    std::optional<model::ValidationRecord> m_validationRecord; ///< what the document's record holds of it
    Eigen::Isometry3d m_validationBase = Eigen::Isometry3d::Identity();
    QStringList m_validationFingers;   ///< finger names by index, for its contacts
    std::vector<int> m_runOfDirection; ///< for each of the panel's directions, its run in the validation, or -1
};

} // namespace gw::app
