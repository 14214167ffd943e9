// Makes the pictures of the docs: graspwright --offscreen --size 1280x800 --script scripts/make_screenshots.js
//   resources/samples/pen_grasp.gwworld.xml   (run from the project's root)
app.screenshot("docs/images/main-window.png");
const panels = ["Joints", "Wrist", "Fingertips", "Grasp", "Object", "History"];
hand.preshape("open");
grasp.recordWaypoint("approach");
hand.preshape("pen-pinch");
grasp.recordWaypoint("preshape");
grasp.align("cylindrical");
panels.forEach(function (p) { app.screenshot("docs/images/panel-" + p.toLowerCase() + ".png", p); });
app.quit(0);
