"""docs/performance.md has every benchmark part's results: its generated block (bench/
report.py between the bench:begin and bench:end markers) has the section of each part
make bench runs, and every part has a section to go in (issue 21: the doc's tables were
from before half of the parts existed, and nothing said so)."""
import importlib
import os
import re
import sys

import pytest

from conftest import PACKAGE_DIR

DOC = os.path.join(PACKAGE_DIR, "docs", "performance.md")
#: Parts shown elsewhere than in a section of their own, and where.
ELSEWHERE = {"baseline": "a line above the targets", "node_variants": "node_cpu's section",
             "trust": "the trust block (bench:trust:begin)"}


@pytest.fixture
def bench(monkeypatch):
    """bench/report.py and bench/run_all.py, imported from bench/ for this test only:
    bench/ (a development tool, not a package) is on sys.path and its modules (report,
    run_all, common ...) in sys.modules only while the test runs."""
    before = set(sys.modules)
    monkeypatch.syspath_prepend(os.path.join(PACKAGE_DIR, "bench"))
    yield importlib.import_module("report"), importlib.import_module("run_all")
    for name in set(sys.modules) - before:
        del sys.modules[name]


def block(text, begin, end):
    start, stop = text.index(begin), text.index(end)
    assert start < stop, "%s after %s" % (begin, end)
    return text[start + len(begin):stop]


def test_every_part_make_bench_runs_has_a_section_in_the_report(bench):
    report, run_all = bench
    sectioned = {part for part, _, _ in report.SECTIONS}
    lacking = [p for p in run_all.PARTS if p not in sectioned and p not in ELSEWHERE]
    assert not lacking, "bench/report.py SECTIONS has no section for %s" % lacking


def test_the_doc_shows_every_part_s_results_from_a_full_run(bench):
    report, _ = bench
    with open(DOC, encoding="utf-8") as stream:
        text = stream.read()
    generated = block(text, report.BEGIN, report.END)
    headings = set(re.findall(r"^### (.+)$", generated, re.M))
    missing = [part for part, heading, _ in report.SECTIONS if heading not in headings]
    assert not missing, ("docs/performance.md: no results of %s; run `make bench` (full) "
                         "and commit the doc" % ", ".join(missing))
    assert "(full mode)" in generated, "docs/performance.md is from make bench QUICK=1"
    assert ", quick)" not in generated, "a part kept from a run of make bench QUICK=1"
    assert "### Errors" not in generated, "a part failed in the run the doc shows"
    trust = block(text, report.TRUST_BEGIN, report.TRUST_END)
    assert "| " in trust, "docs/performance.md: the trust block has no table"


def test_the_console_s_update_is_shown_by_part_most_costly_first(bench):
    report, _ = bench
    lines = report.display_table({"console": {"self_report": {
        "tick_rate_hz": 24.4, "mean_tick_ms": 4.99, "plot_paint_rate_hz": 9.8,
        "tick_ms_by_part": {"messages": 0.4, "joint plots": 2.5, "camera": 0.01}}}})
    text = "\n".join(lines)
    assert "24.4 updates/s (target 25), 4.99 ms per update" in text
    assert "joint plots 2.50, messages 0.40, camera 0.01." in text
