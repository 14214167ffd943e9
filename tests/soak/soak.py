#!/usr/bin/env python3
"""A soak: the application driven for minutes by a replayed glove recording, with edits of the world
and of the database and saves of both every few seconds, as a supervisor's session.

The recording (written here: 22 sensors at 100 Hz, the hand opening and closing every 4 s, as long
as the run) replays through `--device replay:FILE`; the script edits and saves every 2 s. The
harness reads the program's resident memory (/proc/PID/status, VmRSS) every 2 s. It fails when the
program writes anything to standard error, exits with an error, or, with --flat P, when its resident
memory at the end is more than P % above what it was after the warm-up (the first fifth of the run).

  soak.py GRASPWRIGHT [--minutes M] [--flat P] [--work DIR]
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

RESOURCES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "resources")

SCRIPT = r"""
const db = app.database;
const first = db.entries()[0].name;
const until = Date.now() + %(ms)d;
let step = 0;
while (Date.now() < until) {
    if (%(edits)s) {
    hand.setJoint("finger_1_proximal_joint", 0.05 * (step %% 10));
    db.rename(step %% 2 ? first + " again" : first, step %% 2 ? first : first + " again");
    db.save();
    app.save(%(world)s);
    }
    ++step;
    app.wait(2000);
}
const s = devices.list().length ? devices.status(devices.list()[0].spec) : { status: "absent", samples: 0 };
console.log("soak: " + step + " rounds of edits and saves; the glove " + s.status + ", " + s.samples + " samples");
"""


def recording(path, seconds):
    with open(path, "w") as f:
        f.write("graspwright-device-recording 1\nkind glove\nspec cyberglove:/dev/ttyUSB0\n")
        f.write("name CyberGlove (22 sensors) on /dev/ttyUSB0\nchannels")
        f.write("".join(" s%d" % i for i in range(22)))
        f.write("\nsamples\n")
        for i in range(int(seconds * 100)):
            t = i / 100.0
            v = 30 + 90 * (0.5 - 0.5 * math.cos(2 * math.pi * t / 4))
            f.write("%.6f 1 0 %s\n" % (t, " ".join("%.1f" % v for _ in range(22))))


def rss_kb(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("program")
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--flat", type=float, help="percent of growth after the warm-up that fails the run")
    parser.add_argument("--work")
    parser.add_argument("--without", choices=["device", "edits"], help="leave one part out, to find what grows")
    a = parser.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="graspwright-soak-")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    seconds = a.minutes * 60.0
    rec = os.path.join(work, "glove.gwrec")
    recording(rec, seconds + 30)
    db = os.path.join(work, "db")
    shutil.copytree(os.path.join(RESOURCES, "databases", "sample"), db)
    world = os.path.join(work, "world.gwworld.xml")
    script = os.path.join(work, "soak.js")
    with open(script, "w") as f:
        f.write(SCRIPT % {"ms": int(seconds * 1000), "world": repr(world),
                          "edits": "false" if a.without == "edits" else "true"})
    env = dict(os.environ, XDG_DATA_HOME=os.path.join(work, "data"))
    env.pop("DISPLAY", None)
    process = subprocess.Popen(
        [a.program, "--offscreen", "--script", script]
        + ([] if a.without == "device" else ["--device", "replay:" + rec])
        + [os.path.join(RESOURCES, "samples", "pen_grasp.gwworld.xml"), db],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    samples = []
    started = time.monotonic()
    while process.poll() is None:
        r = rss_kb(process.pid)
        if r:
            samples.append((time.monotonic() - started, r))
        time.sleep(2)
    out, err = process.communicate()
    warm = [r for t, r in samples if t >= seconds / 5]
    base = warm[0] if warm else None
    end = samples[-1][1] if samples else None
    peak = max(r for _, r in samples) if samples else None
    growth = 100.0 * (end - base) / base if base and end else float("nan")
    print(out.strip())
    marks = []
    for minute in range(1, int(a.minutes) + 1):
        at = [r for t, r in samples if t <= minute * 60.0]
        if at:
            marks.append("%d min %.1f" % (minute, at[-1] / 1024))
    if marks:
        print("soak: resident memory (MB) at " + ", ".join(marks))
    print("soak: %.1f min; resident memory %s MB after the warm-up, %s MB at the end (%+.1f %%), %s MB at most"
          % (a.minutes, base and "%.1f" % (base / 1024), end and "%.1f" % (end / 1024), growth,
             peak and "%.1f" % (peak / 1024)))
    failed = False
    if process.returncode != 0 or err.strip():
        print("soak: exit %d; standard error:\n%s" % (process.returncode, err.strip()))
        failed = True
    if a.flat is not None and not (growth <= a.flat):
        print("soak: resident memory grew %.1f %% after the warm-up, more than %.1f %%" % (growth, a.flat))
        failed = True
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
