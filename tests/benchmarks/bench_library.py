#!/usr/bin/python3
"""Opening a database and answering its first query from Python, the folder database against its
library file (graspwright db export-lib), side by side in the same process and reported as ratios.

    bench_library.py GRASPWRIGHT [--entries N] [--keep DIR] [--rounds R]

Makes (or, with --keep, reuses) a generated database of N entries (default 100000; descriptors
computed for 2000 shapes, the rest jittered copies), exports its library, then times R rounds
(default 7) of each, alternating: open, then one k = 5 query of a new object's descriptor, then the
best grasp read. The object is described once beforehand (graspwright.describe), since describing
a mesh costs the same for both. Each round opens afresh, so the folder database parses the subtree
files the query needs as a program's first query does; the files are in the OS cache for both."""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def main():
    p = argparse.ArgumentParser()
    p.add_argument("graspwright")
    p.add_argument("--entries", type=int, default=100000)
    p.add_argument("--keep")
    p.add_argument("--rounds", type=int, default=7)
    a = p.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(a.graspwright)), "python"))
    import graspwright

    work = a.keep or tempfile.mkdtemp(prefix="gw_bench_library_")
    db = os.path.join(work, "db%d" % a.entries)
    lib = db + ".gwlib"
    hand = os.path.join(root, "resources", "hands", "trident", "trident.gwhand.xml")
    if not os.path.exists(os.path.join(db, "index.xml")):
        t = time.perf_counter()
        subprocess.run([a.graspwright, "db", "generate", db, "--hand", hand, "--entries", str(a.entries),
                        "--computed", "2000"], check=True, capture_output=True)
        print("generated %d entries in %.1f s" % (a.entries, time.perf_counter() - t))
    t = time.perf_counter()
    subprocess.run([a.graspwright, "db", "export-lib", db, lib], check=True, capture_output=True)
    print("exported the library in %.1f s: %.1f MB (the folder: %.1f MB)" % (
        time.perf_counter() - t, os.path.getsize(lib) / 1e6,
        sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(db) for f in fs) / 1e6))

    queries = [graspwright.describe(os.path.join(root, "resources", "objects", o, o + ".gwobject.xml"))
               for o in ("pen", "mug", "can", "golf_ball", "tennis_ball", "box", "capsule")]

    def first_query(open_it, q):
        t0 = time.perf_counter()
        store = open_it()
        t1 = time.perf_counter()
        hits = store.query_descriptor(q, k=5)
        wrist = hits[0].grasp.wrist
        t2 = time.perf_counter()
        assert wrist.shape == (4, 4)
        return (t1 - t0) * 1e3, (t2 - t1) * 1e3, [h.name for h in hits]

    rows = {"folder": [], "library": []}
    for r in range(a.rounds):
        q = queries[r % len(queries)]
        f = first_query(lambda: graspwright.Database.open(db), q)
        l = first_query(lambda: graspwright.Library.open(lib), q)
        assert f[2] == l[2], (f[2], l[2])  # the same answer
        rows["folder"].append(f)
        rows["library"].append(l)
    print("median of %d rounds, %d entries:" % (a.rounds, a.entries))
    med = {}
    for name, rs in rows.items():
        o = statistics.median(x[0] for x in rs)
        q = statistics.median(x[1] for x in rs)
        s = statistics.median(x[0] + x[1] for x in rs)
        med[name] = s
        print("  %-8s open %8.2f ms   first query %8.2f ms   together %8.2f ms" % (name, o, q, s))
    print("library / folder, open and first query together: %.4f (the folder takes %.0fx as long)" % (
        med["library"] / med["folder"], med["folder"] / med["library"]))
    if not a.keep:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
