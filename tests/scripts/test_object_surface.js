// The object's surface and mass from a script: one undo step of the world's each, as the Object
// panel's edits; values out of range are refused with the reason and change nothing.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
check(object.name === "pen", "the sample's object: " + object.name);
const before = object.surface();
check(before.friction > 0 && before.soft === false, "the pen's surface: " + JSON.stringify(before));
const mass = object.mass;
check(Math.abs(mass - 0.015) < 1e-12, "the pen weighs 15 g: " + mass);
const steps = app.undoCount;

object.setSurface({ friction: 0.9 });
const now = object.surface();
check(now.friction === 0.9 && now.soft === before.soft && now.stiffness === before.stiffness, "only the friction: " + JSON.stringify(now));
check(app.undoCount === steps + 1 && app.modified, "one step of the world's");
object.setMass(0.25);
check(object.mass === 0.25 && app.undoCount === steps + 2, "the mass, one more step");
app.undo();
check(Math.abs(object.mass - mass) < 1e-12, "undo gives the mass back");
app.undo();
check(object.surface().friction === before.friction, "and the friction");

let error = "";
try { object.setSurface({ friction: -1 }); } catch (e) { error = e.name + ": " + e.message; }
check(error === "RangeError: object.setSurface: friction must be a finite number of 0 or more, and a soft surface needs a positive stiffness", error);
error = "";
try { object.setSurface({ soft: true, stiffness: 0 }); } catch (e) { error = e.message; }
check(error.indexOf("positive stiffness") > 0, error);
error = "";
try { object.setMass(NaN); } catch (e) { error = e.name + ": " + e.message; }
check(error === "RangeError: object.setMass: the mass must be a positive number of kilograms", error);
check(object.surface().friction === before.friction && Math.abs(object.mass - mass) < 1e-12, "nothing changed");
check(app.undoCount === steps + 2, "no step pushed: " + app.undoCount);
console.log("ok");
