// The timer's two edits restored, then undone back to the files as saved.
recovery.restore(0);
console.log("AFTER " + hand.joint("knuckle") + " " + app.database.entries()[0].name);
app.undo(); app.database.undo();
console.log("UNDONE " + hand.joint("knuckle") + " " + app.modified + " " + app.database.dirty);
