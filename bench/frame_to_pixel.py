"""Frame to pixel: from a frame's bytes going into the serial line to the first picture
on the screen that shows its pose, through the whole live path (raptor_serial_node ->
/raptor/latest -> raptor_state_publisher -> /tf -> rviz), offscreen (Xvfb, Mesa's llvmpipe).

Set-up: a roscore and an Xvfb of our own; bench/launch/pipeline.launch (display.launch,
source serial, no rviz of its own) reading a pty that this benchmark writes frames into
at the frame rate, with the serial link's framing (link.protocol.encode_telemetry);
rviz with bench/frame_to_pixel.rviz (rviz/raptor.rviz's grid, arm, view and 30 frames/s
target, without the displays that change by themselves, so that a picture depends on
the pose alone).

Method: the frames' pose steps between two poses A and B every STEP_S seconds; the time
of the first frame of each step is taken just after its bytes went into the pty
(CLOCK_MONOTONIC). bench/swapcount.c, loaded into rviz with LD_PRELOAD and
RAPTOR_SWAP_HASH, reads back each frame of the 3D view before it is swapped onto the
screen and logs a digest of its pixels with the swap's CLOCK_MONOTONIC time. A step's
picture is the digest rviz shows at the end of the step (the pose has been there for
STEP_S); its frame-to-pixel time is the first swap after the step's bytes that shows
that digest. Steps whose end picture is not the same as the other steps of that pose
(a picture that did not settle) are counted, not used. The read-back costs time inside
rviz's frame and is reported: it makes the figure, if anything, larger.
"""
import json
import os
import signal
import statistics
import threading
import time
import tty

import common
import display
from raptor_viz.link import protocol
from raptor_viz.model import joints
from raptor_viz_dev import offscreen

STEP_S = 0.4
WARMUP_STEPS = 4
RVIZ_CONFIG = os.path.join(common.BENCH, "frame_to_pixel.rviz")
# Two poses inside the limits, each joint at these fractions of its range (the
# registry's): far enough apart that most of the arm moves on screen.
POSE_A_FRACTION = 0.40
POSE_B_FRACTION = 0.60


def frame_values(fraction):
    """The seven values of a frame, in the registry's (the frame's) order, rad and m:
    every joint at `fraction` of its range (one turn for a joint without limits)."""
    values = []
    for joint in joints.load().values():
        lower, upper = joint.motion_range
        values.append(lower + fraction * (upper - lower))
    return values


class FrameWriter(threading.Thread):
    """Writes frames into the pty at `rate`, stepping the pose every STEP_S; keeps the
    CLOCK_MONOTONIC time just after the first frame of each step went in."""

    def __init__(self, fd, rate, steps):
        super().__init__(daemon=True)
        self.fd, self.rate, self.steps = fd, rate, steps
        self.step_times = []           # (time, pose index)
        self.late = 0

    def run(self):
        poses = [frame_values(POSE_A_FRACTION), frame_values(POSE_B_FRACTION)]
        period = 1.0 / self.rate
        per_step = int(round(STEP_S * self.rate))
        start = time.monotonic() + 0.1
        sequence = 0
        for step in range(self.steps):
            pose = poses[step % 2]
            for k in range(per_step):
                due = start + sequence * period
                wait = due - time.monotonic()
                if wait > 0:
                    time.sleep(wait)
                elif wait < -period:
                    self.late += 1
                frame = protocol.encode_telemetry(sequence & 0xFFFFFFFF,
                                                  int(due * 1e6) & 0xFFFFFFFF, pose)
                os.write(self.fd, frame)
                if k == 0:
                    self.step_times.append((time.monotonic(), step % 2))
                sequence += 1


def read_hashed_swaps(path):
    """drawable -> [(time, digest, read-back ms)]."""
    swaps = {}
    with open(path) as stream:
        for line in stream:
            parts = line.split()
            if len(parts) == 4:
                swaps.setdefault(parts[1], []).append(
                    (float(parts[0]), parts[2], float(parts[3])))
    return swaps


