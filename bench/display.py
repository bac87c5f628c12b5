"""Display frame rate: frames per second that rviz (and the operator console, which embeds
rviz) actually put on the screen while the arm moves, offscreen.

Set-up: a roscore and an Xvfb of our own, Mesa's software OpenGL (llvmpipe,
LIBGL_ALWAYS_SOFTWARE=1); the emulator at 100 frames/s feeds our display's pipeline
(bench/launch/ours.launch with the tool trace on, as display.launch runs it); rviz with
rviz/raptor.rviz (its Frame Rate target: 30), started by us.

Method: rviz draws through Ogre, which ends every frame of an OpenGL window with one
glXSwapBuffers call. bench/swapcount.c, compiled here and loaded with LD_PRELOAD, wraps
that call and logs its CLOCK_MONOTONIC time and drawable. The swaps of a drawable per
second of wall time are the frames per second that window showed. The drawables are
named by their size (xwininfo -tree): the 3D view is the largest; rviz/raptor.rviz also
has the Camera panel, a second Ogre window. rviz's own "fps" in its status bar counts
its update-timer ticks (VisualizationManager::onUpdate), not frames drawn, so it is not
used. To be sure the frames show a moving arm, the 3D view is grabbed a few times (Qt,
as tools/screenshot does) and the distinct pictures counted.
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

import common
from raptor_viz_dev import offscreen

SHIM_SOURCE = os.path.join(common.BENCH, "swapcount.c")
CONSOLE = os.path.join(common.TOP, "scripts", "raptor_console")
GRABS = 8


def build_shim():
    library = common.out_path("libswapcount.so")
    if (not os.path.exists(library)
            or os.path.getmtime(library) < os.path.getmtime(SHIM_SOURCE)):
        subprocess.run(["gcc", "-O2", "-shared", "-fPIC", "-o", library, SHIM_SOURCE, "-ldl"],
                       check=True)
    return library


def read_swaps(path):
    swaps = {}
    if not os.path.exists(path):
        return swaps
    with open(path) as stream:
        for line in stream:
            parts = line.split()
            if len(parts) >= 2:
                swaps.setdefault(parts[1], []).append(float(parts[0]))
    return swaps


def window_sizes(env):
    """X window id -> (width, height), from xwininfo -root -tree."""
    text = subprocess.run(["xwininfo", "-root", "-tree"], env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL, text=True).stdout
    sizes = {}
    for match in re.finditer(r"^\s*(0x[0-9a-f]+) .*?\s(\d+)x(\d+)\+-?\d+\+-?\d+\s", text, re.M):
        sizes[hex(int(match.group(1), 16))] = (int(match.group(2)), int(match.group(3)))
    return sizes


def frame_stats(times, t0, t1):
    inside = np.array([t for t in times if t0 <= t < t1])
    if inside.size < 2:
        return {"fps": 0.0, "frames": int(inside.size)}
    intervals = np.diff(inside) * 1000.0
    return {"fps": inside.size / (t1 - t0), "frames": int(inside.size),
            "interval_p50_ms": float(np.percentile(intervals, 50)),
            "interval_p99_ms": float(np.percentile(intervals, 99)),
            "interval_max_ms": float(intervals.max()),
            "frames_over_50ms": int((intervals > 50.0).sum())}


GRAB_SCRIPT = r"""
import hashlib, sys, time
from python_qt_binding.QtWidgets import QApplication
app = QApplication(sys.argv[:1])
x, y, w, h, count = (int(v) for v in sys.argv[1:6])
digests = set()
for _ in range(count):
    image = app.primaryScreen().grabWindow(0, x, y, w, h).toImage()
    pointer = image.constBits(); pointer.setsize(image.byteCount())
    digests.add(hashlib.sha1(bytes(pointer)).hexdigest())
    time.sleep(0.25)
print(len(digests))
"""


def distinct_pictures(env, window_id):
    """How many different pictures GRABS grabs of the window's screen area, 0.25 s apart."""
    info = subprocess.run(["xwininfo", "-id", window_id], env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL, text=True).stdout
    values = {key: int(re.search(r"%s:\s+(-?\d+)" % key, info).group(1))
              for key in ("Absolute upper-left X", "Absolute upper-left Y", "Width",
                          "Height")}
    completed = subprocess.run(
        [sys.executable, "-c", GRAB_SCRIPT] + [str(values[k]) for k in (
            "Absolute upper-left X", "Absolute upper-left Y", "Width", "Height")]
        + [str(GRABS)], env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
        text=True, timeout=60)
    return int(completed.stdout.strip() or 0)


