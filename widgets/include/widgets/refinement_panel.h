#pragma once

#include <QWidget>

#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace gw::widgets {

/// The refinement manager's panel: Refine and Cancel, progress, grasp quality before and after,
/// the refined contact forces and the validation's verdict.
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

    explicit RefinementPanel(QWidget *parent = nullptr);

    void setRunning(bool running);
    bool isRunning() const;
    void setProgress(double fraction, const QString &stage);
    void setResult(const Quality &before, const Quality &after, const QList<Force> &forces, const QString &validation);
    void clearResult();

    QString validationText() const;
    /// The text of a cell of the quality table: row (contacts, force closure, epsilon L1, volume L1,
    /// epsilon Linf, rank), column 0 before, 1 after.
    QString qualityText(int row, int column) const;
    int forceRows() const;

signals:
    void refineRequested();
    void cancelRequested();

private:
    QPushButton *m_refine;
    QPushButton *m_cancel;
    QProgressBar *m_progress;
    QLabel *m_stage;
    QTableWidget *m_quality;
    QTableWidget *m_forces;
    QLabel *m_validation;
};

} // namespace gw::widgets
