#pragma once

#include "refinement/refinement_controller.h"
#include "sim/study/study.h"
#include "sim/validation/validation.h"

#include <QDialog>

#include <atomic>
#include <memory>
#include <optional>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QThread;

namespace gw::widgets {
class StudyGridView;
}

namespace gw::app {

class Document;

/// Grasp > Parametric Study: the paper's study (or any grid) of the grasp being edited, run off the
/// GUI thread with progress, time left and cancel; its TABLE I as (a), and after "Revise and Rerun"
/// with a palm offset the revised grasp's as (b), side by side. Exports the tables as CSV and PNG.
class StudyDialog : public QDialog {
    Q_OBJECT

public:
    StudyDialog(Document *document, QWidget *parent = nullptr);
    ~StudyDialog() override;

    /// Starts a study of the document's grasp into table (a) (`revised`: (b), with the palm offset
    /// box's value). False with `error` set when there is nothing to study or one runs already.
    bool start(const sim::StudyDefinition &definition, bool revised, QString *error = nullptr);
    void cancel();
    bool isRunning() const { return m_thread != nullptr; }
    /// The last finished (or cancelled) studies: (a) the grasp as it is, (b) revised.
    const std::optional<sim::StudyResult> &result(bool revised) const { return revised ? m_revised : m_nominal; }
    widgets::StudyGridView *table(bool revised) const { return revised ? m_tableB : m_tableA; }
    QDoubleSpinBox *palmOffset() const { return m_offset; }
    /// Whether the hand re-aims at each location (sim::StudyDefinition::handFollows).
    QCheckBox *handFollows() const { return m_follows; }
    /// Writes every trial of both studies as CSV / the tables as one PNG. False with `error` set.
    bool exportCsv(const QString &file, QString *error = nullptr) const;
    bool exportPng(const QString &file, QString *error = nullptr);

    /// Keeps the studies (a) and (b) in the grasp's validation (Document::storeStudies), one undo
    /// step; the database gets them with the grasp. False with `error` set when there is no finished
    /// study, the grasp changed since it ran, or the grasp has no current refinement to keep it with.
    bool storeInGrasp(QString *error = nullptr);

    /// Chooses a cell's trial to replay (its first failed angle's, else its first) and shows its
    /// first frame; false when the cell has no trial with a validation.
    bool chooseCell(bool revised, int row, int column);
    /// The trial chosen for the replay, null for none; the replay's slider.
    const sim::TrialResult *replayTrial() const { return m_replayTrial; }
    QSlider *replaySlider() const { return m_replay; }

signals:
    /// A study ended (finished or cancelled), with a sentence for the status bar.
    void finished(const QString &message);
    /// Show this moment of the chosen trial in the 3D view (world frame).
    void frameChosen(const sim::ValidationFrame &frame, const Eigen::Isometry3d &handBase,
        const Eigen::Isometry3d &objectPose, const QString &what);
    /// Back to the document in the 3D view.
    void replayEnded();

protected:
    void hideEvent(QHideEvent *event) override;

private:
    void showTable(bool revised);
    void showFrame(int frame);
    void finish(bool revised, sim::StudyResult result, double seconds);

    Document *m_document;
    widgets::StudyGridView *m_tableA, *m_tableB;
    QLabel *m_summaryA, *m_summaryB, *m_status;
    QProgressBar *m_progress;
    QDoubleSpinBox *m_offset;
    QSpinBox *m_jobs;
    QCheckBox *m_follows;
    QPushButton *m_run, *m_revise, *m_cancel, *m_store;
    sim::StudyDefinition m_definition;
    std::optional<sim::StudyResult> m_nominal, m_revised;
    int m_undoIndex[2] = { -1, -1 }; ///< the document's undo index when (a) and (b) started
    double m_revisedOffset = 0.0;    ///< metres: the palm offset (b) ran with
    QThread *m_thread = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancelled;
    Eigen::Isometry3d m_objectPose = Eigen::Isometry3d::Identity(); ///< the document's object when the studies ran
    QSlider *m_replay;
    QLabel *m_replayLabel;
    const sim::TrialResult *m_replayTrial = nullptr;
    QString m_replayWhat;
};

} // namespace gw::app
