// Save and reopen through the script API: the values come back exactly.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}

hand.setJoint("finger_2_distal_joint", 0.123456789);
app.save("script_save_reopen.gwworld.xml");
check(!app.modified, "saved is clean");
check(app.fileName === "script_save_reopen.gwworld.xml", "file name " + app.fileName);
app.open(app.fileName);
check(hand.joint("finger_2_distal_joint") === 0.123456789, "exact value after reopening");

let error = "";
try { app.open("no/such/world.gwworld.xml"); } catch (e) { error = e.message; }
check(error === "no/such/world.gwworld.xml: cannot open the file: No such file or directory", "open error: " + error);
check(hand.joint("finger_2_distal_joint") === 0.123456789, "a failed open keeps the document");
app.screenshot("script_screenshot.png");
console.log("ok");