def analyse(step_times, swaps):
    """Frame-to-pixel times (s) of the steps whose picture is identified, and counts."""
    ends = []
    for index, (t_step, pose) in enumerate(step_times):
        t_end = step_times[index + 1][0] if index + 1 < len(step_times) else None
        if t_end is None:
            break
        before_end = [digest for t, digest, _ in swaps if t_step < t < t_end]
        ends.append((t_step, t_end, pose, before_end[-1] if before_end else None))
    # a pose's picture: the end picture most of its steps agree on
    picture = {}
    for pose in (0, 1):
        digests = [d for _, _, p, d in ends[WARMUP_STEPS:] if p == pose and d]
        picture[pose] = max(set(digests), key=digests.count) if digests else None
    latencies, unsettled = [], 0
    for t_step, t_end, pose, end_digest in ends[WARMUP_STEPS:]:
        if end_digest is None or end_digest != picture[pose] or picture[0] == picture[1]:
            unsettled += 1
            continue
        first = next(t for t, digest, _ in swaps if t > t_step and digest == end_digest)
        latencies.append(first - t_step)
    return latencies, unsettled, len(ends) - WARMUP_STEPS


def run_rate(rate, steps, env, master, library):
    name = "frame_to_pixel_%d" % rate
    swap_log = common.out_path(name + "_swaps.log")
    common.remove(swap_log)
    link = "/tmp/raptor_bench_%d_%s" % (os.getpid(), name)
    master_fd, slave_fd = os.openpty()
    tty.setraw(slave_fd)
    common.remove(link)
    os.symlink(os.ttyname(slave_fd), link)
    try:
        launch = common.roslaunch(master, os.path.join(common.LAUNCH, "pipeline.launch"),
                                  {"link": link}, log_name=name + "_launch", env=env)
        with common.running(launch):
            master.wait_for_node("/raptor_state_publisher")
            master.wait_for_node("/raptor_serial_node")
            rviz_env = dict(env, LD_PRELOAD=library, RAPTOR_SWAP_LOG=swap_log,
                            RAPTOR_SWAP_HASH="1")
            rviz = common.start(["rviz", "-d", RVIZ_CONFIG], rviz_env, log_name=name + "_rviz")
            with common.running(rviz, signal.SIGTERM):
                writer = FrameWriter(master_fd, rate, steps)
                # rviz must be drawing before the steps start
                deadline = time.monotonic() + 90.0
                while not (os.path.exists(swap_log) and os.path.getsize(swap_log) > 2000):
                    if rviz.poll() is not None or time.monotonic() > deadline:
                        raise RuntimeError("rviz drew nothing; see build/bench/logs/%s_rviz.log"
                                           % name)
                    time.sleep(0.2)
                writer.start()
                writer.join()
                time.sleep(0.5)
                sizes = display.window_sizes(env)
    finally:
        os.close(master_fd)
        os.close(slave_fd)
        common.remove(link)
    by_drawable = read_hashed_swaps(swap_log)
    view = max(by_drawable, key=lambda d: (
        (lambda s: s[0] * s[1])(sizes.get(hex(int(d, 16)), (0, 0))), len(by_drawable[d])))
    swaps = by_drawable[view]
    latencies, unsettled, used_steps = analyse(writer.step_times, swaps)
    readback = [ms for _, _, ms in swaps]
    t0, t1 = writer.step_times[0][0], writer.step_times[-1][0]
    shown = [s for s in swaps if t0 <= s[0] < t1]
    result = {"rate": rate, "steps": used_steps, "steps_identified": len(latencies),
              "steps_unsettled": unsettled, "frames_written_late": writer.late,
              "frame_to_pixel": common.summary_ms(latencies),
              "rviz_fps": len(shown) / (t1 - t0) if t1 > t0 else 0.0,
              "view_size": list(sizes.get(hex(int(view, 16)), (0, 0))),
              "readback_ms_median": statistics.median(readback) if readback else None}
    common.log("frame_to_pixel: %d frames/s: p50 %s p99 %s ms over %d steps (%d unsettled), "
               "rviz %.1f fps, read-back %.2f ms"
               % (rate, _ms(result["frame_to_pixel"]["p50_ms"]),
                  _ms(result["frame_to_pixel"]["p99_ms"]), len(latencies), unsettled,
                  result["rviz_fps"], result["readback_ms_median"] or 0.0))
    return result


def _ms(value):
    return "%.1f" % value if value is not None else "-"


def run(rates=(100, 500), steps=60):
    started = time.monotonic()
    library = display.build_shim()
    results = {"step_s": STEP_S, "rates": []}
    with common.Master("frame_to_pixel") as master, offscreen.Xvfb() as screen:
        env = screen.env(master.env())
        results["screen"] = screen.size
        for rate in rates:
            results["rates"].append(run_rate(rate, steps, env, master, library))
    results["run_s"] = time.monotonic() - started
    return results


if __name__ == "__main__":
    print(json.dumps(run((100,), 20), indent=1))
