#!/usr/bin/env python3
"""Each part stopped and killed, at the operator's promise: test/liveness.test run with
named_within_s at check_liveness's PROMISE_S (2 s), on this machine alone.

  bash tools/with-ros python3 bench/stops.py

make test runs the same check with twice the promise, as it shares the machine with other
rostests (test/liveness.test says why); here the promise itself is the target. Returns,
per part and kind of stop (hung: SIGSTOP, dead: SIGKILL), the seconds until each watcher
named it (/diagnostics, the 3D view's markers, the console) and until the display was
back, the checks passed and failed, and the slowest naming.
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import common

WATCHERS = ("diagnostics", "markers", "console")


def summary(results):
    """{stops, slowest: (s, part, kind, watcher), each: {"part kind": {...}}} of
    check_liveness's results file."""
    each, slowest = {}, None
    for key, result in results.items():
        if key == "two sources" or not isinstance(result, dict):
            continue
        part, _, kind = key.rpartition(" ")
        named = {w: result.get(w) for w in WATCHERS}
        each[key] = {"named_s": named, "back_s": result.get("back_after_s")}
        for watcher, seconds in named.items():
            if seconds is not None and (slowest is None or seconds > slowest[0]):
                slowest = (round(seconds, 3), part, kind, watcher)
    return {"stops": len(each), "slowest": slowest, "each": each}


def run():
    common.log("liveness.test at the 2 s promise (about 2 minutes)")
    folder = tempfile.mkdtemp(prefix="bench_stops_")
    results_path = os.path.join(folder, "results.json")
    started = time.monotonic()
    completed = subprocess.run(
        ["rostest", "--results-base-dir", folder, "raptor_viz", "liveness.test",
         "named_within_s:=2.0", "results:=%s" % results_path],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=common.TOP)
    out = {"seconds": round(time.monotonic() - started, 1),
           "rostest_exit": completed.returncode, "promise_s": 2.0}
    for line in completed.stdout.splitlines():
        if line.startswith(" * TESTS:"):
            out["checks"] = int(line.split(":")[1])
        elif line.startswith(" * FAILURES:"):
            out["failed"] = int(line.split(":")[1].split()[0].replace("\x1b[0m", ""))
    try:
        with open(results_path, encoding="utf-8") as stream:
            out.update(summary(json.load(stream)))
    except (OSError, ValueError) as error:
        out["error"] = "no results from check_liveness: %s" % error
    return out


if __name__ == "__main__":
    json.dump(run(), sys.stdout, indent=1)
    print()
