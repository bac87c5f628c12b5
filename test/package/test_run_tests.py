"""tools/run-tests' order of the rostest files: the longest first, and never two heavy
ones (more than a core busy each, as last measured) side by side."""
import importlib.machinery
import importlib.util
import os

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_tests():
    path = os.path.join(TOP, "tools", "run-tests")
    loader = importlib.machinery.SourceFileLoader("run_tests", path)
    spec = importlib.util.spec_from_loader("run_tests", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


KNOWN = {"gallery.test": {"wall": 150.0, "cpu": 280.0},     # 1.9 cores: heavy
         "render.test": {"wall": 50.0, "cpu": 80.0},        # 1.6 cores: heavy
         "faults.test": {"wall": 22.0, "cpu": 6.0},         # light
         "fk.test": {"wall": 12.0, "cpu": 5.0},             # light
         "old.test": {"wall": 30.0}}                        # no CPU figure: heavy


def test_the_longest_start_first_and_unknown_ones_before_them():
    order = run_tests().rostest_order(["/t/fk.test", "/t/new.test", "/t/gallery.test",
                                       "/t/faults.test"], KNOWN)
    assert order == ["/t/new.test", "/t/gallery.test", "/t/faults.test", "/t/fk.test"]


def test_a_heavy_one_waits_while_another_heavy_one_runs():
    module = run_tests()
    waiting = ["/t/render.test", "/t/old.test", "/t/faults.test", "/t/fk.test"]
    assert module.next_launch(waiting, ["gallery.test"], KNOWN) == "/t/faults.test"
    assert module.next_launch(waiting, ["fk.test"], KNOWN) == "/t/render.test"
    assert module.next_launch(waiting[:2], ["gallery.test"], KNOWN) is None
    assert module.next_launch(["/t/new.test"], ["gallery.test"], KNOWN) is None


def test_durations_of_the_older_format_are_wall_times(tmp_path, monkeypatch):
    module = run_tests()
    path = tmp_path / "durations.json"
    path.write_text('{"a.test": 12.5, "b.test": {"wall": 3.0, "cpu": 1.0}}')
    monkeypatch.setattr(module, "DURATIONS", str(path))
    assert module.known_durations() == {"a.test": {"wall": 12.5},
                                        "b.test": {"wall": 3.0, "cpu": 1.0}}
