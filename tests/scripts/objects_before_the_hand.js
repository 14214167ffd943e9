// The command line `graspwright mug.gwobject.xml trident.urdf`: an object description is an object
// wherever it comes, and the hand named after it does not replace it.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
check(hand.name === "trident", "the hand: " + hand.name);
check(hand.joints.length > 0, "the hand's joints: " + hand.joints);
check(object.name === "mug", "the object: " + object.name);
console.log("ok");

