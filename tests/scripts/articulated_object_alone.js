// `graspwright scissors.urdf`: an articulated object (a joint, no finger) is an object, not a hand.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
check(hand.name === "", "no hand: " + hand.name);
check(object.name === "scissors", "the object: " + object.name);
console.log("ok");