def measure_window(name, command, env, seconds, settle_s, ready=None, context=None):
    """Starts a GUI program with the swap counter, measures its frames over `seconds`."""
    swap_log = common.out_path("%s_swaps.log" % name)
    common.remove(swap_log)
    env = dict(env, LD_PRELOAD=build_shim(), RAPTOR_SWAP_LOG=swap_log)
    process = common.start(command, env, log_name=name)
    result = {"command": " ".join(os.path.relpath(c, common.TOP) if c.startswith(common.TOP)
                                  else c for c in command)}
    with common.running(process, signal.SIGTERM):
        deadline = time.monotonic() + 90.0
        while sum(len(v) for v in read_swaps(swap_log).values()) < 10 or (
                ready is not None and not ready()):
            if process.poll() is not None:
                raise RuntimeError("%s stopped (exit %s); see build/bench/logs/%s.log"
                                   % (name, process.returncode, name))
            if time.monotonic() > deadline:
                raise RuntimeError("%s drew nothing within 90 s" % name)
            time.sleep(0.2)
        time.sleep(settle_s)
        pids = dict(context() if context else {})
        pids[name] = process.pid
        window = common.CpuWindow(pids)
        window.start()
        t0 = time.monotonic()
        time.sleep(seconds)
        t1 = time.monotonic()
        result["cpu"] = window.stop()
        sizes = window_sizes(env)
        swaps = read_swaps(swap_log)
        drawables = []
        for drawable, times in swaps.items():
            stats = frame_stats(times, t0, t1)
            stats["drawable"] = drawable
            stats["size"] = list(sizes.get(hex(int(drawable, 16)), (0, 0)))
            drawables.append(stats)
        drawables.sort(key=lambda d: -d["size"][0] * d["size"][1])
        result["drawables"] = drawables
        result["window_s"] = t1 - t0
        if drawables:
            main = drawables[0]
            result["view"] = main
            result["fps"] = main["fps"]
            result["distinct_pictures"] = distinct_pictures(env, main["drawable"])
            result["grabs"] = GRABS
    return result


def run(seconds=10.0, settle_s=3.0, console=True):
    for tool, package in (("xwininfo", "x11-utils"), ("gcc", "gcc")):
        if shutil.which(tool) is None:
            raise RuntimeError("%s not found: apt-get install %s" % (tool, package))
    started = time.monotonic()
    results = {"rviz_frame_rate_target": rviz_target()}
    commands = common.out_path("display_commands.jsonl")
    common.remove(commands)   # the emulator refuses to overwrite an existing log
    link = "/tmp/raptor_bench_%d_display" % os.getpid()
    with common.Master("display") as master, offscreen.Xvfb() as screen:
        env = screen.env(master.env())
        results["screen"] = screen.size
        launch = common.roslaunch(
            master, os.path.join(common.LAUNCH, "ours.launch"),
            {"rate": 100, "duration": 3600, "commands": commands, "link": link,
             "tracer": "true"}, log_name="display_launch", env=env)
        with common.running(launch):
            master.wait_for_node("/raptor_state_publisher")
            master.wait_for_node("/raptor_serial_node")

            def context():
                """The pipeline's own processes, so that only foreign ones count as load."""
                pids = {"xvfb": screen.process.pid}
                for parent in (launch.pid, master.process.pid):
                    for pid in common.descendants(parent):
                        pids["pipeline_%d" % pid] = pid
                return pids

            results["rviz"] = measure_window(
                "display_rviz", ["rviz", "-d", os.path.join(common.TOP, "rviz", "raptor.rviz")],
                env, seconds, settle_s, context=context)
            common.log("display: rviz %.1f fps (3D view %sx%s), %d distinct pictures in %d "
                       "grabs" % (results["rviz"].get("fps", 0), *results["rviz"]["view"]["size"],
                                  results["rviz"].get("distinct_pictures", 0), GRABS))
            if not console:
                results["console"] = {"skipped": "not run (--quick)"}
            elif not os.path.exists(CONSOLE):
                results["console"] = {"skipped": "scripts/raptor_console does not exist"}
            else:
                results["console"] = measure_console(env, seconds, settle_s, context)
    results["run_s"] = time.monotonic() - started
    return results


def measure_console(env, seconds, settle_s, context=None):
    report = common.out_path("display_console_report.json")
    common.remove(report)
    width, height = (int(v) for v in offscreen.Xvfb().size.split("x")[:2])
    command = [sys.executable, CONSOLE, "--self-report", report,
               "--geometry", "%dx%d+0+0" % (width, height)]
    try:
        result = measure_window("display_console", command, env, seconds, settle_s,
                                ready=lambda: os.path.exists(report), context=context)
    except RuntimeError as error:
        return {"error": str(error)}
    time.sleep(1.2)   # the next self-report
    with open(report) as stream:
        shown = json.load(stream)
    result["self_report"] = {key: shown.get(key) for key in (
        "tick_rate_hz", "mean_tick_ms", "tick_ms_by_part", "plot_paint_rate_hz",
        "joint_rate", "rviz")}
    common.log("display: console's rviz %.1f fps, plots repainted %.1f /s (self-report)"
               % (result.get("fps", 0), shown.get("plot_paint_rate_hz") or 0))
    return result


def rviz_target():
    with open(os.path.join(common.TOP, "rviz", "raptor.rviz")) as stream:
        match = re.search(r"Frame Rate:\s*(\d+)", stream.read())
    return int(match.group(1)) if match else None


if __name__ == "__main__":
    print(json.dumps(run(6.0, 2.0), indent=1))
