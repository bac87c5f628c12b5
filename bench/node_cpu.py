"""CPU and memory of raptor_serial_node while the emulator feeds it.

Our display (bench/launch/ours.launch: display.launch's live pipeline without rviz, as
in the latency benchmark but without the probe) runs on a roscore of its own. The node's
PID is its roslaunch child whose command line runs raptor_serial_node. Over a steady
window after start-up: CPU = (utime + stime) from /proc/PID/stat, all threads, divided
by the window's wall time (100 % = one core); RSS = VmRSS (and VmHWM, the peak) from
/proc/PID/status at the window's end. The other processes of the pipeline are read the
same way: the raptor_viz nodes among them (LIVE_PATH) add up to the live path's CPU
budget, what the topside computer spends on the arm before rviz draws anything.

With py-spy installed (build/venv/bin/py-spy), `profile=True` also records the node for
the window's length (py-spy record --format raw: collapsed stacks, with --idle off so
only samples on CPU count) and summarises where it spends its time.
"""
import collections
import os
import re
import shutil
import subprocess
import time

import common

SETTLE_S = 3.0
PROFILE_RATE = 250     # py-spy samples per second
#: key -> what its command line contains: roslaunch's __name:= for our nodes (the trailing
#: space tells raptor_preview from raptor_preview_state_publisher, and the tf publisher
#: from the preview's, which runs the same script).
PROCESSES = {"raptor_serial_node": "__name:=raptor_serial_node ",
             "rosmaster": "rosmaster",
             "raptor_state_publisher": "__name:=raptor_state_publisher ",
             "raptor_emulator": "__name:=raptor_emulator ",
             "raptor_health_markers": "__name:=raptor_health_markers ",
             "raptor_clearance": "__name:=raptor_clearance ",
             "raptor_watch": "__name:=raptor_watch ",
             "raptor_tracer": "__name:=raptor_tracer "}
#: With preview:=true (the soak): the preview arm's nodes.
PREVIEW_PROCESSES = {"raptor_preview": "__name:=raptor_preview ",
                     "raptor_preview_state_publisher":
                         "__name:=raptor_preview_state_publisher "}
#: The live path: every raptor_viz node display.launch source:=serial starts when rviz
#: and the console are off (the emulator stands in for the arm, rosmaster is not ours).
#: Their sum is the CPU budget (docs/performance.md, target 25 % of one core).
LIVE_PATH = ("raptor_serial_node", "raptor_state_publisher", "raptor_clearance",
             "raptor_health_markers", "raptor_tracer", "raptor_watch")
#: What bench/launch/no_node.launch starts around a variant of the serial node.
VARIANT_PIPELINE = ("raptor_serial_node", "rosmaster", "raptor_state_publisher",
                    "raptor_emulator", "raptor_health_markers")


def py_spy():
    candidate = os.path.join(common.TOP, "build", "venv", "bin", "py-spy")
    return candidate if os.path.exists(candidate) else shutil.which("py-spy")


def measure(rate, seconds, profile=False, variant=None, with_commands=True, tracer=True):
    """variant: one of bench/serial_node_variants.py's, instead of the package's node;
    with_commands: the emulator sends a master command frame with each telemetry frame (its
    default), else telemetry only (--no-commands); tracer: raptor_tracer runs, as
    display.launch's default has it."""
    name = "cpu_%d%s%s" % (rate, "_" + variant if variant else "",
                           "" if with_commands else "_telemetry_only")
    commands = common.out_path(name + "_commands.jsonl")
    link = "/tmp/raptor_bench_%d_%s" % (os.getpid(), name)
    common.remove(commands)
    result = {"rate": rate, "variant": variant or "package",
              "with_commands": with_commands}
    with common.Master(name) as master:
        launch = common.roslaunch(
            master, os.path.join(common.LAUNCH, "no_node.launch" if variant else "ours.launch"),
            {"rate": rate, "duration": SETTLE_S + 2 * seconds + 20, "commands": commands,
             "link": link, "emulator_options": "" if with_commands else "--no-commands",
             "tracer": "true" if tracer else "false"},
            log_name=name + "_launch")
        with common.running(launch):
            node = None
            if variant:
                master.wait_for_param("/robot_description")
                node = common.start(
                    ["python3", os.path.join(common.BENCH, "serial_node_variants.py"),
                     "_port:=" + link, "_variant:=" + variant, "__name:=raptor_serial_node"],
                    master.env(), log_name=name + "_node")
            with common.running(node):
                result.update(measure_running(master, launch, node, rate, seconds, profile,
                                              name, tracer))
    common.log("cpu: serial node (%s) at %d frames/s: %.1f %% of one core, RSS %.1f MB%s"
               % (result["variant"], rate, result["cpu_percent"], result["rss_mb"],
                  "; the live path's raptor_viz nodes %.1f %%" % result["live_path_percent"]
                  if "live_path_percent" in result else ""))
    return result


