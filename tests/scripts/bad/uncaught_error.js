// An error nobody catches: exit 1 with file, line and message.
console.log("setting a joint the hand does not have");
hand.setJoint("elbow", 0.3);
