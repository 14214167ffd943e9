// Two documents, two histories: the world being edited and the open grasp database each have their
// own undo stack, clean state and unsaved mark (given on the command line: the pen world and the
// bundled sample database, which is never written: the edits go to a copy).
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}

const db = app.database;
let error = "";
check(db !== null, "the database on the command line is open");
db.saveAs("script_database_history");
check(!db.dirty && db.undoCount === 0, "a fresh copy, saved, with no history");
check(!app.modified && app.undoCount === 0, "the world as opened");

// Renaming a database entry is the database's edit, not the world's.
const name = db.entries()[0].name;
db.rename(name, name + "_renamed");
check(db.dirty, "the rename is an unsaved edit of the database");
check(db.undoCount === 1 && db.undoIndex === 1, "one step of the database's history: " + db.undoCount);
check(!app.modified, "renaming a database entry leaves the world unmodified");
check(app.undoCount === 0, "and out of the world's history: " + app.undoCount);
app.undo(); // the world's history is empty: nothing happens to the database
check(db.entry(name + "_renamed") !== null, "app.undo() does not undo the database's edit");

// Saving the world leaves the database's edit unsaved.
hand.setJoint("knuckle", 0.2);
check(app.modified && app.undoCount === 1, "the joint is the world's edit");
check(db.undoCount === 1, "and not the database's");
app.save("script_database_history.gwworld.xml");
check(!app.modified, "the world is saved");
check(db.dirty, "saving the world leaves the database's edit unsaved");

// The History panel on either document, as focus puts it in the GUI.
check(app.history === "world", "the world's history first: " + app.history);
app.history = "database";
check(app.history === "database", "then the database's");
app.screenshot("script_database_history.png", "History");
app.history = "world";
error = "";
try { app.history = "both"; } catch (e) { error = e.message; }
check(error === "app.history: 'both' is no document; it is \"world\" or \"database\"", "a bad document: " + error);
check(app.history === "world", "and the history stays");

// Another world: the world's history starts anew, the database's stays.
app.open("script_database_history.gwworld.xml");
check(app.undoCount === 0, "the world's history is the new world's");
check(db.undoCount === 1 && db.dirty, "the database's history outlives the world");
db.undo();
check(db.entry(name) !== null && db.entry(name + "_renamed") === null, "the rename is undone");
check(!db.dirty, "undone back to where it was saved, the database is clean again");
db.redo();
check(db.entry(name + "_renamed") !== null && db.dirty, "redone");
db.save();
check(!db.dirty && db.undoIndex === 1, "saved where the history stands");
db.undo();
check(db.dirty, "undoing past the save is unsaved again");
db.redo();

// Save As keeps the history: the edits go on in the copy.
db.saveAs("script_database_history_2");
check(!db.dirty && db.undoCount === 1, "Save As keeps the steps: " + db.undoCount);
db.undo();
check(db.entry(name) !== null, "the rename undone in the copy");
// Opening another database starts its history anew.
app.openDatabase("script_database_history");
check(db.undoCount === 0 && !db.dirty, "another database, another history");
error = "";
db.close();
check(app.database === null, "closed");
try { db.undo(); } catch (e) { error = e.message; }
check(error === "database.undo: no database is open", "undo without a database: " + error);
console.log("ok");
