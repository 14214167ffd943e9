#!/usr/bin/env python3
"""Crash safety at scale: random SIGKILLs of the programs that write a database.

A folder database with subtree files is edited by `db add`, `db refine`, a GUI session's Save
(renames, then Save) and a study kept in it (`study --db`). Before each kill the same edit runs to
its end on a copy, which gives the state after it; then the edit runs on the database and is killed
(SIGKILL) at a random moment of its run (half of them in its last fifth, where it writes). The database must then open (`db stats`, which finishes a
save cut short after its commit point) and equal, file for file, the state before the edit or the
state after it. Stray temporary files (`*.tmp-PID`, left by a kill before a commit point) are not
the database's and are counted apart; the provenance times an edit writes (to the second) are
compared as equal.

  crash_safety.py GRASPWRIGHT [--kills N] [--seed S] [--work DIR]

Exit 0 when every kill left the state before or after; 1 with each mixed state listed.
"""
import argparse
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

TIME = re.compile(rb'time="\d{4}-\d\d-\d\dT[^"]*"')
RESOURCES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "resources")


def snapshot(folder):
    """The database's files (temporaries apart) and their bytes, provenance times blanked."""
    files, temporaries = {}, 0
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            if ".tmp-" in name:
                temporaries += 1
                continue
            with open(path, "rb") as f:
                files[os.path.relpath(path, folder)] = TIME.sub(b'time="T"', f.read())
    return files, temporaries


def remove_temporaries(folder):
    for root, _, names in os.walk(folder):
        for name in names:
            if ".tmp-" in name:
                os.unlink(os.path.join(root, name))


def entry_names(folder):
    names = []
    for root, _, files in os.walk(folder):
        for name in files:
            if name.endswith(".gwdb.xml") or name == "index.xml":
                with open(os.path.join(root, name), "rb") as f:
                    names += [m.decode() for m in re.findall(rb'<object name="([^"]*)"', f.read())]
    return sorted(names)


def edit(kind, program, db, names, validated, rng, serial, work):
    """The command line of one edit of `db`: a study of a validated entry, renames of others."""
    name = rng.choice(names)
    names = [n for n in names if n not in validated]
    if kind == "add":
        obj = rng.choice(["pen", "mug", "can", "box", "golf_ball"])
        return [program, "db", "add", db, "--object", os.path.join(RESOURCES, "objects", obj, obj + ".gwobject.xml"),
                "--name", "added-%d" % serial]
    if kind == "refine":
        return [program, "db", "refine", db, "--entry", name, "--jobs", "1"]
    if kind == "study":
        return [program, "study", "--db", db, "--entry", rng.choice(validated), "--monte-carlo", "3", "--jobs", "1"]
    # A GUI session: two renames, then Save.
    script = os.path.join(work, "save-%d.js" % serial)
    a, b = rng.sample(names, 2)
    with open(script, "w") as f:
        f.write("const db = app.database;\n")
        f.write("db.rename(%r, %r);\n" % (a, a + "-r%d" % serial))
        f.write("db.rename(%r, %r);\n" % (b, b + "-r%d" % serial))
        f.write("db.save();\n")
    return [program, "--offscreen", "--script", script, db]


def run(command, env):
    started = time.monotonic()
    subprocess.run(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.monotonic() - started


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("program")
    parser.add_argument("--kills", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--work")
    a = parser.parse_args()
    rng = random.Random(a.seed)
    work = a.work or tempfile.mkdtemp(prefix="graspwright-crash-")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ, XDG_DATA_HOME=os.path.join(work, "data"), QT_QPA_PLATFORM="offscreen")
    env.pop("DISPLAY", None)
    db, ref = os.path.join(work, "db"), os.path.join(work, "reference")
    hand = os.path.join(RESOURCES, "hands", "trident", "trident.gwhand.xml")
    subprocess.run([a.program, "db", "generate", db, "--hand", hand, "--entries", "200", "--split-entries", "30",
                    "--leaf-capacity", "4", "--node-capacity", "4", "--computed", "10"],
                   env=env, stdout=subprocess.DEVNULL, check=True)
    # Three entries refined (validated) first, for the studies to be kept in.
    validated = sorted(rng.sample(entry_names(db), 3))
    for name in validated:
        run([a.program, "db", "refine", db, "--entry", name, "--jobs", "1"], env)
    outcomes = {"before": 0, "after": 0}
    by_kind = {}
    temporaries = 0
    mixed = []
    for k in range(a.kills):
        kind = rng.choice(["add", "refine", "save", "study"])
        command = edit(kind, a.program, db, entry_names(db), validated, rng, k, work)
        before, _ = snapshot(db)
        shutil.rmtree(ref, ignore_errors=True)
        shutil.copytree(db, ref)
        duration = run([ref if c == db else c for c in command], env)
        after, _ = snapshot(ref)
        process = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        # Half at any moment, half in the last fifth of the run, where the edit is written.
        moment = rng.uniform(0.0, duration) if rng.random() < 0.5 else rng.uniform(0.8 * duration, 1.05 * duration)
        time.sleep(moment)
        process.send_signal(signal.SIGKILL)
        process.wait()
        opened = subprocess.run([a.program, "db", "stats", db], env=env, capture_output=True, text=True)
        now, left = snapshot(db)
        temporaries += left
        remove_temporaries(db)
        state = "before" if now == before else "after" if now == after else None
        if opened.returncode != 0 or state is None:
            changed = sorted(set(now) ^ set(after) | {f for f in now if f in after and now[f] != after[f]})
            mixed.append("kill %d (%s, at %.2f of %.2f s): %s; differs from after in %s" % (
                k + 1, kind, moment, duration, opened.stderr.strip() or "opens", ", ".join(changed[:5])))
            shutil.rmtree(db)
            shutil.copytree(ref, db) # go on from the state after
            state = "mixed"
        outcomes[state] = outcomes.get(state, 0) + 1
        by_kind.setdefault(kind, {}).setdefault(state, 0)
        by_kind[kind][state] += 1
    print("crash_safety: %d kills: %d left the state before, %d the state after, %d neither; %d stray temporary files"
          % (a.kills, outcomes["before"], outcomes["after"], len(mixed), temporaries))
    for kind in sorted(by_kind):
        print("  %-7s %s" % (kind, ", ".join("%s %d" % s for s in sorted(by_kind[kind].items()))))
    for m in mixed:
        print("  " + m)
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if mixed else 0


if __name__ == "__main__":
    sys.exit(main())
