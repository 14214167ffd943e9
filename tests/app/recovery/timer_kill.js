// Two edits and a timer of a second, then a wait for the kill.
recovery.setInterval(1);
hand.setJoint("knuckle", 0.4);
app.database.rename(app.database.entries()[0].name, "timed");
app.wait(1600);
console.log("KEPT " + recovery.writes());
app.wait(600000);
