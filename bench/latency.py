"""End-to-end latency: a frame's bytes written into the pty -> its JointState on /raptor,
and how old the pose on /tf is.

For each configuration and rate, on a roscore of its own:
  1. bench/tf_probe.py subscribes to /tf and the joint-state topics (tcp_nodelay);
  2. roslaunch starts bench/launch/<config>.launch: the emulator (logging every frame's
     write_time and host_time, just before and just after its bytes went into the pty),
     raptor_serial_node, and raptor_state_publisher (ours), robot_state_publisher in its
     place (ours_rsp, the live path before it), or robot_state_publisher behind
     joint_state_publisher at their default rates (thesis);
  3. when the emulator has finished, the probe writes what it received.
Matching: a JointState's seven values are one frame's values exactly (float32 as sent,
identity calibration, noise makes every frame distinct), so they name the emulator's
frame and its host_time; a tf message's stamp is the stamp of the JointState the tf
publisher made it from (its input: raptor/latest for ours, /joint_states for the
thesis's, /raptor for ours_rsp). Latency = the probe's receive time of the frame on
/raptor - its send time; a frame sent inside the window that never reaches /raptor is
lost. tf carries the newest frame at most serial.yaml's latest_rate_hz times a second
(ours) by design, so what is measured there is the pose the display can show: at every
millisecond of the window, how old the newest pose on tf is (its age), and how far it is
behind the newest frame on /raptor (tf behind /raptor).
The window: from 1 s after the first matched tf to the last frame sent.
"""
import json
import os
import time

import numpy as np

import common
from raptor_viz.link import settings as link_settings

CONFIGS = {
    # tf_publisher: the configuration's tf publisher (its CPU is reported with rosmaster's).
    "ours": {"launch": "ours.launch", "joint_topics": ["raptor", "raptor/latest"],
             "rsp_input": "raptor/latest",
             "tf_publisher": "raptor_state_publisher",
             "nodes": ["raptor_emulator", "raptor_serial_node", "raptor_state_publisher",
                       "raptor_health_markers", "raptor_clearance", "raptor_watch"],
             "title": "ours: serial node -> raptor/latest -> raptor_state_publisher"},
    "ours_rsp": {"launch": "ours.launch", "args": {"tf_publisher": "robot_state_publisher"},
                 "joint_topics": ["raptor"], "rsp_input": "raptor",
                 "tf_publisher": "robot_state_publisher",
                 "nodes": ["raptor_emulator", "raptor_serial_node", "robot_state_publisher",
                           "raptor_health_markers", "raptor_clearance", "raptor_watch"],
                 "title": "ours with robot_state_publisher (10000 Hz, ignore_timestamp) "
                          "as the tf publisher"},
    "thesis": {"launch": "thesis.launch", "joint_topics": ["raptor", "joint_states"],
               "rsp_input": "joint_states", "tf_publisher": "robot_state_publisher",
               "nodes": ["raptor_emulator", "raptor_serial_node", "robot_state_publisher",
                         "joint_state_publisher"],
               "title": "thesis: serial node -> joint_state_publisher (10 Hz) -> "
                        "robot_state_publisher (50 Hz)"},
}
WARMUP_S = 1.0
STARTUP_S = 3.0       # emulator time before the window: the chain starting up


def run_once(config, rate, seconds, tag=""):
    """Raw data of one run: the emulator's commands and what the probe received."""
    spec = CONFIGS[config]
    name = "latency_%s_%d%s" % (config, rate, tag)
    commands = common.out_path(name + "_commands.jsonl")
    probe_out = common.out_path(name + "_probe.json")
    link = "/tmp/raptor_bench_%d_%s" % (os.getpid(), name)
    common.remove(commands, probe_out, probe_out + ".ready")
    with common.Master(name) as master:
        probe_cmd = ["python3", os.path.join(common.BENCH, "tf_probe.py"), probe_out]
        for topic in spec["joint_topics"]:
            probe_cmd += ["--joint-topic", topic]
        probe = common.start(probe_cmd, master.env(), log_name=name + "_probe")
        with common.running(probe):
            common.wait_for_file(probe_out + ".ready", 30, probe)
            launch = common.roslaunch(
                master, os.path.join(common.LAUNCH, spec["launch"]),
                dict({"rate": rate, "duration": STARTUP_S + seconds, "commands": commands,
                      "link": link}, **spec.get("args", {})), log_name=name + "_launch")
            with common.running(launch):
                cpu = measure_cpu(master, launch, probe, spec, seconds)
                common.wait_for_file(commands, STARTUP_S + seconds + 60, launch)
                time.sleep(1.0)    # the last frames' tf
                common.stop(probe)
            common.wait_for_file(probe_out, 10)
    with open(commands) as stream:
        sent = [json.loads(line) for line in stream if line.strip()]
    with open(probe_out) as stream:
        received = json.load(stream)
    return sent, received, cpu


