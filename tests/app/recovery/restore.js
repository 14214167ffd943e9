// The next start: the session found, restored unsaved, its state printed, and the database saved.
const s = recovery.sessions();
console.log("SESSIONS " + s.length + " " + s[0].databaseEdits + " " + s[0].worldModified);
console.log("DESCRIBED " + s[0].description.replace(/, kept at .*/, ""));
recovery.restore(0);
const db = app.database;
const contacts = hand.fingers.map(f => grasp.contact(f));
console.log("STATE " + JSON.stringify({ knuckle: hand.joint("knuckle"),
    proximal: hand.joint("finger_1_proximal_joint"), contacts: contacts,
    waypoints: grasp.waypoints().length, entries: db.entries().map(e => e.name + ": " + e.grasps) }));
console.log("UNSAVED " + app.modified + " " + db.dirty + " LEFT " + recovery.sessions().length);
db.save();
