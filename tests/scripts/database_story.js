// The supervisor's story with the bundled sample database (given on the command line with the pen
// world): browse it, put a stored grasp on the hand, add the grasp being edited, save, and reopen it
// unchanged. The sample itself is never written: the edits go to a copy.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}

// Every entry with all it holds, by name (an undone edit may leave an entry in another leaf).
function everything(db) {
    const names = db.entries().map(e => e.name).sort();
    return JSON.stringify(names.map(name => db.entry(name)));
}

const db = app.database;
check(db !== null, "the database on the command line is open");
check(db.size > 0, "the sample has entries");
const listed = db.entries();
check(listed.length === db.size, "entries() lists them all: " + listed.length + " of " + db.size);
check(/^Cache \d+\.\d of \d+ MB$/.test(db.cache().text), "cache text " + db.cache().text);

// Browsing: a stored grasp goes onto the hand as one undo step.
const stored = listed.find(e => e.grasps > 0);
check(stored !== undefined, "the sample has a grasp");
const steps = app.undoCount;
db.select(stored.name, 0);
check(app.undoCount === steps + 1, "loading a grasp is one undo step");
app.undo();

// A copy to edit, so that the bundled sample stays as it is.
db.saveAs("script_database_story");
check(app.database.size === listed.length, "the copy has every entry");
const before = everything(db);
const pen = db.entry("pen");
const added = db.addCurrentGrasp("writing");
check(added === "pen", "the grasp goes under the object being edited: " + added);
const penNow = db.entry("pen");
check(penNow.grasps.length === (pen ? pen.grasps.length : 0) + 1, "one more grasp of the pen");
check(penNow.grasps[penNow.grasps.length - 1].provenance.method === "supervised", "made by a supervisor");
check(db.dirty, "not saved yet");
db.undo();
check(everything(db) === before, "undoing the add restores the database");
db.redo();
db.save();
check(!db.dirty, "saved");
const saved = everything(db);

app.openDatabase("script_database_story");
check(everything(app.database) === saved, "reopened unchanged");

// A database that does not load leaves the one that is open.
let error = "";
try { app.openDatabase("no/such/database.gwdb.xml"); } catch (e) { error = e.message; }
check(error.indexOf("no/such/database.gwdb.xml") >= 0, "the error names the file: " + error);
check(everything(app.database) === saved, "the open database stays");
app.screenshot("script_database_story.png", "Database");
console.log("ok");
