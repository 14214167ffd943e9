#pragma once

#include "editing/refinement_record.h"

#include "model/bodies/world.h"
#include "model/grasp/grasp.h"
#include "model/io/package_path.h"

#include <QObject>

#include <QString>
#include <QStringList>
#include <optional>
#include <utility>
#include <vector>

class QUndoStack;

namespace gw::app {

/// One timed point of the grasp's finger path: the hand's configuration and wrist at a phase.
struct Waypoint {
    QString phase;     ///< "approach", "preshape", "close", ...
    double time = 0.0; ///< seconds from the start of the path
    Eigen::VectorXd q;
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity(); ///< world frame

    bool operator==(const Waypoint &o) const
    {
        return phase == o.phase && time == o.time && q.size() == o.q.size() && q == o.q
            && wrist.matrix() == o.wrist.matrix();
    }
};

/// A finger's contact in the grasp: the force it should apply (newtons) and whether it is active
/// (force controlled) or passive (position held).
struct ContactSetting {
    double force = 2.0;
    bool active = true;

    bool operator==(const ContactSetting &o) const { return force == o.force && active == o.active; }
};

} // namespace gw::app

namespace gw::app {

/// The world being edited: hand, objects and environment, the file it came from and the undo stack
/// of every edit. Widgets and scripts change it only through undo commands; it emits what changed.
class Document : public QObject {
    Q_OBJECT

public:
    explicit Document(model::PackagePath packages, QObject *parent = nullptr);
    ~Document() override;

    /// Where package:// meshes are looked for.
    const model::PackagePath &packages() const { return m_packages; }

    /// Replaces the document with a file: a world (.gwworld.xml), a grasp file (openGrasp with the
    /// hand and object it names), or a hand URDF (then the world
    /// holds only that hand; a URDF in which no finger is found is an object's, articulated or
    /// not, and the world holds only that object). On failure the document is unchanged and `error` says why, with
    /// file, line and column.
    bool open(const QString &path, QString *error);
    /// Whether `path` is a grasp file (.gwgrasp.xml), which opens as a document of its own.
    static bool isGraspFile(const QString &path);
    /// Replaces the document with a grasp file: the hand and the object it names (or `hand` and
    /// `object` where given), the object at the origin and the grasp on the hand, ready to edit;
    /// Save writes the grasp file back. No undo step: the grasp as opened is where undo ends. On
    /// failure the document is unchanged, `error` says why, and `needsHand` is set when the file
    /// names no hand and none was given.
    bool openGrasp(
        const QString &path, const QString &hand, const QString &object, QString *error, bool *needsHand = nullptr);
    /// Whether the document is a grasp file's (opened from one or saved as one).
    bool isGraspDocument() const { return isGraspFile(m_filePath); }
    /// Adds a file's body as an object (URDF or mesh) to the current world; not undoable, for
    /// start-up.
    bool addObject(const QString &path, QString *error);
    /// Replaces the world's hand with a hand file (URDF or hand description), keeping the objects; one
    /// undo step. On failure nothing changes and `error` says why.
    bool loadHand(const QString &path, QString *error);
    /// Adds an object file (URDF, mesh or object description) to the world; one undo step.
    bool loadObject(const QString &path, QString *error);
    /// Writes the world to `path` atomically, or, to a grasp file (.gwgrasp.xml), the grasp with
    /// the hand and object it is for; on failure nothing on disk changes.
    bool save(const QString &path, QString *error);
    /// An empty, untitled world.
    void clear();

    QString filePath() const { return m_filePath; }
    /// The name a window shows: the file name, or "untitled".
    QString displayName() const;
    bool isModified() const;

    const model::World &world() const { return m_world; }
    const model::Body *hand() const { return m_world.hand ? &*m_world.hand : nullptr; }
    QUndoStack *undoStack() const { return m_undoStack; }

    /// The name of the joint behind configuration coordinate `qIndex` ("" when there is none).
    QString jointName(int qIndex) const;
    /// The coordinate of the actuated joint of that name, -1 when there is none.
    int jointIndex(const QString &name) const;

