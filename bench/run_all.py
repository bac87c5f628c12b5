#!/usr/bin/env python3
"""make bench: every benchmark, one after the other, then the results and the doc.

  bash tools/with-ros python3 bench/run_all.py [--quick] [--only latency,decoder,...]

Writes build/bench/results.json (with the machine it ran on) and regenerates the tables
of docs/performance.md between its markers. --quick (make bench QUICK=1) runs shorter
windows and fewer rates, in under 2 minutes; the full run takes about 13 minutes.
--only runs some parts and keeps the others' results from the last results.json; the
doc's tables are written only when every part has a result (or an error) there.
Nothing here is a test: a missed target is reported, not failed on. The parts run
sequentially, each on a roscore (and Xvfb) of its own, since on 2 cores they would
disturb each other's timing.
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import time
import traceback

import common  # noqa: E402
import report  # noqa: E402

PARTS = ("baseline", "decoder", "fk", "latency", "line_rate", "node_cpu", "node_variants",
         "display", "frame_to_pixel", "soak", "trust", "ik", "clearance", "camera_overlay",
         "stops")

PLANS = {
    # part: (quick, full)
    "camera_overlay": ({"rates": [15, 30], "seconds": 5.0}, {"rates": [15, 30], "seconds": 20.0}),
    "clearance": ({"poses": 200, "reference_poses": 10}, {"poses": 3450, "reference_poses": 100}),
    "latency": ({"rates": [100, 500], "seconds": 3.0, "repeats": 1,
                 "configs": ["ours", "thesis"]},
                {"rates": [100, 500, 1000], "seconds": 15.0, "repeats": 2,
                 "configs": ["ours", "ours_rsp", "thesis"]}),
    "node_cpu": ({"rates": [500], "seconds": 4.0, "profile_rate": None},
                 {"rates": [100, 500, 1000], "seconds": 10.0, "profile_rate": 500}),
    "node_variants": ({"rate": 500, "seconds": 4.0, "repeats": 0},
                      {"rate": 500, "seconds": 10.0, "repeats": 3}),
    "decoder": ({"frames": 100000, "naive_frames": 10000},
                {"frames": 200000, "naive_frames": 20000}),
    "fk": ({"batch": 100000, "slow": 2000}, {"batch": 100000, "slow": 5000}),
    "display": ({"seconds": 4.0, "settle_s": 2.0, "console": True},
                {"seconds": 20.0, "settle_s": 3.0, "console": True}),
    "baseline": ({"rate": 500, "count": 500}, {"rate": 500, "count": 3000}),
    # the serial line's own rate at 1 Mbaud (docs/protocol.md: 1,818 frames/s)
    "line_rate": ({"rates": [1818], "seconds": 3.0, "repeats": 1, "configs": ["ours"]},
                  {"rates": [1818], "seconds": 15.0, "repeats": 2, "configs": ["ours"]}),
    "frame_to_pixel": ({"rates": [100, 500], "steps": 20},
                       {"rates": [100, 500], "steps": 80}),
    "soak": ({"rate": 500, "minutes": 1.0}, {"rate": 500, "minutes": 10.0}),
    # the trust harness: minutes of healthy arm per variant (issue 13: 10)
    "trust": ({"minutes": 0.5}, {"minutes": 10.0}),
    # inverse kinematics: random reachable targets, ours and PyKDL's (issue 11)
    "ik": ({"targets": 500}, {"targets": 5000}),
    # each part stopped and killed, at the 2 s promise (test/liveness.test, 2 minutes)
    "stops": ({}, {}),
}


def missing_parts(results):
    """The parts (but trust, which has a table of its own) neither run nor failed: the
    doc's tables are not written from an incomplete set (a failed part is shown there
    under "Errors")."""
    return [part for part in PARTS if part != "trust"
            and part not in results and part not in results.get("errors", {})]


def run_part(name, plan):
    if name == "clearance":
        import clearance
        return clearance.run(plan["poses"], plan["reference_poses"])
    if name == "latency":
        import latency
        return latency.run(plan["rates"], plan["seconds"], plan["repeats"], plan["configs"])
    if name == "line_rate":
        import latency
        return latency.run(plan["rates"], plan["seconds"], plan["repeats"], plan["configs"])
    if name == "frame_to_pixel":
        import frame_to_pixel
        return frame_to_pixel.run(plan["rates"], plan["steps"])
    if name == "soak":
        import soak
        return soak.run(plan["rate"], plan["minutes"])
    if name == "baseline":
        import latency
        return latency.machine_baseline(plan["rate"], plan["count"])
    if name == "node_cpu":
        import node_cpu
        return node_cpu.run(plan["rates"], plan["seconds"], plan["profile_rate"])
    if name == "node_variants":
        import node_cpu
        if not plan["repeats"]:
            return {"skipped": "not run (--quick)"}
        return node_cpu.compare_variants(plan["rate"], plan["seconds"], plan["repeats"])
    if name == "decoder":
        import decoder
        return decoder.run(plan["frames"], plan["naive_frames"])
    if name == "fk":
        import fk
        return fk.run(plan["batch"], plan["slow"])
    if name == "display":
        import display
        return display.run(plan["seconds"], plan["settle_s"], plan["console"])
    if name == "camera_overlay":
        import camera_overlay
        return camera_overlay.run(plan["rates"], plan["seconds"])
    if name == "ik":
        import ik
        return ik.run(plan["targets"])
    if name == "stops":
        import stops
        return stops.run()
    if name == "trust":
        import trust
        return trust.run(plan["minutes"])
    raise ValueError(name)


def output(command):
    try:
        return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def machine_info(quick, argv):
    model = ""
    with open("/proc/cpuinfo") as stream:
        for line in stream:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    with open("/proc/meminfo") as stream:
        memory_kb = int(stream.readline().split()[1])
    versions = {}
    for package in ("roscpp", "rospy", "robot_state_publisher", "joint_state_publisher",
                    "rviz", "tf2_ros", "raptor_viz"):
        versions[package] = output(["rosversion", package]) or "?"
    for package in ("python3-pykdl", "python3-numpy", "python3-serial", "libgl1-mesa-dri",
                    "xvfb"):
        versions[package] = output(["dpkg-query", "-W", "-f", "${Version}", package]) or "?"
    with open("/proc/loadavg") as stream:
        load = " ".join(stream.read().split()[:3])
    return {
        "cpu_model": model, "cores": os.cpu_count(),
        "memory_gib": round(memory_kb / 1024.0 / 1024.0, 1),
        "kernel": platform.release(),
        "virtualisation": output(["systemd-detect-virt"]),
        "python": platform.python_version(), "python_executable": sys.executable,
        "versions": versions,
        "env": {key: os.environ.get(key) for key in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE",
                                                      "OMP_NUM_THREADS")
                if os.environ.get(key) is not None},
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "command": ("make bench%s" % (" QUICK=1" if quick else "") if "--only" not in argv
                    else " ".join(["bench/run_all.py"] + argv)),
        "argv": " ".join(["bench/run_all.py"] + argv),
        "quick": quick, "loadavg_before": load,
        # a run on uncommitted changes says so: its figures are not the commit's
        "git_commit": output(["git", "-C", common.TOP, "rev-parse", "--short", "HEAD"]) + (
            " with uncommitted changes" if output(["git", "-C", common.TOP, "status",
                                                   "--porcelain", "--untracked-files=no"])
            else ""),
    }


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="short run (< 2 min)")
    parser.add_argument("--only", help="comma-separated parts: %s" % ",".join(PARTS))
    parser.add_argument("--no-doc", action="store_true", help="leave docs/performance.md")
    parser.add_argument("--report-only", action="store_true",
                        help="run nothing: regenerate the doc's tables from results.json")
    args = parser.parse_args(argv)
    results_path = common.out_path("results.json")
    if args.report_only:
        with open(results_path) as stream:
            results = json.load(stream)
        report.update_doc(report.render(results))
        if results.get("trust"):
            report.update_doc(report.render_trust(results), begin=report.TRUST_BEGIN,
                              end=report.TRUST_END)
        common.log("tables updated in docs/performance.md from %s"
                   % os.path.relpath(results_path, common.TOP))
        return 0
    parts = PARTS if not args.only else [p.strip() for p in args.only.split(",")]
    unknown = set(parts) - set(PARTS)
    if unknown:
        parser.error("unknown parts: %s" % ", ".join(sorted(unknown)))
    results = {}
    if args.only and os.path.exists(results_path):
        with open(results_path) as stream:
            results = json.load(stream)
    results.setdefault("errors", {})
    started = time.monotonic()
    machine = machine_info(args.quick, argv)
    for part in parts:
        plan = PLANS[part][0 if args.quick else 1]
        common.log("== %s %s" % (part, json.dumps(plan)))
        part_started = time.monotonic()
        try:
            results[part] = run_part(part, plan)
            results["errors"].pop(part, None)
            results.setdefault("part_runs", {})[part] = {
                "date": machine["date"], "git_commit": machine["git_commit"],
                "quick": args.quick}
        except Exception as error:   # one broken part must not lose the others
            traceback.print_exc()
            results["errors"][part] = "%s: %s" % (type(error).__name__, error)
        common.log("== %s done in %.0f s" % (part, time.monotonic() - part_started))
    machine["duration_s"] = time.monotonic() - started
    machine["parts"] = list(parts)
    results["machine"] = machine
    with open(results_path + ".tmp", "w") as stream:
        json.dump(results, stream, indent=1, sort_keys=True)
    os.replace(results_path + ".tmp", results_path)
    # Every run is kept too: on a shared VM the spread between runs is part of the result.
    history = common.out_path(os.path.join("history", "results-%s%s.json" % (
        machine["date"].replace(":", ""), "-quick" if args.quick else "")))
    os.makedirs(os.path.dirname(history), exist_ok=True)
    with open(history, "w") as stream:
        json.dump(results, stream, indent=1, sort_keys=True)
    common.log("results in %s (and %s)" % (os.path.relpath(results_path, common.TOP),
                                          os.path.relpath(history, common.TOP)))
    missing = missing_parts(results)
    if not args.no_doc and missing and set(parts) - {"trust"}:
        # A table of one part would replace the tables of all (a new checkout has no
        # results.json for --only to keep): the doc is left as it is.
        common.log("docs/performance.md left as it is: no results of %s in %s "
                   "(run them too, or make bench)" % (", ".join(missing),
                                                     os.path.relpath(results_path, common.TOP)))
    elif not args.no_doc:
        if set(parts) - {"trust"}:
            report.update_doc(report.render(results))
        if results.get("trust"):
            report.update_doc(report.render_trust(results), begin=report.TRUST_BEGIN,
                              end=report.TRUST_END)
        common.log("tables updated in docs/performance.md")
    print(report.render(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
