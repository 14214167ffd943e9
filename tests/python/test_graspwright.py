"""The Python module as a robot program uses it (docs/python.md): the sample database queried with a
mesh, the grasp read with NumPy, a hand's forward kinematics, a grasp file with its hand and object,
and the errors of bad input with the library's FILE:LINE:COLUMN messages."""
import os
import numpy as np
import pytest

import graspwright

RESOURCES = os.environ["GW_RESOURCES"]
SHARED = os.environ.get("GW_SHARED_DATA", "")
SAMPLE = os.path.join(RESOURCES, "databases", "sample")
TRIDENT = os.path.join(RESOURCES, "hands", "trident", "trident.gwhand.xml")
MARKER = os.path.join(SHARED, "objects", "large_marker_ycb040", "textured.obj")
PEN = os.path.join(RESOURCES, "objects", "pen", "pen.gwobject.xml")


def test_the_sample_database_opens():
    db = graspwright.Database.open(SAMPLE)
    assert db.name == "trident-sample"
    assert db.hand == "trident"
    assert len(db) == 10
    assert db.descriptor == "shape-distributions"


def test_a_query_with_a_mesh_gives_the_nearest_entries_and_their_grasps():
    db = graspwright.Database.open(SAMPLE)
    hits = db.query(MARKER if os.path.exists(MARKER) else PEN, k=3)
    assert len(hits) == 3
    assert [h.distance for h in hits] == sorted(h.distance for h in hits)
    assert hits[0].name == "pen"
    assert sum(hits[0].components.values()) == pytest.approx(hits[0].distance, rel=1e-9)
    assert set(hits[0].components) >= {"size", "surface"}
    g = hits[0].grasp
    assert g.hand == "trident"
    assert isinstance(g.wrist, np.ndarray) and g.wrist.shape == (4, 4)
    np.testing.assert_allclose(g.wrist[:3, :3] @ g.wrist[:3, :3].T, np.eye(3), atol=1e-12)
    assert g.wrist[3].tolist() == [0.0, 0.0, 0.0, 1.0]
    assert set(g.joints) == {"knuckle", "finger_1_proximal_joint", "finger_1_distal_joint", "finger_2_proximal_joint",
                             "finger_2_distal_joint", "thumb_proximal_joint", "thumb_distal_joint"}
    assert [w.phase for w in g.path] == ["approach", "preshape", "close"]
    assert [c.finger for c in g.contacts] == ["finger_1", "finger_2", "thumb"]
    assert g.contacts[2].point.shape == (3,)
    assert g.contacts[2].force == 2.0
    assert g.validation is None  # the sample's grasps are templates, never validated


def test_only_entries_with_a_grasp_of_the_type_asked_for():
    db = graspwright.Database.open(SAMPLE)
    hits = db.query(PEN, k=10, type="whole-hand")
    assert hits and all(h.grasp.type == "whole-hand" for h in hits)


def test_forward_kinematics_of_a_hand():
    hand = graspwright.load_hand(TRIDENT)
    assert hand.name == "trident"
    assert hand.fingers == ["finger_1", "finger_2", "thumb"]
    open_tips = hand.fk()
    bent = hand.fk({"thumb_proximal_joint": 0.3})
    assert set(open_tips) == {"finger_1", "finger_2", "thumb"}
    np.testing.assert_allclose(open_tips["finger_1"], bent["finger_1"], atol=1e-15)
    assert np.linalg.norm(open_tips["thumb"] - bent["thumb"]) > 0.01
    with pytest.raises(KeyError, match="hand 'trident' has no actuated joint 'wrist'"):
        hand.fk({"wrist": 0.1})


def test_a_grasp_file_names_its_hand_and_object(tmp_path):
    # A grasp file of a database's grasp is what graspwright db query --out writes; here one by hand.
    path = tmp_path / "g.gwgrasp.xml"
    path.write_text('<?xml version="1.0"?>\n<grasp xmlns="http://graspwright.org/xml/1" version="3" hand="trident">\n'
                    f'  <hand href="{os.path.relpath(TRIDENT, tmp_path)}"/>\n'
                    '  <wrist xyz="0 0 0.2"/>\n  <joint name="knuckle" value="0.5"/>\n</grasp>\n')
    grasp, hand, obj = graspwright.load_grasp(str(path))
    assert grasp.joints == {"knuckle": 0.5}
    assert grasp.wrist[2, 3] == 0.2
    assert os.path.samefile(hand, TRIDENT)
    assert obj is None


def test_bad_input_raises_with_the_file_line_and_column(tmp_path):
    with pytest.raises(graspwright.LoadError, match="nope"):
        graspwright.Database.open(str(tmp_path / "nope"))
    bad = tmp_path / "bad.gwgrasp.xml"
    bad.write_text('<?xml version="1.0"?>\n<grasp xmlns="http://graspwright.org/xml/1" version="3">\n  <wrist xyz="0 0"/>\n</grasp>\n')
    with pytest.raises(graspwright.LoadError, match=r"bad\.gwgrasp\.xml:3:\d+: "):
        graspwright.load_grasp(str(bad))
    assert issubclass(graspwright.LoadError, OSError)