    /// The edit every entry point uses: pushes a SetJointCommand named after the joint (value clamped to
    /// the limits).
    void setJointValue(int qIndex, double value, int mergeKey = 0);
    /// Applies a joint value without the undo stack (the commands call this).
    void applyJointValue(int qIndex, double value);

    /// The hand's base (its wrist, or its arm's base) in the world frame.
    Eigen::Isometry3d wristPose() const;
    /// Moves the hand: one undo step per call, or per drag for edits sharing a non-zero merge key.
    /// A pose that is not finite is refused (returns false).
    bool setWristPose(const Eigen::Isometry3d &world, int mergeKey = 0);
    /// Sets the whole configuration (clamped to the limits) as one undo step named `text`.
    void setHandConfiguration(const Eigen::VectorXd &q, const QString &text, int mergeKey = 0);
    /// The first object's pose in the world (identity when there is none).
    Eigen::Isometry3d objectPose() const;

    /// A finger's contact point in the world frame.
    Eigen::Vector3d fingertip(int finger) const;
    /// Every finger's contact point in the world frame.
    std::vector<Eigen::Vector3d> fingertips() const;
    /// Moves a fingertip's contact point toward `world` by IK, the other fingertips held where they
    /// are, as one undo step (merged within a drag). Returns the residual in metres: how far the
    /// reachable point stays from the target.
    double setFingertip(int finger, const Eigen::Vector3d &world, int mergeKey = 0);
    /// Applies a named preshape of the hand as one undo step. False when there is no such preshape.
    bool applyPreshape(const QString &name);
    /// Moves the wrist so the 3-contact grasp meets the first object (paper eq. 1 and 2): the two
    /// fingers are P1 and P2, the thumb P3. False with `error` set when it cannot.
    bool align(bool cylindrical, QString *error);
    /// Moves the wrist so the fingertips meet `targets` (world, one per finger), least squares.
    bool alignToPoints(const std::vector<Eigen::Vector3d> &targets, QString *error);

    /// The first object's surface and mass, as one undo step each. False when there is no object, or
    /// the values are not finite and positive where they must be.
    bool setObjectSurface(const model::SurfaceProperties &surface);
    bool setObjectMass(double kilograms);
    const model::GraspObject *object() const;

    /// The finger path: waypoints in time order.
    const std::vector<Waypoint> &fingerPath() const { return m_path; }
    /// Appends the current configuration and wrist as a waypoint one second after the last; one undo step.
    void recordWaypoint(const QString &phase);
    void removeWaypoint(int index);
    /// The configuration and wrist the path passes through at `time` (linear in q, slerp on the wrist).
    std::pair<Eigen::VectorXd, Eigen::Isometry3d> pathAt(double time) const;
    /// Shows a configuration and wrist without touching the undo stack (playback); endPreview() returns.
    void preview(const Eigen::VectorXd &q, const Eigen::Isometry3d &wrist);
    void endPreview();

    /// Per finger: desired force and active or passive; one undo step per change.
    const std::vector<ContactSetting> &contacts() const { return m_contacts; }
    bool setContact(int finger, const ContactSetting &contact);

    /// "fingertip" (precision) or "whole-hand" (power).
    QString graspType() const { return m_graspType; }
    void setGraspType(const QString &type);

