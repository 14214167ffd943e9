// The refinement pictures of docs/refinement.md, on the paper's hand and the YCB golf ball from the
// shared data beside the project. From the project's root:
//   build/app/graspwright --offscreen --size 1400x900 --script scripts/make_refinement_screenshots.js \
//       tests/scripts/worlds/sdh_golf_ball.gwworld.xml
const r = grasp.refine();
if (!r.forceClosure || !r.validation.passed)
    throw new Error("the refinement did not reach a validated force-closure grasp");
app.screenshot("docs/images/refinement.png");
app.screenshot("docs/images/panel-refinement.png", "Refinement");
app.quit(0);