def measure_running(master, launch, node, rate, seconds, profile, name, tracer=True):
    """CPU and memory over the window, once the pipeline has settled (and the profile)."""
    pids = {}
    for key, needle in PROCESSES.items():
        if (key == "raptor_tracer" and not tracer) or (
                node is not None and key not in VARIANT_PIPELINE):
            continue
        if key == "raptor_serial_node" and node is not None:
            pids[key] = node.pid
        else:
            parent = master.process.pid if key == "rosmaster" else launch.pid
            pids[key] = common.find_descendant(parent, needle)
    master.wait_for_node("/raptor_serial_node")
    time.sleep(SETTLE_S)
    window = common.CpuWindow(pids)
    window.start()
    time.sleep(seconds)
    result = {"processes": window.stop()}
    serial_node = result["processes"]["raptor_serial_node"]
    result.update(cpu_percent=serial_node["cpu_percent"], rss_mb=serial_node["rss_mb"],
                  peak_rss_mb=serial_node["peak_rss_mb"])
    if node is None:   # the package's node in the display's pipeline: the budget
        live = {key: result["processes"][key]["cpu_percent"] for key in LIVE_PATH
                if key in result["processes"]}
        result.update(live_path=live, live_path_percent=sum(live.values()))
    if profile and py_spy():
        result["profile"] = record_profile(pids["raptor_serial_node"], seconds, name)
    if profile and shutil.which("strace"):
        result["syscalls"] = syscall_counts(pids["raptor_serial_node"], 3.0, rate)
        result["master_requests"] = master_requests(pids["rosmaster"], 3.0, rate)
    return result


