"""A database as a library file (graspwright db export-lib) read from Python: the same entries and
the same answers as the database folder, opened without parsing any XML."""
import os
import subprocess

import numpy as np
import pytest

import graspwright

RESOURCES = os.environ["GW_RESOURCES"]
EXE = os.environ["GW_EXECUTABLE"]
SAMPLE = os.path.join(RESOURCES, "databases", "sample")
PEN = os.path.join(RESOURCES, "objects", "pen", "pen.gwobject.xml")
MUG = os.path.join(RESOURCES, "objects", "mug", "mug.gwobject.xml")


def test_the_library_answers_as_the_database(tmp_path):
    out = tmp_path / "sample.gwlib"
    subprocess.run([EXE, "db", "export-lib", SAMPLE, str(out)], check=True, capture_output=True)
    db = graspwright.Database.open(SAMPLE)
    lib = graspwright.Library.open(str(out))
    assert (lib.name, lib.hand, lib.descriptor, len(lib)) == (db.name, db.hand, db.descriptor, len(db))
    assert os.path.samefile(lib.hand_file, db.hand_file)
    for obj in (PEN, MUG):
        a, b = db.query(obj, k=4), lib.query(obj, k=4)
        assert [h.name for h in a] == [h.name for h in b]
        assert [h.distance for h in a] == [h.distance for h in b]
        assert a[0].components == b[0].components
        np.testing.assert_array_equal(a[0].grasp.wrist, b[0].grasp.wrist)
    d = graspwright.describe(PEN)
    assert [h.name for h in lib.query_descriptor(d, k=3)] == [h.name for h in db.query_descriptor(d, k=3)]
    assert lib.entry("mug")[0].joints == db.entry("mug")[0].joints
    assert lib.entry("nothing") is None


def test_a_file_that_is_no_library_raises_with_its_name(tmp_path):
    bad = tmp_path / "bad.gwlib"
    bad.write_bytes(b"GWLIB\0\0\1" + b"\0" * 3)
    with pytest.raises(graspwright.LoadError, match=r"bad\.gwlib: the header is cut short"):
        graspwright.Library.open(str(bad))