    /// The last refinement's result; empty before any.
    const RefinementRecord &refinement() const { return m_refinement; }
    /// Applies a refined grasp as one undo step: the wrist, the closed configuration, the contacts'
    /// desired forces and the record.
    /// `refinedPath` (the refined grasp's, object frame; sim::storeRefinement): where the closing
    /// started and what it closed toward, where the fingers touched and where the squeeze settled.
    /// Its phases ("preshape", "close", "grasp", "squeeze") replace those of the path and are added
    /// where it lacks them, so the grasp closes again as it was refined (a study, a rerun) and a
    /// robot executes it as it was validated.
    void applyRefinement(const Eigen::Isometry3d &wrist, const Eigen::VectorXd &q, const RefinementRecord &record,
        const std::vector<model::GraspWaypoint> &refinedPath = {});
    /// Whether the refinement record describes the hand as it stands (it has not moved since).
    bool refinementIsCurrent() const;
    /// Keeps parametric studies in the current refinement's validation (in place of earlier runs of
    /// the same studies), as one undo step "Store the Study". False when the refinement is not current.
    bool storeStudies(const std::vector<model::StudyRecord> &studies, const model::ValidationRecord &nominal);
    /// The grasp as it stands (document_grasp.cpp): wrist, path and contacts in the first object's
    /// frame, joints by name, provenance "supervised" by the user now.
    model::Grasp grasp() const;
    /// Puts a grasp onto the current hand and object (wrist = object pose * grasp wrist; joints the
    /// hand lacks are ignored) as one undo step named `undoText`.
    void setGrasp(const model::Grasp &grasp, const QString &undoText);
    /// Seeds the grasp from the hand's own template for the first object, as `graspwright db add`
    /// without a grasp does: the template placed on the object's measures, with the type it takes
    /// for them, put onto the hand as one undo step "New Grasp from Template". False with `error`
    /// set, and nothing changed, when there is no hand or object or the object is out of reach.
    bool seedFromTemplate(QString *error);
    /// Replaces the first object (or adds one) with an object file, at the same pose; one undo step.
    bool replaceObject(const QString &path, QString *error);

    // The recovery of unsaved edits (document_recovery.cpp, recovery/recovery.h).
    /// Writes the world (world.gwworld.xml) and the grasp with its contacts, path and refinement
    /// (grasp.gwgrasp.xml) into `folder`, each atomically. Throws model::SaveError.
    void writeRecovery(const QString &folder) const;
    /// Opens `original` (the file the edits were made on; empty for an untitled world, which is
    /// also what a file that no longer opens gives), then puts the world and the grasp that
    /// writeRecovery() wrote into `folder` on it as one step "Restore Unsaved Edits": the document
    /// has them unsaved, and undo returns to the file as saved. False, the document as opened,
    /// when they do not load.
    bool restoreRecovery(const QString &folder, const QString &original, QString *error);

signals:
    /// The refinement record changed (a refinement, its undo or redo).
    void refinementChanged();
    /// The world was replaced: views rebuild from it.
    void worldReset();
    /// The hand's configuration changed.
    void handStateChanged();
    void filePathChanged(const QString &path);
    void graspChanged();
    /// The first object's surface or mass changed.
    void objectChanged();
    void modifiedChanged(bool modified);

private:
    // The named commands (document_commands.h) apply their values through these.
    friend class MoveWristCommand;
    friend class SetConfigurationCommand;
    friend class SetContactsCommand;
    friend class SetGraspTypeCommand;
    friend class SetFingerPathCommand;
    friend class SetRefinementCommand;
    friend class SetObjectCommand;
    friend class SetWorldCommand;
    void applyWristPose(const Eigen::Isometry3d &pose);
    void applyConfiguration(const Eigen::VectorXd &q);
    void applyContacts(const std::vector<ContactSetting> &contacts);
    void applyGraspType(const QString &type);
    void applyFingerPath(const std::vector<Waypoint> &path);
    void applyRefinementRecord(const RefinementRecord &record);
    void applyObject(const std::shared_ptr<const model::GraspObject> &object);
    void applyWorld(const model::World &world);

    void replaceWorld(model::World world, const QString &path);
    void pushWorld(model::World world, const QString &text);
    void pushObject(std::shared_ptr<const model::GraspObject> object, const QString &text);

    model::PackagePath m_packages;
    model::World m_world;
    QString m_filePath;
    QString m_graspType = QStringLiteral("fingertip");
    std::vector<Waypoint> m_path;
    std::vector<ContactSetting> m_contacts;
    RefinementRecord m_refinement;
    /// The grasp as a grasp file had it: saved unchanged (its name, provenance and records) while
    /// the document is not modified.
    std::optional<model::Grasp> m_openedGrasp;
    std::optional<std::pair<Eigen::VectorXd, Eigen::Isometry3d>> m_beforePreview;
    QUndoStack *m_undoStack;
};

} // namespace gw::app
