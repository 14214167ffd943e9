#pragma once

#include <Eigen/Core>

#include <QWidget>

#include <utility>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QTableWidget;
class QGridLayout;

namespace gw::widgets {

/// The wrist (hand base) as x, y, z in millimetres and yaw, pitch, roll in degrees, relative to the
/// world or the object frame. Shows the pose it is given; reports what the user typed.
class WristPosePanel : public QWidget {
    Q_OBJECT

public:
    enum Frame { World = 0, Object = 1 };

    explicit WristPosePanel(QWidget *parent = nullptr);
    Frame frame() const;
    /// Shows x y z (metres) roll pitch yaw (radians) in the current frame without emitting poseEdited().
    void setPose(const Eigen::Matrix<double, 6, 1> &xyzRpy);
    QDoubleSpinBox *spinBox(int i) const { return m_spins[i]; } ///< 0-2 x y z, 3-5 roll pitch yaw

signals:
    /// x y z (metres) roll pitch yaw (radians) in `frame`.
    void poseEdited(const Eigen::Matrix<double, 6, 1> &xyzRpy, int frame);
    void frameChanged(int frame);

private:
    QComboBox *m_frame;
    QDoubleSpinBox *m_spins[6];
    bool m_updating = false;
};

/// Each fingertip's contact point as x, y, z in millimetres in the world or the palm frame. A typed
/// position runs IK; the residual shows how far the target is out of reach.
class FingertipPanel : public QWidget {
    Q_OBJECT

public:
    enum Frame { World = 0, Palm = 1 };

    explicit FingertipPanel(QWidget *parent = nullptr);
    Frame frame() const;
    void setFingers(const QStringList &names);
    /// Positions in metres in the current frame, one per finger; no signals.
    void setPositions(const std::vector<Eigen::Vector3d> &positions);
    /// The residual of the last IK for a finger, metres; NaN clears it.
    void setResidual(int finger, double residual);
    QDoubleSpinBox *spinBox(int finger, int axis) const;
    QString residualText(int finger) const;

signals:
    void fingertipEdited(int finger, const Eigen::Vector3d &position, int frame);
    void frameChanged(int frame);

private:
    QComboBox *m_frame;
    QGridLayout *m_grid;
    std::vector<std::array<QDoubleSpinBox *, 3>> m_spins;
    std::vector<QLabel *> m_residuals;
    std::vector<QWidget *> m_rowWidgets;
    bool m_updating = false;
};

/// The grasp: its type, the hand's preshapes, alignment to the object, the finger path (timed
/// waypoints: approach, preshape, close) and each finger's contact (desired force, active or passive).
class GraspPanel : public QWidget {
    Q_OBJECT

public:
    explicit GraspPanel(QWidget *parent = nullptr);
    void setPreshapes(const QStringList &names);
    void setGraspType(const QString &type);
    /// Waypoints as "phase at t s" lines.
    void setPath(const QStringList &waypoints);
    /// One row per finger: name, desired force (N), active.
    void setContacts(const QStringList &fingers, const std::vector<std::pair<double, bool>> &contacts);
    QComboBox *typeBox() const { return m_type; }
    QComboBox *preshapeBox() const { return m_preshape; }
    QComboBox *phaseBox() const { return m_phase; }
    QListWidget *pathList() const { return m_path; }
    QTableWidget *contactTable() const { return m_contacts; }

signals:
    void graspTypeChosen(const QString &type);
    void preshapeChosen(const QString &name);
    void alignRequested(bool cylindrical);
    void recordRequested(const QString &phase);
    void removeRequested(int index);
    void playRequested();
    void contactEdited(int finger, double force, bool active);

private:
    QComboBox *m_type;
    QComboBox *m_preshape;
    QComboBox *m_phase;
    QListWidget *m_path;
    QTableWidget *m_contacts;
    bool m_updating = false;
};

} // namespace gw::widgets
