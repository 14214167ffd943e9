// Joints through the script API: the same undo commands as the sliders, exact undo and redo.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
function near(a, b, what) {
    check(Math.abs(a - b) < 1e-12, what + ": " + a + " != " + b);
}

check(hand.name === "trident", "hand name " + hand.name);
check(JSON.stringify(hand.joints) === JSON.stringify(["knuckle", "finger_1_proximal_joint", "finger_1_distal_joint",
    "finger_2_proximal_joint", "finger_2_distal_joint", "thumb_proximal_joint", "thumb_distal_joint"]),
    "joint order " + hand.joints);

const start = hand.joints.map(function (j) { return hand.joint(j); });
near(hand.joint("finger_1_distal_joint"), 1.1944, "value from the world file");
check(app.undoCount === 0 && !app.modified, "fresh document");

hand.setJoint("knuckle", 0.4);
hand.setJoint("thumb_proximal_joint", 0.9);
hand.setJoint("thumb_proximal_joint", 5.0); // clamped to the joint's upper limit, pi/2
check(app.undoCount === 3, "one step per call, got " + app.undoCount);
near(hand.joint("knuckle"), 0.4, "knuckle");
near(hand.joint("thumb_proximal_joint"), Math.PI / 2, "clamped");
check(app.modified, "modified after edits");

app.undo(); app.undo(); app.undo();
hand.joints.forEach(function (j, i) { near(hand.joint(j), start[i], "undo back to the start, " + j); });
check(!app.modified, "clean after undoing everything");
app.redo(); app.redo(); app.redo();
near(hand.joint("knuckle"), 0.4, "redo knuckle");
near(hand.joint("thumb_proximal_joint"), Math.PI / 2, "redo thumb");

let error = "";
try { hand.setJoint("knuckle", NaN); } catch (e) { error = e.message; }
check(error === "hand.setJoint: the value for 'knuckle' is not a finite number", "NaN refused: " + error);
check(app.undoCount === 3, "a refused edit pushes nothing");
console.log("ok");
