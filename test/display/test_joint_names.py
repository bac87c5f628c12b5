"""Joint names of incoming joint states: ~name_map renames them, unknown ones are warned
about once per name, with a hint (display.joint_names)."""
import pytest

from raptor_viz.display import joint_names
from raptor_viz.model import joints

KNOWN = joints.load().names
THESIS = "/thesis_publisher"


def test_names_the_urdf_has_pass_unchanged_and_unwarned():
    names = joint_names.JointNames(KNOWN)
    mapped, warnings = names.check(KNOWN, "/raptor_serial_node")
    assert mapped == tuple(KNOWN) and warnings == [] and names.summary() == ""


def test_an_unknown_name_is_warned_about_once_not_per_message():
    names = joint_names.JointNames(KNOWN)
    sent = ["joint0", "joint1", "elbow_pivot"]
    mapped, warnings = names.check(sent, THESIS)
    assert mapped == tuple(sent)
    assert warnings == [
        "joint state from /thesis_publisher names joint0, which is not in the URDF: ignored "
        "(map it with ~name_map, e.g. {joint0: shoulder_azimuth})",
        "joint state from /thesis_publisher names joint1, which is not in the URDF: ignored "
        "(map it with ~name_map, e.g. {joint1: shoulder_elevation})"]
    for _ in range(100):
        assert names.check(sent, THESIS)[1] == []
    assert names.check(["joint0"], "/another")[1] == []               # once per name
    (late,) = names.check(["joint2"], "/another")[1]
    assert "from /another names joint2" in late
    assert names.summary() == ("joint0 (from /thesis_publisher), joint1 (from "
                               "/thesis_publisher), joint2 (from /another)")


def test_the_map_renames_before_anything_else_looks():
    names = joint_names.JointNames(KNOWN, {"joint0": "shoulder_azimuth", "joint2": "elbow_pivot"})
    mapped, warnings = names.check(["joint0", "joint2", "joint4"], THESIS)
    assert mapped == ("shoulder_azimuth", "elbow_pivot", "joint4")
    (warning,) = warnings
    assert "names joint4" in warning and "{joint4: wrist_yaw}" in warning


def test_the_hint_guesses_a_misspelling_and_otherwise_names_a_real_joint():
    assert joint_names.suggestion("elbow_pivit", KNOWN) == "elbow_pivot"
    assert joint_names.suggestion("joint99", KNOWN) in KNOWN
    assert joint_names.suggestion("xyz", KNOWN) in KNOWN
    names = joint_names.JointNames(KNOWN, what="the joint registry")
    assert "not in the joint registry" in names.check(["joint0"], THESIS)[1][0]


def test_a_map_to_a_name_that_does_not_exist_is_refused():
    assert joint_names.parse_name_map(None, KNOWN) == {}
    assert joint_names.parse_name_map({}, KNOWN) == {}
    assert joint_names.parse_name_map({"joint0": "shoulder_azimuth"}, KNOWN) == {
        "joint0": "shoulder_azimuth"}
    with pytest.raises(ValueError, match="shoulder_azimut"):
        joint_names.parse_name_map({"joint0": "shoulder_azimut"}, KNOWN)
    with pytest.raises(ValueError, match="dict"):
        joint_names.parse_name_map(["joint0", "shoulder_azimuth"], KNOWN)


def test_many_different_name_lists_do_not_grow_the_cache_without_bound():
    names = joint_names.JointNames(KNOWN)
    for i in range(3000):
        names.map(["elbow_pivot", "n%d" % i])
    assert len(names._cache) <= 1000


def test_a_flood_of_unknown_names_is_bounded_in_warnings_hints_and_summary(monkeypatch):
    """20,000 made-up names (issue 20: 64 s of warnings and a 1.28 MB status): at most
    MAX_LISTED warnings with a hint and one 'more' line, a short summary that counts."""
    hints = []
    real = joint_names.suggestion
    monkeypatch.setattr(joint_names, "suggestion",
                        lambda name, known: hints.append(name) or real(name, known))
    names = joint_names.JointNames(KNOWN)
    flood = ["made_up_%05d_%s" % (i, "x" * 200) for i in range(20000)]
    mapped, warnings = names.check(flood + ["elbow_pivot"], "/fuzzer")
    assert len(mapped) == 20001
    assert len(warnings) == joint_names.MAX_LISTED + 1
    assert len(hints) == joint_names.MAX_LISTED
    assert all(len(w) < 400 for w in warnings)
    assert "no longer listed" in warnings[-1]
    _, again = names.check(["made_up_twice", "other"], "/fuzzer")
    assert again == []
    summary = names.summary()
    assert len(summary) < 3000
    assert summary.endswith("and %d more from /fuzzer" % (20000 + 2 - joint_names.MAX_LISTED))
