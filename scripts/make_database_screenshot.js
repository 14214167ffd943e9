// Makes docs/images/database-browser.png (run from the project's root):
//   graspwright --offscreen --size 1400x900 --script scripts/make_database_screenshot.js
//     resources/samples/pen_grasp.gwworld.xml resources/databases/sample
const db = app.database;
const entry = db.entries().find(e => e.name === "pen") || db.entries().find(e => e.grasps > 0);
db.select(entry.name, 0);
app.screenshot("docs/images/database-browser.png");
app.quit(0);
