// The supervisor's story of the refinement manager on the paper's hand (the world under
// tests/scripts/worlds): Refine reaches force closure, the fingers squeeze the ball with forces
// that hold its weight whichever way gravity pulls (their sum is no weight of its own), the
// validation passes in all six directions of gravity, and the whole refinement is one undo step.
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
let net = [0, 0, 0];
for (const f of r.forces) {
    const size = Math.hypot(f.force[0], f.force[1], f.force[2]);
    check(size > 1, "each finger presses: " + size + " N");
    for (let i = 0; i < 3; ++i)
        net[i] += f.force[i];
}
check(Math.hypot(net[0], net[1], net[2]) < 1e-9, "the forces are a squeeze: " + net);
check(r.validation.passed, "validation: " + r.validation.reason);
check(r.validation.directions === 6 && r.validation.directionsHeld === 6,
    "held in " + r.validation.directionsHeld + " of " + r.validation.directions + " directions of gravity");
check(r.validation.maxTranslation < 0.01, "drift " + r.validation.maxTranslation);
check(app.undoCount === steps + 1, "one undo step: " + app.undoCount);
app.undo();
const after = JSON.stringify({ joints: hand.joints.map(function (j) { return hand.joint(j); }), wrist: hand.wristPose() });
check(after === before, "undo gives back the grasp as it was");
console.log("ok");
app.quit(0);
