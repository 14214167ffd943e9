// Database > Export Grasps and Import Grasps with a grasp made in the editor: its MoveIt YAML comes
// back unchanged in every field moveit_msgs/Grasp holds (the wrist, the pre-grasp and grasp
// postures, the approach), as one undo step; the sample itself is never written (a copy is edited).
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
function near(a, b, tolerance, what) {
    check(Math.abs(a - b) <= tolerance, what + ": " + a + " vs " + b);
}
function sameJoints(a, b, what) {
    const names = Object.keys(b);
    for (const n of names)
        check(a[n] === b[n], what + " " + n + ": " + a[n] + " vs " + b[n]);
}
function phase(g, name) {
    return g.path.find(w => w.phase === name);
}

const db = app.database;
db.saveAs("script_database_exchange");

// A grasp made in the editor: approach, preshape and close recorded from the sliders.
const at = hand.wristPose("object");
hand.preshape("open");
hand.setWristPose({ x: at.x - 0.04, z: at.z + 0.03 }, "object");
grasp.recordWaypoint("approach");
hand.setWristPose({ x: at.x, z: at.z }, "object");
hand.preshape("pen-pinch");
hand.setJoint("knuckle", 0.125);
grasp.recordWaypoint("preshape");
hand.setJoint("thumb_distal_joint", 1.3);
hand.setJoint("finger_1_distal_joint", 1.25);
grasp.recordWaypoint("close");
check(db.addCurrentGrasp("writing") === "pen", "the grasp goes under the pen");
const made = db.entry("pen").grasps.length;
const ours = db.entry("pen").grasps[made - 1];

check(db.exportGrasps("script_database_exchange.yaml", "", "pen") === made, "every grasp of the pen exported");
const steps = db.undoCount;
check(db.importGrasps("script_database_exchange.yaml") === made, "and read back");
check(db.undoCount === steps + 1, "the import is one undo step");
const pen = db.entry("pen");
check(pen.grasps.length === 2 * made, "the pen's grasps twice: " + pen.grasps.length);
const back = pen.grasps[2 * made - 1];
check(back.name === ours.name, "id: " + back.name);
check(back.provenance.method === "imported", "imported: " + back.provenance.method);
for (let i = 0; i < 16; ++i)
    near(back.wrist[i], ours.wrist[i], 1e-12, "grasp_pose " + i);
sameJoints(phase(back, "preshape").joints, phase(ours, "preshape").joints, "pre_grasp_posture");
sameJoints(phase(back, "close").joints, phase(ours, "close").joints, "grasp_posture");
for (let i = 0; i < 16; ++i)
    near(phase(back, "approach").wrist[i], phase(ours, "approach").wrist[i], 1e-7, "pre_grasp_approach " + i);

db.undo();
check(db.entry("pen").grasps.length === made, "undoing the import removes what it added");

let error = "";
try { db.importGrasps("script_database_exchange.json"); } catch (e) { error = e.message; }
check(error === "script_database_exchange.json: the file's name says no format (.yaml, .xml, .npy, .h5); name the format",
      "a file of no format: " + error);
error = "";
try { db.exportGrasps("script_database_exchange.h5"); } catch (e) { error = e.message; }
check(error === "ACRONYM's format is for grippers of two jaws; hand 'trident' has 3 fingers", "ACRONYM: " + error);
console.log("ok");
