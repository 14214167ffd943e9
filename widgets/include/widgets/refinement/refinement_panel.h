#pragma once

#include <QList>
#include <QPointF>
#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QTableWidget;

namespace gw::widgets {

class ValidationCharts;

/// The refinement manager's panel: Refine and Cancel, progress, grasp quality before and after,
/// the refined contact forces, the validation's verdict with a row per direction of gravity, the
/// plots of one direction's run (each contact's normal force, the object's drift over the phases)
/// and a slider that replays that run in the 3D view.
class RefinementPanel : public QWidget {
    Q_OBJECT

public:
    /// Grasp quality as the panel shows it.
    struct Quality {
        int contacts = 0;
        bool forceClosure = false;
        double epsilonL1 = 0.0;
        double volumeL1 = 0.0;
        std::optional<double> epsilonLinf;
        int rank = 0;
    };
    /// One refined contact: who touches and the force (newtons) it applies.
    struct Force {
        QString finger;
        double normal = 0.0;
        double magnitude = 0.0;
    };

    /// What a validation recorded, as the panel plots it. Times are seconds from the start of
    /// the run.
    struct Trace {
        /// One contact of the grasp through the run.
        struct Contact {
            QString finger;
            double commandedForce = 0.0;  ///< newtons
            QList<QPointF> normalForce;   ///< (seconds, newtons)
            double meanForce = 0.0;       ///< newtons
            double maxSlip = 0.0;         ///< metres
            std::optional<double> lostAt; ///< seconds; empty when it held
        };
        struct Phase {
            QString name;
            double start = 0.0, end = 0.0; ///< seconds
            bool reached = false;
        };
        QList<Contact> contacts;
        QList<QPointF> translation;                     ///< (seconds, metres) of the object from its pose in the hand
        QList<QPointF> rotation;                        ///< (seconds, radians)
        double translationTolerance = 0.01;             ///< metres
        double rotationTolerance = 0.17453292519943295; ///< radians
        QList<Phase> phases;
        QString failedPhase;      ///< empty when it passed
        QList<double> frameTimes; ///< seconds of the replay's frames; empty: no replay

        bool isEmpty() const { return translation.isEmpty() && contacts.isEmpty(); }
    };

    /// One direction of gravity a validation ran in: its verdict and, when its run is at hand,
    /// its plots.
    struct Direction {
        QString name; ///< "-z", "+z", "+x", "-x", "+y", "-y" (the object's axes), or "down" (the paper's lift)
        bool passed = false;
        double maxTranslation = 0.0; ///< metres
        double maxRotation = 0.0;    ///< radians
        QString reason;              ///< why it failed, empty when it held
        Trace trace;                 ///< empty when the run was not kept
    };

    explicit RefinementPanel(QWidget *parent = nullptr);
    ~RefinementPanel() override;

    void setRunning(bool running);
    bool isRunning() const;
    void setProgress(double fraction, const QString &stage);
    void setResult(const Quality &before, const Quality &after, const QList<Force> &forces, const QString &validation);
    void clearResult();
    /// Plots one run and offers its replay, without a list of directions (ends a replay under
    /// way); an empty trace clears.
    void setTrace(const Trace &trace);
    /// The run plotted and replayed.
    const Trace &trace() const { return m_trace; }
    /// Lists a validation's directions of gravity, a row each, and plots direction `shown`'s run
    /// (ends a replay under way); an empty list clears.
    void setDirections(const QList<Direction> &directions, int shown);
    const QList<Direction> &directions() const { return m_directions; }
    /// Which of directions() the plots and the replay show, -1 with none.
    int plottedDirection() const { return m_plotted; }
    /// Plots direction `index`'s run, as choosing it in the list above the plots or clicking its
    /// row does (ends a replay under way, emits directionChosen); a direction without a kept run
    /// is not plotted.
    void plotDirection(int index);

    /// The replay frame shown, -1 when the 3D view shows the document.
    int replayFrame() const { return m_replayFrame; }
    /// Shows replay frame `frame` (emits replayFrameChosen), as moving the slider does.
    void showReplayFrame(int frame);
    /// Back to the grasp: emits replayEnded when a replay was under way.
    void endReplay();

    QString validationText() const;
    /// The text of a cell of the quality table: row (contacts, force closure, epsilon L1, volume L1,
    /// epsilon Linf, rank), column 0 before, 1 after.
    QString qualityText(int row, int column) const;
    int forceRows() const;

signals:
    void refineRequested();
    void cancelRequested();
    /// The plots and the replay now show direction `index`'s run.
    void directionChosen(int index);
    /// The replay slider moved to `frame` of the trace's frames: show it in the 3D view.
    void replayFrameChosen(int frame);
    /// The 3D view should show the document again.
    void replayEnded();

private:
    /// Fills the table of directions and the list above the plots; plots nothing.
    void listDirections(const QList<Direction> &directions);
    void showTrace(const Trace &trace);

    QPushButton *m_refine;
    QPushButton *m_cancel;
    QProgressBar *m_progress;
    QLabel *m_stage;
    QTableWidget *m_quality;
    QTableWidget *m_forces;
    QLabel *m_validation;
    QTableWidget *m_gravity;
    QWidget *m_directionRow;
    QComboBox *m_direction;
    ValidationCharts *m_charts;
    QTableWidget *m_contacts;
    QSlider *m_replay;
    QLabel *m_replayTime;
    QPushButton *m_backToGrasp;
    QWidget *m_traceBox;
    Trace m_trace;
    QList<Direction> m_directions;
    int m_plotted = -1;
    int m_replayFrame = -1;
};

} // namespace gw::widgets
