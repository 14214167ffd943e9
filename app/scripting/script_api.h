#pragma once

#include <Eigen/Geometry>

#include <QJSValue>
#include <QObject>
#include <QStringList>

class QJSEngine;

namespace gw::app {

class DatabaseController;
class Document;
class MainWindow;
class RefinementController;

/// The `app` global of the JavaScript API (docs/scripting/graspwright.d.ts). Every edit goes
/// through the same undo commands as the GUI.
class AppApi : public QObject {
    Q_OBJECT
    Q_PROPERTY(QString version READ version CONSTANT)
    Q_PROPERTY(QString fileName READ fileName)
    Q_PROPERTY(bool modified READ modified)
    Q_PROPERTY(int undoCount READ undoCount)
    Q_PROPERTY(int undoIndex READ undoIndex)
    Q_PROPERTY(QObject *database READ database)
    Q_PROPERTY(QString history READ history WRITE setHistory)

public:
    AppApi(MainWindow *window, QJSEngine *engine, QObject *parent = nullptr);

    QString version() const;
    QString fileName() const;
    bool modified() const;
    int undoCount() const;
    int undoIndex() const;
    /// The open grasp database (a DatabaseApi), null when none is open.
    QObject *database();
    /// The document Edit > Undo and the History panel are on: "world" or "database", as focus
    /// decides in the GUI; setting anything else throws a RangeError.
    QString history() const;
    void setHistory(const QString &document);

    /// Opens a world or hand; throws a JavaScript Error with file, line and column on failure.
    Q_INVOKABLE void open(const QString &path);
    /// Opens a grasp database (a folder or .gwdb.xml) in the browser; the previous one stays open when
    /// it fails (a JavaScript Error "FILE:LINE:COLUMN: sentence").
    Q_INVOKABLE void openDatabase(const QString &path);
    /// A new empty database for the hand being edited, written at `path` at once.
    Q_INVOKABLE void newDatabase(const QString &path);
    /// Replaces the hand (URDF or hand description), keeping the objects; one undo step.
    Q_INVOKABLE void loadHand(const QString &path);
    /// Adds an object (URDF, mesh or object description); one undo step.
    Q_INVOKABLE void loadObject(const QString &path);
    /// Saves to `path`, or to the current file when it is omitted.
    Q_INVOKABLE void save(const QString &path = QString());
    Q_INVOKABLE void undo();
    Q_INVOKABLE void redo();
    /// Writes a PNG of the whole window, or of one panel ("Joints", "Wrist", "Fingertips", "Grasp",
    /// "Object", "History", "Refinement", ...), which is brought to the front first and drawn whole.
    Q_INVOKABLE void screenshot(const QString &path, const QString &panel = QString());
    /// View > Fit All: the 3D view frames the hand and the objects.
    Q_INVOKABLE void fitView();
    /// Ends the script; the process exits with `code`.
    Q_INVOKABLE void quit(int code = 0);
    /// Runs the event loop for `ms` milliseconds, so device samples, timers and queued work arrive.
    Q_INVOKABLE void wait(int ms);

    bool quitRequested() const { return m_quitRequested; }
    int exitCode() const { return m_exitCode; }

private:
    void fail(const QString &message);

    MainWindow *m_window;
    QJSEngine *m_engine;
    QObject *m_database = nullptr;
    bool m_quitRequested = false;
    int m_exitCode = 0;
};

/// The `hand` global: the hand's actuated joints by name, in radians or metres.
class HandApi : public QObject {
    Q_OBJECT
    Q_PROPERTY(QStringList joints READ joints)
    Q_PROPERTY(QStringList fingers READ fingers)
    Q_PROPERTY(QString name READ name)

public:
    HandApi(Document *document, QJSEngine *engine, QObject *parent = nullptr);

