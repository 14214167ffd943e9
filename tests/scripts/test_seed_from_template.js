// grasp.seedFromTemplate(): the hand's template placed on the pen as one undo step, which undoes
// exactly; with a hand alone it throws and changes nothing.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
function snapshot() {
    return JSON.stringify({ joints: hand.joints.map(function (j) { return hand.joint(j); }), wrist: hand.wristPose(),
                            type: grasp.type, path: grasp.waypoints() });
}

const start = snapshot();
grasp.seedFromTemplate();
check(app.undoCount === 1, "one undo step: " + app.undoCount);
check(snapshot() !== start, "the hand moved");
check(grasp.type === "fingertip", "a pen takes a fingertip grasp: " + grasp.type);
const phases = grasp.waypoints().map(function (w) { return w.phase; }).join(",");
check(phases === "approach,preshape,close", "the template's path: " + phases);
const seeded = snapshot();
app.undo();
check(snapshot() === start, "undone exactly");
app.redo();
check(snapshot() === seeded, "redone");

// A hand alone: there is nothing to seed a grasp for, and nothing changes.
app.open(app.fileName.replace(/samples\/[^/]*$/, "hands/trident/trident.urdf"));
const alone = snapshot();
let error = "";
try { grasp.seedFromTemplate(); } catch (e) { error = e.message; }
check(error === "grasp.seedFromTemplate: load a hand and an object first", error);
check(app.undoCount === 0 && snapshot() === alone, "nothing changed");
console.log("ok");
