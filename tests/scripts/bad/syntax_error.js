// A script with a syntax error on line 4.
console.log("never printed");

if (hand.joints.length > 0 {
}