def measure_cpu(master, launch, probe, spec, seconds):
    """CPU of every process of the run over (most of) the window: the probe's own share
    is the benchmark's overhead on a 2-core machine."""
    pids = {name: common.find_descendant(launch.pid, name) for name in spec["nodes"]}
    pids["bench_tf_probe"] = probe.pid
    pids["rosmaster"] = common.find_descendant(master.process.pid, "rosmaster")
    time.sleep(STARTUP_S + WARMUP_S)
    window = common.CpuWindow(pids)
    window.start()
    time.sleep(max(1.0, seconds - WARMUP_S - 0.5))
    return window.stop()


def analyse(config, rate, sent, received):
    spec = CONFIGS[config]
    by_values = {}
    host_time = np.array([c["host_time"] for c in sent])
    for index, command in enumerate(sent):
        if command["sent"]:
            by_values.setdefault(tuple(command["positions"]), index)
    # stamp -> frame index, from the topic the tf publisher reads
    stamp_frame = {}
    for _, stamp, values in received["joints"][spec["rsp_input"]]:
        index = by_values.get(tuple(values))
        if index is not None:
            stamp_frame.setdefault(stamp, index)
    tf_arrival = {}             # frame index -> first tf arrival
    for arrival, stamp in received["tf"]:
        index = stamp_frame.get(stamp)
        if index is not None and index not in tf_arrival:
            tf_arrival[index] = arrival
    on_raptor = {}
    raptor_stamp = {}
    for arrival, stamp, values in received["joints"]["raptor"]:
        index = by_values.get(tuple(values))
        if index is not None and index not in on_raptor:
            on_raptor[index] = arrival
            raptor_stamp[index] = stamp * 1e-9
    if not tf_arrival:
        raise RuntimeError("%s at %d frames/s: no tf matched any frame" % (config, rate))
    start = min(tf_arrival.values()) + WARMUP_S
    window = [i for i, c in enumerate(sent) if c["sent"] and host_time[i] >= start]
    delivered = [i for i in window if i in on_raptor]
    on_tf = [i for i in window if i in tf_arrival]
    # The bytes went in between write_time and host_time. host_time is the send time
    # unless the node stamped the frame before it: then the emulator was preempted after
    # its write, and write_time (the earliest the bytes can have gone in) is used, which
    # if anything overstates the latency.
    write_time = np.array([c["write_time"] for c in sent])
    send_time = {i: (write_time[i] if raptor_stamp.get(i, host_time[i]) < host_time[i]
                     else host_time[i]) for i in window}
    latency = [on_raptor[i] - send_time[i] for i in delivered]
    raw_latency = [on_raptor[i] - host_time[i] for i in delivered]
    tf_latency = [tf_arrival[i] - send_time[i] for i in on_tf]
    ages, behind = shown_ages([(tf_arrival[i], send_time[i]) for i in on_tf],
                              [(on_raptor[i], send_time[i]) for i in delivered])
    serial_part = [raptor_stamp[i] - send_time[i] for i in delivered if i in raptor_stamp]
    span = float(host_time[window[-1]] - host_time[window[0]]) if window else 0.0
    result = {
        "config": config, "rate": rate, "window_s": span,
        "frames_sent": len(window),
        "frames_on_raptor": len(delivered),
        "frames_on_tf": len(on_tf),
        "lost": len(window) - len(delivered),
        "host_time_late": sum(1 for i in delivered if send_time[i] < host_time[i]),
        "poses_on_tf_per_s": len(on_tf) / span if span else 0.0,
    }
    samples = {"latency": latency, "latency_from_host_time": raw_latency,
               "tf_latency": tf_latency, "serial_node_part": serial_part,
               "age": ages, "behind": behind}
    return result, samples


