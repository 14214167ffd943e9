// The parametric study from a script on the sample pen grasp: refined first, then a small grid as
// pose errors (the pen where it was made and 5 cm away), the same with the hand re-aiming, and the
// same results on one worker or two.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
const refined = grasp.refine();
check(refined.validation.passed, "the refined grasp holds: " + refined.validation.reason);
const grid = { x_cm: [0, 5], y_cm: [0], angle_deg: [0, -5] };
const a = grasp.study({ grid: grid, jobs: 2 });
check(a.count === 4 && a.trials.length === 4, "four trials: " + a.count);
check(a.trials[0].passed, "in place it holds: " + a.trials[0].reason);
check(a.table.length === 1 && a.table[0].length === 2, "one row of two cells");
check(a.table[0][0].x_cm === 0 && a.table[0][1].x_cm === 5, "columns by x");
for (const [cell, first] of [[a.table[0][0], 0], [a.table[0][1], 2]]) {
    const failed = [a.trials[first], a.trials[first + 1]].filter(function (t) { return !t.passed; }).length;
    check(cell.colour === (failed === 0 ? "green" : failed === 1 ? "yellow" : "red"), "colour of " + JSON.stringify(cell));
    check(cell.failed.length === failed, "failed angles of " + JSON.stringify(cell));
}
check(a.low <= a.rate && a.rate <= a.high, "the interval holds the rate");
const one = grasp.study({ grid: grid, jobs: 1 });
check(JSON.stringify(one.trials) === JSON.stringify(a.trials), "the same results on one worker");
const follow = grasp.study({ grid: { x_cm: [5], y_cm: [0], angle_deg: [0] }, follow: true });
check(follow.trials[0].passed, "re-aimed, 5 cm away holds too: " + follow.trials[0].reason);
// Kept with the grasp's validation: a rerun of the same study replaces it, a revision sits beside it.
const kept = grasp.study({ grid: grid, store: true });
check(kept.stored && !a.stored, "stored only when asked");
grasp.study({ grid: grid, store: true });
grasp.study({ grid: grid, store: true, palmOffset: 3 });
app.newDatabase("script_test_study.gwdb.xml");
const entry = app.database.addCurrentGrasp("pen");
const studies = app.database.entry(entry).grasps[0].validation.studies;
check(studies.length === 2, "one study and its revision: " + JSON.stringify(studies));
check(studies[0].passed === kept.passed && studies[1].palmOffset === 0.003, JSON.stringify(studies));
let message = "";
try {
    grasp.study({ grid: "tiny" });
} catch (e) {
    message = e.message;
}
check(message === "grasp.study: grid must be \"paper\" or {x_cm, y_cm, angle_deg}, not 'tiny'", message);
console.log("ok");
app.quit(0);