def syscall_counts(pid, seconds, rate):
    """strace -c -f of the node for `seconds`: system calls per frame, by name."""
    out = common.out_path("cpu_%d_strace.txt" % rate)
    tracer = subprocess.Popen(["strace", "-c", "-f", "-o", out, "-p", str(pid)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(seconds)
    tracer.terminate()
    tracer.wait(timeout=10)
    counts = {}
    with open(out) as stream:
        for line in stream:
            parts = line.split()
            if len(parts) >= 5 and parts[0][0].isdigit() and parts[-1] != "total":
                counts[parts[-1]] = int(parts[3])
    frames = rate * seconds
    return {"seconds": seconds, "per_frame": {k: v / frames for k, v in sorted(
        counts.items(), key=lambda item: -item[1])}}


def master_requests(pid, seconds, rate):
    """XML-RPC requests the ROS master receives, by method and by (caller, argument),
    traced with strace for `seconds`: per second and per frame."""
    out = common.out_path("cpu_%d_master_strace.txt" % rate)
    tracer = subprocess.Popen(["strace", "-f", "-s", "512", "-e", "trace=recvfrom,read",
                               "-o", out, "-p", str(pid)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(seconds)
    tracer.terminate()
    tracer.wait(timeout=10)
    calls = collections.Counter()
    pattern = re.compile(r"<methodName>(\w+)</methodName>.*?<value>([^<]*)</value>"
                         r"(?:</param><param><value>([^<]*)</value>)?")
    with open(out, errors="replace") as stream:
        for line in stream:
            for match in pattern.finditer(line.replace("\\r\\n", "")):
                calls["%s(%s, %s)" % match.groups("")] += 1
    return {"seconds": seconds, "per_second": {k: v / seconds for k, v in calls.most_common(8)},
            "per_frame": {k: v / (rate * seconds) for k, v in calls.most_common(8)}}


def record_profile(pid, seconds, name, top=25):
    """py-spy's collapsed stacks of the node: the functions with the most samples."""
    raw = common.out_path(name + "_pyspy.txt")
    common.remove(raw)
    command = [py_spy(), "record", "--pid", str(pid), "--duration", str(int(seconds)),
               "--rate", str(PROFILE_RATE), "--gil", "--format", "raw", "--output", raw]
    completed = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, timeout=seconds + 60)
    if completed.returncode != 0 or not os.path.exists(raw):
        return {"error": completed.stdout[-2000:]}
    summary = summarise_stacks(raw, top, PROFILE_RATE * int(seconds))
    summary.update(rate=PROFILE_RATE, seconds=int(seconds))
    return summary


def summarise_stacks(path, top=25, expected=None):
    """Self and inclusive shares per function from py-spy's raw (collapsed) stacks.

    With --gil, py-spy keeps only samples where a thread holds the GIL, i.e. runs Python
    code: a function's share of all samples taken (`expected`, rate x duration) is then
    the fraction of one core it keeps busy running Python. The roots tell the main
    thread (<module>) from rospy's publisher threads (Thread._bootstrap)."""
    inclusive, self_time = collections.Counter(), collections.Counter()
    roots = collections.Counter()
    total = 0
    with open(path) as stream:
        for line in stream:
            stack, _, count = line.rstrip("\n").rpartition(" ")
            if not stack:
                continue
            count = int(count)
            frames = stack.split(";")
            total += count
            roots[short(frames[0])] += count
            names = [short(frame) for frame in frames[1:]]
            if names:
                self_time[names[-1]] += count
            for unique in set(names):
                inclusive[unique] += count

    base = float(expected or total or 1)

    def shares(counter):
        return [{"function": key, "percent_of_core": 100.0 * value / base}
                for key, value in counter.most_common(top)]

    return {"samples_holding_gil": total, "samples_taken": expected,
            "python_percent_of_core": 100.0 * total / base,
            "file": os.path.relpath(path, common.TOP),
            "roots": shares(roots), "self": shares(self_time),
            "inclusive": shares(inclusive)}


def short(frame):
    """'read (serial/serialposix.py:565)' -> 'read (serial/serialposix.py)'."""
    function, _, where = frame.partition(" (")
    where = where.rstrip(")")
    path, _, _ = where.rpartition(":")
    path = path or where
    parts = path.split("/")
    return "%s (%s)" % (function, "/".join(parts[-2:]))


def run(rates, seconds, profile_rate=None):
    return [measure(rate, seconds, profile=(rate == profile_rate)) for rate in rates]


def compare_variants(rate, seconds, repeats,
                     variants=("package", "pyserial_read", "sync_publish", "batched_read")):
    """The package's node against bench/serial_node_variants.py's, each in the same
    pipeline (bench/launch/no_node.launch), alternating so that a slow spell of the
    machine falls on all of them: mean CPU per variant."""
    runs = []
    for _ in range(repeats):
        for variant in variants:
            result = measure(rate, seconds, variant=variant)
            node = result["processes"]["raptor_serial_node"]
            runs.append({"variant": result["variant"], "cpu_percent": node["cpu_percent"],
                         "user_percent": node["user_percent"],
                         "system_percent": node["system_percent"]})
    summary = {}
    for name in [r["variant"] for r in runs[:len(variants)]]:
        values = [r["cpu_percent"] for r in runs if r["variant"] == name]
        summary[name] = {"mean_cpu_percent": sum(values) / len(values), "runs": values}
    return {"rate": rate, "seconds": seconds, "repeats": repeats, "variants": summary,
            "runs": runs}


if __name__ == "__main__":
    import json
    import sys
    rates = [int(r) for r in sys.argv[1:]] or [500]
    print(json.dumps(run(rates, 5.0, profile_rate=rates[-1]), indent=1))
