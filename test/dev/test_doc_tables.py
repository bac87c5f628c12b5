"""The docs' generated tables are what the code gives (`make docs` writes them)."""
import os

import pytest

from raptor_viz.sim import emulator
from raptor_viz_dev import doc_tables


def test_every_generated_table_in_the_docs_is_what_the_code_gives():
    stale = []
    for path, text in doc_tables.generated().items():
        with open(path, encoding="utf-8") as stream:
            if stream.read() != text:
                stale.append(os.path.basename(path))
    assert not stale, "stale tables in %s: run `make docs`" % ", ".join(stale)


def test_every_drawn_picture_is_what_its_graph_gives():
    stale = []
    for path, data in doc_tables.drawn().items():
        with open(path, "rb") as stream:
            if stream.read() != data:
                stale.append(os.path.basename(path))
    assert not stale, "stale pictures %s: run `make docs`" % ", ".join(stale)


def test_a_changed_graph_changes_its_picture(tmp_path):
    top = tmp_path / "package"
    (top / "docs").mkdir(parents=True)
    with open(os.path.join(doc_tables.data_files.package_dir(), "docs", "architecture.dot"),
              encoding="utf-8") as stream:
        graph = stream.read()
    (top / "docs" / "architecture.dot").write_text(graph)
    before = doc_tables.drawn(str(top))
    (top / "docs" / "architecture.dot").write_text(graph.rstrip().rstrip("}") + " x -> y }\n")
    after = doc_tables.drawn(str(top))
    assert all(before[path] != after[path] for path in before)


def test_a_changed_fact_changes_its_table(monkeypatch):
    """The comparison above can fail: a jump of another size is a different table."""
    before = doc_tables.fault_kinds_table()
    monkeypatch.setitem(emulator.JUMP, "revolute", 0.25)
    after = doc_tables.fault_kinds_table()
    assert before != after and "0.25 rad" in after


def test_every_fault_kind_and_every_launch_argument_is_in_its_table():
    faults = doc_tables.fault_kinds_table()
    assert all("`%s@" % kind in faults for kind in emulator.KINDS)
    arguments = doc_tables.display_arguments_table()
    names = [name for name, _, _ in doc_tables.launch_arguments(os.path.join(
        doc_tables.data_files.package_dir(), "launch", "display.launch"))]
    assert "source" in names and "watched" not in names      # an internal: value=, no default
    assert all("| `%s` |" % name in arguments for name in names)


def test_only_the_text_between_the_markers_is_replaced():
    begin, end = doc_tables.begin_marker("t"), doc_tables.end_marker("t")
    text = "before\n%s\nold\n%s\nafter\n" % (begin, end)
    assert doc_tables.replace_between(text, begin, end, "new\n") == \
        "before\n%s\nnew\n%s\nafter\n" % (begin, end)
    with pytest.raises(ValueError, match="no .* pair"):
        doc_tables.replace_between("no markers", begin, end, "new\n")
    with pytest.raises(ValueError):
        doc_tables.replace_between(text + begin, begin, end, "new\n")


def test_a_changed_level_changes_the_severity_table(monkeypatch):
    """A flag moved to another level moves to that level's row."""
    from raptor_viz.link import health, severity
    before = doc_tables.severity_table()
    assert "`jump`" in before.splitlines()[3]                    # the WARN row
    monkeypatch.setitem(severity.FLAG_LEVELS, health.FLAG_JUMP, severity.ERROR)
    after = doc_tables.severity_table()
    assert "`jump`" not in after.splitlines()[3] and "`jump`" in after.splitlines()[2]


def test_every_flag_and_state_is_in_the_row_of_its_level():
    from raptor_viz.link import health, severity
    rows = {line.split(" | ")[0].lstrip("| "): line
            for line in doc_tables.severity_table().splitlines()[2:]}
    for flag, level in severity.FLAG_LEVELS.items():
        assert "`%s`" % health.FLAG_NAMES[flag] in rows[severity.LEVEL_NAMES[level]]
    for state, level in severity.LINK_LEVELS.items():
        assert "`link %s`" % health.LINK_NAMES[state] in rows[severity.LEVEL_NAMES[level]]


def test_a_data_file_s_value_and_the_comment_above_it_are_one_row():
    text = ("# the file's own comment\nsection:\n  # why: one\n  # and two\n"
            "  first_m: 0.10   # a line's end comment is not the reason\n"
            "  second_s: 2.0\n  nested:\n    # deeper\n    third: [1, 2]\n")
    assert doc_tables.data_file_entries(text) == [
        ("first_m", "0.10", "why: one and two"), ("second_s", "2.0", ""),
        ("third", "[1, 2]", "deeper")]


def test_the_clearance_table_has_every_threshold_clearance_yaml_has():
    from raptor_viz.model import data_files
    values = data_files.load_yaml("clearance.yaml")["clearance"]
    table = doc_tables.data_file_table("config/raptor/clearance.yaml")
    for key, value in values.items():
        assert "| `%s` | " % key in table, key
        row = [line for line in table.splitlines() if line.startswith("| `%s` |" % key)][0]
        assert float(row.split(" | ")[1]) == value


def test_an_indented_end_marker_keeps_its_indentation():
    begin, end = doc_tables.begin_marker("t"), doc_tables.end_marker("t")
    text = "<launch>\n  %s\n  old\n  %s\n</launch>\n" % (begin, end)
    assert doc_tables.replace_between(text, begin, end, "  new\n") == \
        "<launch>\n  %s\n  new\n  %s\n</launch>\n" % (begin, end)


def test_the_launch_check_passes_every_checked_argument_and_refuses_an_unknown_one(tmp_path):
    launch = tmp_path / "x.launch"
    launch.write_text('<launch><arg name="source" default="emulator"/>'
                      '<arg name="name_map" default="{}"/>'
                      '<arg name="mesh_dir" default="package://raptor_viz/meshes/visual"/>'
                      '<arg name="mesh_url" value="$(arg mesh_dir)"/></launch>')
    block = doc_tables.launch_check("x.launch", str(launch))
    assert "raptor_check_launch x.launch" in block
    assert "'source=$(arg source)'" in block and "'mesh_dir=$(arg mesh_url)'" in block
    assert "name_map" not in block                    # UNCHECKED: its user checks it
    launch.write_text('<launch><arg name="colour" default="red"/></launch>')
    with pytest.raises(ValueError, match="argument colour has no check"):
        doc_tables.launch_check("x.launch", str(launch))
