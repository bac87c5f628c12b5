"""tools/run-tests' order of the rostest files: the longest first, side by side while
the cores they kept busy when last measured fit the CPU budget."""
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


def test_a_file_waits_while_its_load_does_not_fit_beside_the_running_ones():
    module = run_tests()
    waiting = ["/t/render.test", "/t/old.test", "/t/faults.test", "/t/fk.test"]
    # gallery 1.87 cores: only a light one fits beside it in 2.5
    assert module.next_launch(waiting, ["gallery.test"], KNOWN, 2.5) == "/t/faults.test"
    assert module.next_launch(waiting, ["fk.test"], KNOWN, 2.5) == "/t/render.test"
    assert module.next_launch(waiting[:2], ["gallery.test"], KNOWN, 2.5) is None
    # gallery and faults (2.14 cores) leave room for fk (0.42) in 2.6, not in 2.5
    assert module.next_launch(["/t/fk.test"], ["gallery.test", "faults.test"], KNOWN,
                              2.6) == "/t/fk.test"
    assert module.next_launch(["/t/fk.test"], ["gallery.test", "faults.test"], KNOWN,
                              2.5) is None


def test_a_file_never_measured_runs_alone_and_any_file_runs_when_none_does():
    module = run_tests()
    assert module.next_launch(["/t/new.test"], ["fk.test"], KNOWN, 8.0) is None
    assert module.next_launch(["/t/old.test"], ["fk.test"], KNOWN, 8.0) is None
    assert module.next_launch(["/t/fk.test"], ["new.test"], KNOWN, 8.0) is None
    assert module.next_launch(["/t/new.test"], [], KNOWN, 0.1) == "/t/new.test"


def test_the_budget_is_the_machine_s_cores_less_what_others_keep_busy(monkeypatch):
    module = run_tests()
    monkeypatch.delenv("RAPTOR_ROSTEST_CORES", raising=False)
    monkeypatch.setattr(module.os, "cpu_count", lambda: 2)
    assert module.rostest_budget(0.0) == 2 * module.CORES_PER_CORE
    assert module.rostest_budget(0.5) == 2 * module.CORES_PER_CORE - 0.5
    assert module.rostest_budget(3.0) == 0.0           # one file at a time
    monkeypatch.setenv("RAPTOR_ROSTEST_CORES", "1.5")
    assert module.rostest_budget(2.0) == 1.5


def test_the_cores_others_keep_busy_are_measured_from_proc_stat(monkeypatch):
    module = run_tests()
    monkeypatch.setattr(module.os, "cpu_count", lambda: 2)
    samples = iter([(1000, 4000), (1300, 4400)])     # 300 of 400 jiffies busy
    busy = module.cores_busy(1.0, times=lambda: next(samples), sleep=lambda s: None)
    assert abs(busy - 1.5) < 1e-9
    assert module.cores_busy(1.0, times=lambda: None, sleep=lambda s: None) == 0.0
    busy_now = module.cpu_times()
    assert busy_now is None or 0 <= busy_now[0] <= busy_now[1]


def test_durations_of_the_older_format_are_wall_times(tmp_path, monkeypatch):
    module = with_figures(run_tests(), tmp_path, monkeypatch, None,
                          '{"a.test": 12.5, "b.test": {"wall": 3.0, "cpu": 1.0}}')
    assert module.known_durations() == {"a.test": {"wall": 12.5},
                                        "b.test": {"wall": 3.0, "cpu": 1.0}}


def with_figures(module, tmp_path, monkeypatch, committed, own=None):
    """module with its committed and its own figures files holding these JSON texts
    (own None: no file of its own)."""
    paths = {}
    for name, text in (("committed", committed), ("own", own)):
        paths[name] = tmp_path / ("%s.json" % name)
        if text is not None:
            paths[name].write_text(text)
    monkeypatch.setattr(module, "COMMITTED_DURATIONS", str(paths["committed"]))
    monkeypatch.setattr(module, "DURATIONS", str(paths["own"]))
    return module


def test_a_clean_clone_takes_the_committed_figures(tmp_path, monkeypatch):
    committed = '{"a.test": {"wall": 9.0, "cpu": 9.0}, "b.test": {"wall": 1.0}}'
    module = with_figures(run_tests(), tmp_path, monkeypatch, committed)
    assert module.known_durations()["b.test"] == {"wall": 1.0}
    module = with_figures(module, tmp_path, monkeypatch, committed,
                          '{"b.test": {"wall": 2.0, "cpu": 0.5}}')
    assert module.known_durations() == {"a.test": {"wall": 9.0, "cpu": 9.0},
                                        "b.test": {"wall": 2.0, "cpu": 0.5}}


def test_a_loaded_run_does_not_make_a_file_look_lighter(tmp_path, monkeypatch):
    """With both cores busy the gallery got 1.0 core, 1.4 when idle."""
    module = with_figures(run_tests(), tmp_path, monkeypatch,
                          '{"gallery.test": {"wall": 168.0, "cpu": 235.2}}',
                          '{"gallery.test": {"wall": 209.0, "cpu": 150.0}}')
    known = module.known_durations()
    assert known["gallery.test"]["wall"] == 209.0
    assert abs(module.load("gallery.test", known) - 1.4) < 1e-9   # not 150 / 209


def test_every_rostest_file_has_committed_figures():
    """A new .test without them would run alone in CI: measure it and copy
    build/rostest_durations.json to test/rostest_durations.json."""
    module = run_tests()
    committed = module.read_durations(module.COMMITTED_DURATIONS)
    names = {os.path.basename(p) for p in os.listdir(os.path.join(TOP, "test"))
             if p.endswith(".test")}
    assert names <= set(committed), sorted(names - set(committed))
    assert all("cpu" in committed[n] and committed[n]["wall"] > 0 for n in names)


def test_each_failed_case_is_named_with_the_lines_of_its_message(tmp_path):
    xml = tmp_path / "pytest.xml"
    xml.write_text(
        '<testsuites><testsuite tests="3" failures="1" errors="1">'
        '<testcase classname="test.a" name="test_ok"/>'
        '<testcase classname="test.a" name="test_bad"><failure message="assert 2.68 &lt;= 2.0'
        '&#10;more">trace</failure></testcase>'
        '<testcase classname="test.b" name="test_err"><error>boom&#10;trace</error>'
        '</testcase></testsuite></testsuites>')
    rosunit = tmp_path / "rosunit.xml"      # rosunit: the message, then its traceback
    rosunit.write_text(
        '<testsuite><testcase classname="__main__.G" name="test_texts">'
        '<failure type="AssertionError">1 problems:&#10;spike: 0 pixels&#10;'
        '  File "/usr/lib/python3.11/unittest/case.py", line 57&#10;    yield'
        '</failure></testcase></testsuite>')
    broken = tmp_path / "broken.xml"
    broken.write_text("<testsuite")
    cases = run_tests().failed_cases([str(xml), str(broken), str(rosunit)])
    assert cases[:2] == [("test.a::test_bad", "assert 2.68 <= 2.0 / more"),
                         ("test.b::test_err", "boom")]
    assert cases[2][0] == str(broken)
    assert cases[3] == ("__main__.G::test_texts", "1 problems: / spike: 0 pixels")
    assert len(cases) == 4
