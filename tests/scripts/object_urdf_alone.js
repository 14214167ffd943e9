// `graspwright mug.urdf`: a URDF with no finger is an object (as a YCB model.urdf), not a hand with
// no joints.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
check(hand.name === "", "no hand: " + hand.name);
check(object.name === "mug", "the object: " + object.name);
console.log("ok");
