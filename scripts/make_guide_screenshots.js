// The pictures of docs/guide.md, made by walking the guide's steps: from the project's root,
//   build/app/graspwright --offscreen --size 1280x800 --script scripts/make_guide_screenshots.js
// (scripts/make_guide_screenshots.sh runs it, then the two tests that picture Refine All and the study).
// The database goes to build/guide-db, made anew.
const db = "build/guide-db";

// 1. The hand, and a new database for it.
app.open("resources/hands/trident/trident.gwhand.xml");
app.newDatabase(db);
app.screenshot("docs/images/guide-1-new-database.png");

// 2. An object, and the hand's own template grasp for it.
app.loadObject("resources/objects/golf_ball/golf_ball.gwobject.xml");
grasp.seedFromTemplate();
app.fitView();
app.screenshot("docs/images/guide-2-template.png");

// 3. Shaped by hand: a joint of the thumb, then the fingertips' handles (inverse kinematics).
hand.setJoint("thumb_proximal_joint", hand.joint("thumb_proximal_joint") - 0.05);
app.screenshot("docs/images/guide-3-joints.png", "Joints");

// 4. A glove recording played onto the hand: the Devices panel while it runs.
devices.connect("replay:tests/scripts/recordings/glove_close.gwrec");
app.wait(400);
app.screenshot("docs/images/guide-4-devices.png", "Devices");
devices.disconnect("replay:tests/scripts/recordings/glove_close.gwrec");
grasp.seedFromTemplate(); // back to the template for the refinement

// 5. Refined: closed on the ball, forces within the friction cones, validated in six directions.
const refined = grasp.refine();
if (!refined.validation.passed)
    throw new Error("the guide's grasp did not pass validation: " + refined.validation.reason);
app.fitView();
app.screenshot("docs/images/guide-5-refined.png");
app.screenshot("docs/images/guide-5-refinement-panel.png", "Refinement");

// 6. Into the database, saved.
app.database.addCurrentGrasp("ball");
app.database.save();
app.database.select("golf_ball", 0);
app.screenshot("docs/images/guide-6-entry.png", "Database");

// 7. The next object asks the database for the grasp of the most similar one.
app.open("resources/hands/trident/trident.gwhand.xml");
app.loadObject("resources/objects/tennis_ball/tennis_ball.gwobject.xml");
const report = grasp.transferFrom("golf_ball", 0, { refine: true });
app.fitView();
app.screenshot("docs/images/guide-7-transfer.png");
console.log("transfer from golf_ball: " + JSON.stringify(report));

// 9. The database's grasps for other tools: File > Database > Export Grasps and Import Grasps.
app.screenshot("docs/images/guide-9-export-menu.png", "DatabaseMenu");
app.quit(0);
