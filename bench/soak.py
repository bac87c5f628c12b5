"""Soak: the live pipeline at 500 frames/s for minutes, memory sampled all along.

bench/launch/ours.launch (display.launch's live pipeline without rviz, fed by the
emulator over a pty; raptor_tracer on, as display.launch has it, and the preview arm's
nodes, preview:=true, idle: nobody clicks) on a roscore of its own. Every SAMPLE_S
seconds: VmRSS of each process of the pipeline (/proc/PID/status: every raptor_viz node
of bench/node_cpu.py's LIVE_PATH and PREVIEW_PROCESSES, the emulator, rosmaster) and
the serial node's CPU since the previous sample. Flat is the target: a leak shows as a
slope, fitted by least squares over the samples after the first minute (start-up
allocations excluded), in MB per hour.
"""
import os
import time

import numpy as np

import common
import node_cpu

SAMPLE_S = 10.0
SETTLE_S = 60.0


def run(rate=500, minutes=10.0):
    name = "soak_%d" % rate
    commands = common.out_path(name + "_commands.jsonl")
    link = "/tmp/raptor_bench_%d_%s" % (os.getpid(), name)
    common.remove(commands)
    seconds = minutes * 60.0
    samples = []
    processes = dict(node_cpu.PROCESSES, **node_cpu.PREVIEW_PROCESSES)
    with common.Master(name) as master:
        launch = common.roslaunch(
            master, os.path.join(common.LAUNCH, "ours.launch"),
            {"rate": rate, "duration": seconds + 30, "commands": commands, "link": link,
             "tracer": "true", "preview": "true"},
            log_name=name + "_launch")
        with common.running(launch):
            pids = {key: common.find_descendant(
                master.process.pid if key == "rosmaster" else launch.pid, needle)
                for key, needle in processes.items()}
            master.wait_for_node("/raptor_serial_node")
            t0 = time.monotonic()
            cpu0 = common.cpu_seconds(pids["raptor_serial_node"])
            previous = (t0, cpu0)
            while time.monotonic() - t0 < seconds:
                time.sleep(SAMPLE_S)
                now = time.monotonic()
                cpu = common.cpu_seconds(pids["raptor_serial_node"])
                sample = {"t_s": now - t0,
                          "serial_node_cpu_percent": 100.0 * (cpu - previous[1])
                          / (now - previous[0])}
                for key, pid in pids.items():
                    sample[key + "_rss_mb"] = common.status_kb(pid, "VmRSS") / 1024.0
                samples.append(sample)
                previous = (now, cpu)
    common.remove(commands)   # 60 MB at 500 frames/s for 10 minutes, not needed here
    result = {"rate": rate, "minutes": minutes, "sample_s": SAMPLE_S, "samples": samples,
              "processes": {}}
    steady = [s for s in samples if s["t_s"] >= SETTLE_S]
    for key in processes:
        values = [s[key + "_rss_mb"] for s in samples]
        entry = {"first_mb": values[0], "last_mb": values[-1], "max_mb": max(values)}
        if len(steady) >= 3:
            t = np.array([s["t_s"] for s in steady]) / 3600.0
            slope = np.polyfit(t, [s[key + "_rss_mb"] for s in steady], 1)[0]
            entry["slope_mb_per_hour"] = float(slope)
        result["processes"][key] = entry
    cpu = [s["serial_node_cpu_percent"] for s in steady]
    result["serial_node_cpu_percent"] = {"mean": float(np.mean(cpu)) if cpu else None,
                                         "max": float(np.max(cpu)) if cpu else None}
    node = result["processes"]["raptor_serial_node"]
    common.log("soak: serial node RSS %.1f -> %.1f MB (max %.1f, slope %s MB/h), CPU mean "
               "%.1f %% over %g min" % (node["first_mb"], node["last_mb"], node["max_mb"],
                                        "%.2f" % node["slope_mb_per_hour"]
                                        if "slope_mb_per_hour" in node else "-",
                                        result["serial_node_cpu_percent"]["mean"] or 0.0,
                                        minutes))
    return result


if __name__ == "__main__":
    import json
    print(json.dumps(run(500, 1.5), indent=1))
