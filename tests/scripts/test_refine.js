// The supervisor's story of the refinement manager on the paper's hand (the world under
// tests/scripts/worlds): Refine reaches force closure, the forces hold the ball's weight, the
// validation passes, and the whole refinement is one undo step.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
const before = JSON.stringify({ joints: hand.joints.map(function (j) { return hand.joint(j); }), wrist: hand.wristPose() });
const steps = app.undoCount;
const r = grasp.refine();
check(r.forceClosure, "force closure");
check(r.contacts === 3, "three fingertip contacts: " + r.contacts);
check(r.epsilonAfter >= r.epsilonBefore, "epsilon " + r.epsilonBefore + " -> " + r.epsilonAfter);
let lift = 0;
for (const f of r.forces)
    lift += f.force[2];
check(Math.abs(lift - 0.046 * 9.81) < 1e-9, "the forces hold the ball's 46 g: " + lift);
check(r.validation.passed, "validation: " + r.validation.reason);
check(r.validation.maxTranslation < 0.01, "drift " + r.validation.maxTranslation);
check(app.undoCount === steps + 1, "one undo step: " + app.undoCount);
app.undo();
const after = JSON.stringify({ joints: hand.joints.map(function (j) { return hand.joint(j); }), wrist: hand.wristPose() });
check(after === before, "undo gives back the grasp as it was");
console.log("ok");
app.quit(0);
