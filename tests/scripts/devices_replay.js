// Devices from a script, offscreen: the glove recording given with --device replay:FILE pre-shapes
// the fingers as one undo step, its status says when it ended, a recording of it replays the same,
// and a bad spec is an error with its sentence.
function check(condition, what) {
    if (!condition)
        throw new Error("check failed: " + what);
}
check(devices.list().length === 1 && devices.list()[0].kind === "glove", JSON.stringify(devices.list()));
const spec = devices.list()[0].spec;
app.wait(1200); // it started with the application
const s = devices.status(spec);
check(s.status === "finished", JSON.stringify(s));
check(s.message === "end of the recording (41 samples, 0.4 s)", s.message);
check(s.samples === 41, "samples: " + s.samples);
// From open to a fist and half back: the knuckle (0 to 60 degrees) ends half bent.
const knuckle = hand.joint("knuckle");
check(Math.abs(knuckle - 0.5 * Math.PI / 3) < 1e-6, "knuckle " + knuckle);
check(app.undoCount === 1, "one undo step: " + app.undoCount);
const latency = devices.latency();
// Measured, not bounded: how long it takes is the machine's (bench_devices measures it).
check(latency.count > 0 && latency.median >= 0 && latency.median <= latency.max, JSON.stringify(latency));
app.undo();
check(hand.joint("knuckle") === 0, "undone: " + hand.joint("knuckle"));

// Replayed again and recorded: the recording replays as the glove did.
devices.disconnect(spec);
check(devices.list().length === 0, "disconnected");
devices.connect(spec);
devices.record(spec);
app.wait(1200);
devices.stopRecording(spec, "script_devices_replay.gwrec");
devices.disconnect(spec);
app.undo();
devices.connect("replay:script_devices_replay.gwrec");
app.wait(1200);
check(devices.status("replay:script_devices_replay.gwrec").samples === 41, "all 41 samples recorded");
check(Math.abs(hand.joint("knuckle") - knuckle) < 1e-6, "the recording replays: " + hand.joint("knuckle"));

let message = "";
try {
    devices.connect("theremin");
} catch (e) {
    message = e.message;
}
check(message === "devices.connect: unknown device 'theremin' (give spacenav, spacenav-hid, p5, polhemus:/dev/ttyX, cyberglove:/dev/ttyX or replay:FILE)", message);
try {
    app.wait(-1);
} catch (e) {
    message = e.message;
}
check(message === "app.wait: -1 ms is not between 0 and 600000", message);
console.log("ok");
app.quit(0);
