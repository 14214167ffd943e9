// Grasp editing through the script API: wrist, fingertips by IK, alignment, grasp type; every edit
// one undo step, and undoing them all gives back the exact start.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
function near(a, b, tolerance, what) {
    check(Math.abs(a - b) <= tolerance, what + ": " + a + " vs " + b);
}
function snapshot() {
    return JSON.stringify({ joints: hand.joints.map(function (j) { return hand.joint(j); }), wrist: hand.wristPose() });
}

check(JSON.stringify(hand.fingers) === JSON.stringify(["finger_1", "finger_2", "thumb"]), "fingers " + hand.fingers);
const start = snapshot();

// The wrist, in the world and in the object frame (the pen lies at z = 5 mm, its axis along -y).
const w = hand.wristPose("world");
near(w.z, 0.215, 1e-12, "wrist height from the world file");
near(w.roll, Math.PI, 1e-12, "wrist roll");
hand.setWristPose({ x: 0.01, y: -0.02, z: 0.25, yaw: 0.1, pitch: 0, roll: Math.PI }, "world");
const moved = hand.wristPose("world");
near(moved.x, 0.01, 1e-12, "x");
near(moved.z, 0.25, 1e-12, "z");
near(moved.yaw, 0.1, 1e-12, "yaw");
const inObject = hand.wristPose("object");
near(inObject.z, 0.02, 1e-12, "in the pen frame: its z axis is the world -y"); // roll pi/2
hand.setWristPose({ z: 0.3 }, "world"); // keys left out keep their values
near(hand.wristPose().x, 0.01, 1e-12, "x kept");
check(app.undoCount === 2, "two wrist edits, two steps: " + app.undoCount);
app.undo(); app.undo();

// A fingertip by IK in the palm frame; the other fingertips stay where they are.
const thumb0 = hand.fingertip("thumb", "palm");
const finger0 = hand.fingertip("finger_1", "palm");
const residual = hand.setFingertip("thumb", [thumb0[0] - 0.004, thumb0[1], thumb0[2] - 0.004], "palm");
check(residual < 1e-5, "reachable target, residual " + residual);
const thumb1 = hand.fingertip("thumb", "palm");
near(thumb1[0], thumb0[0] - 0.004, 1e-5, "thumb x");
near(thumb1[2], thumb0[2] - 0.004, 1e-5, "thumb z");
const finger1 = hand.fingertip("finger_1", "palm");
near(finger1[0], finger0[0], 1e-5, "finger 1 held");
near(finger1[2], finger0[2], 1e-5, "finger 1 held");
// Out of reach: the fingertip goes as far as it can and the residual says by how much.
const far = hand.setFingertip("thumb", [0, 0, 1.0], "palm");
check(far > 0.7, "out of reach by " + far);
app.undo(); app.undo();
check(snapshot() === start, "fingertip edits undone exactly");

// Alignment, eq. (1): C_h = 1/4 P1 + 1/4 P2 + 1/2 P3 lands on the pen's axis, at the pen's height.
hand.setWristPose({ x: 0.03, y: 0.01 }, "world");
grasp.align("cylindrical");
const p1 = hand.fingertip("finger_1"), p2 = hand.fingertip("finger_2"), p3 = hand.fingertip("thumb");
const centre = [0, 1, 2].map(function (i) { return 0.25 * p1[i] + 0.25 * p2[i] + 0.5 * p3[i]; });
near(centre[0], 0, 1e-9, "C_h on the pen's axis (x)");
near(centre[2], 0.005, 1e-9, "C_h at the pen's centre height");
grasp.align("spherical");
let error = "";
try { grasp.align("conical"); } catch (e) { error = e.message; }
check(error === "grasp.align: the kind is \"spherical\", \"cylindrical\" or \"points\", not \"conical\"", error);

grasp.type = "whole-hand";
check(grasp.type === "whole-hand", "grasp type");
app.loadObject(app.fileName.replace(/samples\/[^/]*$/, "objects/golf_ball/golf_ball.gwobject.xml"));
const steps = app.undoCount;
check(steps === 5, "wrist, align, align, type, object: " + steps);
for (let i = 0; i < steps; ++i)
    app.undo();
check(grasp.type === "fingertip", "type undone");
check(snapshot() === start, "everything undone exactly");
for (let i = 0; i < steps; ++i)
    app.redo();
check(grasp.type === "whole-hand", "type redone");
console.log("ok");
