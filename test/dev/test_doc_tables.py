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
