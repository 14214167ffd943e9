"""The exchange formats as the other tools' users read them (docs/file-formats.md): the sample
database exported by `graspwright export` and loaded with NumPy (DexGraspBench), h5py (ACRONYM) and
PyYAML (MoveIt), with the documented shapes, dtypes and field order."""
import os
import subprocess

import h5py
import numpy as np
import pytest
import yaml

import graspwright

RESOURCES = os.environ["GW_RESOURCES"]
EXE = os.environ["GW_EXECUTABLE"]
SAMPLE = os.path.join(RESOURCES, "databases", "sample")
TRIDENT = os.path.join(RESOURCES, "hands", "trident", "trident.gwhand.xml")
GRIPPER = os.path.join(RESOURCES, "hands", "parallel_gripper", "parallel_gripper.urdf")
TRIDENT_JOINTS = ["knuckle", "finger_1_proximal_joint", "finger_1_distal_joint", "finger_2_proximal_joint",
                  "finger_2_distal_joint", "thumb_proximal_joint", "thumb_distal_joint"]


def run(*args, rc=0):
    p = subprocess.run([EXE, *args], capture_output=True, text=True)
    assert p.returncode == rc, p.stderr
    return p


def test_dexgraspbench_arrays_of_the_sample_load_in_numpy(tmp_path):
    run("export", str(tmp_path / "graspdata"), "--db", SAMPLE)
    db = graspwright.Database.open(SAMPLE)
    files = sorted((tmp_path / "graspdata").glob("*/*.npy"))
    assert len(files) == 10  # one grasp per entry of the sample, one file per grasp
    for f in files:
        d = np.load(f, allow_pickle=True).item()  # as DexGraspBench's evaluation reads it
        assert list(d)[:6] == ["obj_pose", "obj_scale", "obj_path", "pregrasp_qpos", "grasp_qpos", "squeeze_qpos"]
        np.testing.assert_array_equal(d["obj_pose"], [0, 0, 0, 1, 0, 0, 0])
        assert d["obj_scale"] == 1.0 and os.path.exists(d["obj_path"])
        assert d["joint_names"] == TRIDENT_JOINTS and d["hand"] == "trident"
        for key in ("pregrasp_qpos", "grasp_qpos", "squeeze_qpos"):
            q = d[key]
            assert q.dtype == np.float64 and q.shape == (7 + 7,)
            assert np.linalg.norm(q[3:7]) == pytest.approx(1.0, abs=1e-12)  # qw, qx, qy, qz
        # The wrist of the first seven is the stored grasp's, position then w-first quaternion.
        g = db.entry(d["obj_name"])[0]
        np.testing.assert_allclose(d["grasp_qpos"][:3], g.wrist[:3, 3], atol=1e-15)
        w, x, y, z = d["grasp_qpos"][3:7]
        rotation = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                             [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                             [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        np.testing.assert_allclose(rotation, g.wrist[:3, :3], atol=1e-12)
    # One file of an object's grasps: (N, 7 + J) stacked, (7 + J,) for one, as DexGraspBench's own files.
    run("export", str(tmp_path / "pen.npy"), "--db", SAMPLE, "--entry", "pen")
    assert np.load(tmp_path / "pen.npy", allow_pickle=True).item()["squeeze_qpos"].shape == (14,)


def test_moveit_yaml_reads_as_moveit_msgs_grasp(tmp_path):
    run("export", str(tmp_path / "grasps.yaml"), "--db", SAMPLE)
    messages = list(yaml.safe_load_all((tmp_path / "grasps.yaml").read_text()))
    messages = [m for m in messages if m is not None]
    assert len(messages) == 10
    for m in messages:
        assert list(m) == ["id", "pre_grasp_posture", "grasp_posture", "grasp_pose", "grasp_quality",
                           "pre_grasp_approach", "post_grasp_retreat", "post_place_retreat", "max_contact_force",
                           "allowed_touch_objects"]
        assert m["pre_grasp_posture"]["joint_names"] == TRIDENT_JOINTS
        assert m["pre_grasp_posture"]["header"] == {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}
        assert len(m["grasp_posture"]["points"][0]["positions"]) == 7
        assert m["grasp_pose"]["header"]["frame_id"] == m["id"].split("/")[0] == m["allowed_touch_objects"][0]
        q = m["grasp_pose"]["pose"]["orientation"]
        assert q["x"] ** 2 + q["y"] ** 2 + q["z"] ** 2 + q["w"] ** 2 == pytest.approx(1.0, abs=1e-12)
        assert isinstance(m["grasp_quality"], float)


def test_acronym_hdf5_reads_with_h5py(tmp_path):
    # A two-jaw database: the bundled gripper's template grasps of two objects.
    db = tmp_path / "gripper_db"
    run("db", "new", str(db), "--hand", GRIPPER)
    run("db", "add", str(db), "--object", os.path.join(RESOURCES, "objects", "can", "can.gwobject.xml"))
    run("export", str(tmp_path / "can.h5"), "--db", str(db), "--entry", "can")
    with h5py.File(tmp_path / "can.h5", "r") as f:  # as acronym_tools.load_grasps reads it
        transforms = np.array(f["grasps/transforms"])
        success = np.array(f["grasps/qualities/flex/object_in_gripper"])
        assert transforms.shape == (1, 4, 4) and transforms.dtype == np.float64
        assert success.dtype == np.int64 and success.tolist() == [0]  # a template, never validated
        np.testing.assert_allclose(transforms[0][3], [0, 0, 0, 1])
        assert f["object/file"][()].decode().endswith("can.gwobject.xml")
        assert f["gripper/type"][()].decode() == "parallel_gripper"
    g = graspwright.Database.open(str(db)).entry("can")[0]
    np.testing.assert_array_equal(transforms[0], g.wrist)
    # Three fingers are no two-jaw gripper.
    p = run("export", str(tmp_path / "pen.h5"), "--db", SAMPLE, "--entry", "pen", rc=1)
    assert p.stderr.strip().endswith("ACRONYM's format is for grippers of two jaws; hand 'trident' has 3 fingers")


def test_import_into_a_database_and_the_errors(tmp_path):
    run("export", str(tmp_path / "pen.yaml"), "--db", SAMPLE, "--entry", "pen")
    copy = tmp_path / "copy"
    run("db", "new", str(copy), "--hand", TRIDENT)
    p = run("import", str(tmp_path / "pen.yaml"), "--db", str(copy), rc=1)
    assert "no entry 'pen' for the grasps of pen: add the object first (db add), or name the entry" in p.stderr
    run("db", "add", str(copy), "--object", os.path.join(RESOURCES, "objects", "pen", "pen.gwobject.xml"))
    run("import", str(tmp_path / "pen.yaml"), "--db", str(copy))
    grasps = graspwright.Database.open(str(copy)).entry("pen")
    assert len(grasps) == 2 and grasps[1].provenance == "imported"
    original = graspwright.Database.open(SAMPLE).entry("pen")[0]
    np.testing.assert_allclose(grasps[1].wrist, original.wrist, atol=1e-12)
    p = run("import", str(tmp_path / "pen.json"), "--hand", TRIDENT, "--out", str(tmp_path / "g.xml"), rc=2)
    assert "the file's name says no format; give --format moveit|simox|dexgraspbench|acronym" in p.stderr
