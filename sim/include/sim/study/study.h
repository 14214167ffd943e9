#pragma once

#include "sim/refinement/refinement.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gw::sim {

/// One trial's change to the nominal grasp's world (paper SV.B): the object moved by `offset`
/// (metres, the object's frame, z up: gravity is -z) and turned by `angle` about `axis` through
/// its centroid, its surface friction and its mass scaled. The hand goes where the nominal grasp
/// puts it: a trial is the grasp executed on an object that is not where it was planned. (The
/// paper's frame has y up; its x and z are x and y here.)
struct Perturbation {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    double angle = 0.0;                              ///< radians
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(); ///< the vertical: gravity is -z
    double frictionScale = 1.0;
    double massScale = 1.0;
};

/// The trials of a study. A grid keeps its axes so its results lay out as the paper's TABLE I
/// (rows y, columns x, a cell per location with one trial per angle); a Monte Carlo study has
/// none.
struct StudyDefinition {
    std::string name;
    std::vector<Perturbation> trials;
    std::vector<double> xs, ys, angles; ///< metres, metres, radians; empty for Monte Carlo
    /// The hand re-aims at the object's new place: it moves with the offset (not with the turn), so
    /// a trial measures the object's place in the task space and its orientation error, as the
    /// paper's arm-mounted hand did; false: the hand goes where the nominal grasp puts it (the pose
    /// error).
    bool handFollows = false;
    bool isGrid() const { return !xs.empty() && !ys.empty() && !angles.empty(); }
};

/// A grid over x, y and the angle about the vertical z (every combination, y outermost, then x,
/// then the angle); each trial repeated for every friction and mass scale given.
StudyDefinition gridStudy(std::string name, const std::vector<double> &xs, const std::vector<double> &ys,
    const std::vector<double> &angles, const std::vector<double> &frictionScales = { 1.0 },
    const std::vector<double> &massScales = { 1.0 });

/// The paper's: x, y in {-5, -2.5, 0, 2.5, 5} cm, angles {0, -2.5, -5, -7.5} degrees: 100 trials.
StudyDefinition paperStudy();

/// Random trials with a seed: the pose error Gaussian (sigma per axis of the offset, metres; of
/// the angle, radians, about a random axis), friction uniform within +-frictionSpread of the
/// nominal, mass uniform in log between massMin and massMax times the nominal.
struct MonteCarloOptions {
    int count = 100;
    std::uint32_t seed = 1;
    double positionSigma = 0.01;
    double angleSigma = 0.0872664625997165; ///< 5 degrees
    double frictionSpread = 0.3;
    double massMin = 0.5, massMax = 2.0;
};
StudyDefinition monteCarloStudy(const MonteCarloOptions &options);

/// A trial's outcome.
struct TrialResult {
    Perturbation perturbation;
    bool ran = false; ///< false for a trial a cancel left out
    bool passed = false;
    std::string reason;          ///< why it failed
    double maxTranslation = 0.0; ///< metres, the object in the hand
    double maxRotation = 0.0;    ///< radians
    int contacts = 0;
    /// Where the trial had the hand's base and the object (the nominal object at the origin), and
    /// its validation (phases, contact traces, the frames of a replay); null when nothing touched.
    Eigen::Isometry3d handBase = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
    std::shared_ptr<const ValidationResult> validation;
};

/// A proportion's 95 % confidence interval by Wilson's score (z = 1.96).
struct Interval {
    double estimate = 0.0, low = 0.0, high = 1.0;
};
Interval wilsonInterval(int successes, int trials, double z = 1.959963984540054);

struct StudyResult {
    std::vector<TrialResult> trials; ///< in the definition's order, one per trial
    bool cancelled = false;
    int passed() const;
    int ran() const; ///< all of them unless cancelled
    Interval successRate() const { return wilsonInterval(passed(), ran()); }
};

/// A cell of TABLE I: a location and the angles whose trial failed there.
struct StudyCell {
    enum class Colour { Green, Yellow, Red };
    double x = 0.0, y = 0.0;
    int trials = 0;
    std::vector<double> failedAngles; ///< radians, in the definition's order
    Colour colour() const
    {
        return failedAngles.empty() ? Colour::Green : failedAngles.size() == 1 ? Colour::Yellow : Colour::Red;
    }
    /// "green", "yellow" or "red".
    const char *colourName() const;
};

/// The table of a grid study: rows by y from the largest (further) down (as the paper prints it), columns by
/// x from the smallest. Throws std::invalid_argument for a study that is not a grid.
std::vector<std::vector<StudyCell>> studyTable(const StudyDefinition &definition, const StudyResult &result);

/// The table as text, one row per line: "ok" for a green cell, the failed angles in degrees
/// otherwise; then the pass count with its interval.
std::string studyTableText(const StudyDefinition &definition, const StudyResult &result);

/// Every trial that ran as CSV, one row each: trial,x_m,y_m,z_m,angle_deg,axis_x,axis_y,axis_z,
/// friction_scale,mass_scale,passed,max_translation_mm,max_rotation_deg,contacts,reason.
std::string studyCsv(const StudyResult &result);

/// The nominal grasp a study perturbs: where the hand is and how its fingers close (as
/// refineGrasp takes them), the object at the origin.
struct StudyGrasp {
    Eigen::Isometry3d handBase = Eigen::Isometry3d::Identity();
    Eigen::VectorXd start, closed;
};

/// The paper's revision: the grasp with its palm moved `offset` metres back along the hand's
/// approach (away from the object; negative: closer), the fingers closing as before.
StudyGrasp withPalmOffset(const model::Hand &hand, const StudyGrasp &grasp, double offset);

/// Called after each trial with the trials done and the total; returning false cancels.
using StudyProgress = std::function<bool(int done, int total)>;

/// Runs every trial: the object placed as perturbed (mass and friction too), the fingers close
/// from the grasp's start toward its target, force refinement and the refinement manager's
/// validation (no position refinement, no search: the study judges the grasp as it is). Trials
/// run on `jobs` worker threads, each with its own geometry and physics world; the results are
/// the same for any number of jobs.
StudyResult runStudy(const model::Hand &hand, const model::GraspObject &object, const StudyGrasp &grasp,
    const StudyDefinition &definition, const RefinementOptions &options, int jobs, const StudyProgress &progress = {});

/// The study as the grasp's validation keeps it: its kind, rate and interval, every trial that ran;
/// `palmOffset` (metres) is the revision it ran on, `time` when (ISO 8601).
model::StudyRecord studyRecord(
    const StudyDefinition &definition, const StudyResult &result, double palmOffset, std::string time);

/// A stored study back as a definition and a result (grid axes from its trials' places and angles, in
/// their order), so it lays out and prints as it did when it ran.
std::pair<StudyDefinition, StudyResult> studyFromRecord(const model::StudyRecord &record);

/// Keeps a study in the grasp's validation (in place of an earlier run of the same study). A grasp
/// never validated takes the study's nominal trial (no offset, no turn, nominal friction and mass)
/// as its validation; without one, the grasp is left as it was and false is returned.
bool storeStudy(
    model::Grasp &grasp, model::StudyRecord record, const StudyResult &result, const ValidationOptions &options);

} // namespace gw::sim
