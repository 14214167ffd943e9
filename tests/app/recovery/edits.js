// Ten edits: five of the world (joints, a contact, a waypoint), five of the database (renames with
// characters XML escapes, removals, the grasp being edited added); state() gives what they leave as JSON.
const db = app.database;
const names = db.entries().map(e => e.name);
hand.setJoint("knuckle", 0.3);
grasp.setContact(hand.fingers[0], 3.5, false);
db.rename(names[0], names[0] + " <renamed> & \"co\"");
db.remove(names[1]);
grasp.recordWaypoint("approach");
db.addCurrentGrasp();
hand.setJoint("finger_1_proximal_joint", 0.1);
db.rename(names[2], "third");
db.remove(names[3]);
hand.setJoint("knuckle", 0.35);
function state() {
    const contacts = hand.fingers.map(f => grasp.contact(f));
    return JSON.stringify({ knuckle: hand.joint("knuckle"), proximal: hand.joint("finger_1_proximal_joint"),
        contacts: contacts, waypoints: grasp.waypoints().length,
        entries: db.entries().map(e => e.name + ": " + e.grasps) });
}