    QStringList joints() const;
    QStringList fingers() const;
    QString name() const;
    /// The wrist as {x, y, z, yaw, pitch, roll} (metres, radians) in "world" or "object".
    Q_INVOKABLE QJSValue wristPose(const QString &frame = QStringLiteral("world"));
    Q_INVOKABLE void setWristPose(const QJSValue &pose, const QString &frame = QStringLiteral("world"));
    /// A fingertip's contact point [x, y, z] in "world" or "palm".
    Q_INVOKABLE QJSValue fingertip(const QString &finger, const QString &frame = QStringLiteral("world"));
    /// Moves a fingertip by IK (one undo step); returns the residual in metres.
    Q_INVOKABLE double setFingertip(
        const QString &finger, const QJSValue &position, const QString &frame = QStringLiteral("world"));
    /// Applies a named preshape ("open", "closed", ...); one undo step.
    Q_INVOKABLE void preshape(const QString &name);
    Q_INVOKABLE double joint(const QString &name);
    /// Sets a joint, clamped to its limits, as one undo step (the same command as the slider).
    Q_INVOKABLE void setJoint(const QString &name, double value);

private:
    int coordinate(const QString &name, const char *function);
    int fingerIndex(const QString &name, const char *function);
    bool frameOk(const QString &frame, const QString &other, const char *function);
    Eigen::Isometry3d frameTransform(const QString &frame) const;

    Document *m_document;
    QJSEngine *m_engine;
};

/// The `grasp` global: the grasp being made, its type and its alignment to the object.
class GraspApi : public QObject {
    Q_OBJECT
    Q_PROPERTY(QString type READ type WRITE setType)

public:
    GraspApi(Document *document, QJSEngine *engine, QObject *parent = nullptr);
    QString type() const;
    void setType(const QString &type);
    /// "spherical" or "cylindrical" (paper eq. 2 and 1), or "points" with one world target per finger.
    Q_INVOKABLE void align(const QString &kind, const QJSValue &targets = QJSValue());
    /// Seeds the grasp from the hand's template for the first object (Grasp > New from Template);
    /// one undo step. Throws an Error when there is no hand or object, or the object is out of reach.
    Q_INVOKABLE void seedFromTemplate();
    /// Appends the hand as it is as a waypoint of the finger path ("approach", "preshape", "close").
    Q_INVOKABLE void recordWaypoint(const QString &phase);
    Q_INVOKABLE void removeWaypoint(int index);
    /// [{phase, time}] in time order.
    Q_INVOKABLE QJSValue waypoints();
    /// The joint values {name: value} the finger path passes through at `time` seconds.
    Q_INVOKABLE QJSValue jointsAt(double time);
    /// A finger's desired contact force (newtons) and whether it is active (force controlled).
    Q_INVOKABLE void setContact(const QString &finger, double force, bool active = true);
    Q_INVOKABLE QJSValue contact(const QString &finger);
    /// Runs the refinement manager now (position and force refinement, validation) and applies the
    /// result as one undo step. Returns {forceClosure, epsilonBefore, epsilonAfter, contacts,
    /// forces: [{finger, normal, force: [x, y, z]}], validation: {passed, reason, maxTranslation,
    /// maxRotation}}.
    Q_INVOKABLE QJSValue refine(const QJSValue &options = QJSValue());
    /// Grasp > Find Similar's Use Grasp for one stored grasp: the grasp `index` of database entry
    /// `entry` transferred onto the object being edited (principal frames, scale, contacts projected),
    /// refined and validated unless options.refine is false; one undo step. Returns {entry, frame,
    /// fit, scale: [x, y, z], passed, reason, epsilon} (passed, reason and epsilon when refined).
    Q_INVOKABLE QJSValue transferFrom(const QString &entry, int index = 0, const QJSValue &options = QJSValue());
    /// The parametric study of the grasp being edited, as Grasp > Parametric Study runs it
    /// (script_study_api.cpp): options {grid: "paper" | {x_cm, y_cm, angle_deg, friction?, mass?},
    /// monteCarlo: {count, seed?, sigmaMm?, sigmaDeg?}, follow, palmOffset (mm), jobs}. Returns
    /// {study, count, passed, rate, low, high, trials: [...], table?: [[{x_cm, y_cm, colour, failed}]]}.
    Q_INVOKABLE QJSValue study(const QJSValue &options = QJSValue());

    void setRefinement(RefinementController *refinement) { m_refinement = refinement; }
    void setDatabase(DatabaseController *database) { m_database = database; }

private:
    int finger(const QString &name, const char *function);

    Document *m_document;
    QJSEngine *m_engine;
    RefinementController *m_refinement = nullptr;
    DatabaseController *m_database = nullptr;
};

/// `console.log` and `console.info` to standard output, `console.warn` and `console.error` to
/// standard error.
class ConsoleApi : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    Q_INVOKABLE void write(int stream, const QString &text);
};

} // namespace gw::app
