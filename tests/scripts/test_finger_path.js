// The finger path (approach -> preshape -> close) and contact settings through the script API.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
function near(a, b, what) {
    check(Math.abs(a - b) < 1e-12, what + ": " + a + " vs " + b);
}

hand.preshape("open");
grasp.recordWaypoint("approach");
hand.preshape("pen-pinch");
grasp.recordWaypoint("preshape");
hand.setJoint("thumb_distal_joint", 1.3);
grasp.recordWaypoint("close");
const w = grasp.waypoints();
check(w.length === 3, "three waypoints");
check(w[0].phase === "approach" && w[0].time === 0 && w[2].phase === "close" && w[2].time === 2, JSON.stringify(w));
// halfway between the approach (open: 0) and the preshape (pen-pinch: 1.1089)
near(grasp.jointsAt(0.5)["thumb_distal_joint"], 1.1089 / 2, "linear in joint space");
near(grasp.jointsAt(2.0)["thumb_distal_joint"], 1.3, "the close waypoint");
near(grasp.jointsAt(99)["thumb_distal_joint"], 1.3, "after the end");

check(grasp.contact("thumb").active === true, "contacts start active");
grasp.setContact("thumb", 4.5, true);
grasp.setContact("finger_1", 1.0, false);
check(grasp.contact("finger_1").active === false && grasp.contact("thumb").force === 4.5, "contact settings");
const steps = app.undoCount;
check(steps === 8, "preshape, record, preshape, record, joint, record, contact, contact: " + steps);
app.undo(); app.undo();
check(grasp.contact("thumb").force === 2 && grasp.contact("finger_1").active, "contacts undone");
grasp.removeWaypoint(1);
check(grasp.waypoints().length === 2, "removed");
app.undo();
check(grasp.waypoints().length === 3, "removal undone");
let error = "";
try { grasp.setContact("pinky", 1); } catch (e) { error = e.message; }
check(error === "grasp.setContact: the hand has no finger 'pinky'", error);
console.log("ok");