def shown_ages(tf, raptor, step_s=0.001):
    """At every step_s from the first tf to the last arrival: the age of the newest pose
    on tf (now - its frame's send time), and how much older it is than the newest frame
    on /raptor. tf, raptor: [(arrival, send time)]; ages in s."""
    if not tf or not raptor:
        return [], []
    tf, raptor = sorted(tf), sorted(raptor)
    times = np.arange(tf[0][0], max(tf[-1][0], raptor[-1][0]), step_s)

    def newest_sent(pairs):
        arrivals = np.array([a for a, _ in pairs])
        sent = np.maximum.accumulate(np.array([s for _, s in pairs]))
        index = np.searchsorted(arrivals, times, side="right") - 1
        return np.where(index >= 0, sent[np.maximum(index, 0)], np.nan)

    on_tf, on_raptor = newest_sent(tf), newest_sent(raptor)
    keep = ~np.isnan(on_tf) & ~np.isnan(on_raptor)
    return (list(times[keep] - on_tf[keep]),
            list(np.maximum(0.0, on_raptor[keep] - on_tf[keep])))


COUNTS = ("frames_sent", "frames_on_raptor", "frames_on_tf", "lost",
          "host_time_late")


def pooled(config, rate, runs, tf_rate_hz):
    """One result from several runs: counts added, percentiles over all their frames."""
    result = {"config": config, "rate": rate, "title": CONFIGS[config]["title"],
              "tf_publisher": CONFIGS[config]["tf_publisher"],
              "repeats": len(runs), "window_s": sum(r["window_s"] for r, _ in runs)}
    for key in COUNTS:
        result[key] = sum(r[key] for r, _ in runs)
    result["lost_fraction"] = result["lost"] / float(max(1, result["frames_sent"]))
    result["tf_rate_hz"] = tf_rate_hz
    result["poses_on_tf_per_s"] = result["frames_on_tf"] / max(1e-9, result["window_s"])
    for key in ("latency", "latency_from_host_time", "tf_latency", "serial_node_part",
                "age", "behind"):
        result[key] = common.summary_ms([v for _, s in runs for v in s[key]])
    result["runs"] = [dict(r, latency=common.summary_ms(s["latency"])) for r, s in runs]
    return result


def run(rates, seconds, repeats=1, configs=("ours", "thesis")):
    # what the live path's tf publisher reads: raptor/latest at this rate (ours)
    tf_rate_hz = float(link_settings.load({"port": "/dev/null"})["latest_rate_hz"])
    results = []
    for config in configs:
        for rate in rates:
            runs = []
            for repeat in range(repeats):
                common.log("latency: %s at %d frames/s for %g s (run %d of %d)"
                           % (config, rate, seconds, repeat + 1, repeats))
                started = time.monotonic()
                sent, received, cpu = run_once(config, rate, seconds, "_%d" % repeat)
                result, samples = analyse(config, rate, sent, received)
                result["cpu"] = cpu
                result["run_s"] = time.monotonic() - started
                runs.append((result, samples))
            result = pooled(config, rate, runs, tf_rate_hz)
            lat = result["latency"]
            common.log("latency: %s %d/s: p50 %.2f p99 %.2f max %.2f ms, lost %d of %d"
                       % (config, rate, lat["p50_ms"], lat["p99_ms"], lat["max_ms"],
                          result["lost"], result["frames_sent"]))
            results.append(result)
    return results


def machine_baseline(rate=500, count=1000):
    """The machine's own wake-up latency: a pipe round trip to a second process (two
    wake-ups), paced like the frames; what any two-process pipeline pays at least."""
    import select
    ping_r, ping_w = os.pipe()
    pong_r, pong_w = os.pipe()
    child = os.fork()
    if child == 0:
        os.close(ping_w)
        os.close(pong_r)
        while True:
            data = os.read(ping_r, 8)
            if not data:
                os._exit(0)
            os.write(pong_w, data)
    os.close(ping_r)
    os.close(pong_w)
    trips = []
    try:
        for _ in range(count):
            t0 = time.perf_counter()
            os.write(ping_w, b"x")
            select.select([pong_r], [], [], 1.0)
            os.read(pong_r, 8)
            trips.append(time.perf_counter() - t0)
            time.sleep(1.0 / rate)
    finally:
        os.close(ping_w)
        os.waitpid(child, 0)
        os.close(pong_r)
    result = common.summary_ms(trips)
    result["rate"] = rate
    return result


if __name__ == "__main__":
    import sys
    print(json.dumps(machine_baseline(), indent=1))
    print(json.dumps(run([int(r) for r in sys.argv[1:]] or [100], 3.0), indent=1))
