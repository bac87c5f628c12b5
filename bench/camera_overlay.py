"""Camera overlay: rviz's Camera display ("background and overlay", rviz/raptor_camera.rviz)
under software rendering (Xvfb, Mesa's llvmpipe): the frame rate it draws at, and how old
the picture it shows is (capture to screen), with the camera at 15 and 30 frames/s.

Set-up: a roscore and an Xvfb of our own; robot_description (launch/description.launch)
and robot_state_publisher on raptor; a publisher (this file with --publish, a process of
its own) standing in for raptor_camera: 320 x 240 rgb8 pictures with camera_info under one
header, stamped when made (as raptor_camera stamps a frame when read), the optical frame
on /tf_static from config/camera/pilot_camera.yaml, the arm at rest on raptor at 10 Hz.

Method: bench/swapcount.c (LD_PRELOAD into rviz, RAPTOR_SWAP_HASH) logs each swap of each
GL window with a digest of its pixels and its CLOCK_MONOTONIC time. The pictures are
IMAGES distinct ones (a white square in a different place), shown first one by one for
HOLD_S each, so that each one's digest in the Camera panel is known; then sent in turn at
the rate for `seconds`, each send's CLOCK_MONOTONIC time logged. A swap of the Camera
panel whose digest is picture k's shows the last send of k before it: its age on screen
is the swap's time minus that send's. Reported: the panel's and the 3D view's frames per
second; "capture to screen", the age when a send is first on screen; "age shown", the
age of the picture at every swap (what the operator sees, p50 and p99); sends never
shown (rviz draws at its own rate: some are skipped).
"""
import argparse
import json
import os
import signal
import sys
import time

import common
import display
from raptor_viz_dev import offscreen

IMAGES = 12
HOLD_S = 0.6
WIDTH, HEIGHT = 320, 240
RVIZ = os.path.join(common.TOP, "rviz", "raptor_camera.rviz")
CALIBRATION = os.path.join(common.TOP, "config", "camera", "synthetic_camera_calibration.yaml")


# -- the stand-in camera (a process of its own: python3 camera_overlay.py --publish) ------

def picture(index):
    """Picture `index`: blue, with a white 24 px square at a place of its own."""
    import numpy as np
    pixels = np.zeros((HEIGHT, WIDTH, 3), np.uint8)
    pixels[:, :, 2] = 200
    x = 12 + (index % 6) * 48
    y = 40 if index < 6 else 170
    pixels[y:y + 24, x:x + 24] = 255
    return pixels.tobytes()


def publish(rate, seconds, log_path):
    import rospy
    import tf2_ros
    from geometry_msgs.msg import TransformStamped
    from sensor_msgs.msg import CameraInfo, Image, JointState

    from raptor_viz.camera import calibration, mount, projection
    from raptor_viz.model import joints, transforms

    rospy.init_node("bench_camera", disable_signals=True)
    calib = calibration.read(CALIBRATION)
    placed = mount.read("pilot_camera")
    optical = projection.optical_from_link(projection.pose_matrix(placed.xyz, placed.rpy))
    static = tf2_ros.StaticTransformBroadcaster()
    message = TransformStamped()
    message.header.stamp = rospy.Time.now()
    message.header.frame_id, message.child_frame_id = "base_link", "camera_optical_frame"
    t, r = message.transform.translation, message.transform.rotation
    t.x, t.y, t.z = optical[:3, 3]
    r.x, r.y, r.z, r.w = transforms.quaternion_from_matrix(optical[:3, :3])
    static.sendTransform(message)
    names = list(joints.load().names)
    pose = [0.77, -0.35, 0.3, -1.27, 0.54, 0.0, 0.0][:len(names)]
    images = rospy.Publisher("camera/image_raw", Image, queue_size=2)
    infos = rospy.Publisher("camera/camera_info", CameraInfo, queue_size=2)
    states = rospy.Publisher("raptor", JointState, queue_size=2)
    data = [picture(k) for k in range(IMAGES)]
    info = CameraInfo(width=calib.width, height=calib.height, K=calib.K, D=calib.D,
                      R=calib.R, P=calib.P, distortion_model=calib.distortion_model)

    def send(index):
        now = rospy.Time.now()
        image = Image(height=HEIGHT, width=WIDTH, encoding="rgb8", step=3 * WIDTH,
                      data=data[index])
        image.header.stamp, image.header.frame_id = now, "camera_optical_frame"
        info.header = image.header
        images.publish(image)
        infos.publish(info)
        return time.monotonic()

    def state():
        message = JointState(name=names, position=pose)
        message.header.stamp = rospy.Time.now()
        states.publish(message)

    with open(log_path, "w") as log:
        time.sleep(2.0)   # subscribers connect
        # Phase 1: each picture alone, HOLD_S long (sent at 10 Hz): its digest.
        for index in range(IMAGES):
            start = time.monotonic()
            log.write("hold %d %.6f\n" % (index, start))
            while time.monotonic() - start < HOLD_S:
                send(index)
                state()
                time.sleep(0.1)
        log.write("hold_end %.6f\n" % time.monotonic())
        # Phase 2: in turn at the rate.
        period = 1.0 / rate
        start = time.monotonic() + 0.2
        count = int(seconds * rate)
        for number in range(count):
            due = start + number * period
            wait = due - time.monotonic()
            if wait > 0:
                time.sleep(wait)
            sent = send(number % IMAGES)
            log.write("send %d %.6f\n" % (number % IMAGES, sent))
            if number % max(1, int(rate / 10)) == 0:
                state()
        log.write("end %.6f\n" % time.monotonic())
    return 0


# -- the measurement ----------------------------------------------------------------------

def read_hashed(path):
    """drawable -> [(time, digest)]."""
    swaps = {}
    with open(path) as stream:
        for line in stream:
            parts = line.split()
            if len(parts) == 4:
                swaps.setdefault(parts[1], []).append((float(parts[0]), parts[2]))
    return swaps


def read_sends(path):
    holds, sends, marks = [], [], {}
    with open(path) as stream:
        for line in stream:
            parts = line.split()
            if parts[0] == "hold":
                holds.append((int(parts[1]), float(parts[2])))
            elif parts[0] == "send":
                sends.append((int(parts[1]), float(parts[2])))
            else:
                marks[parts[0]] = float(parts[1])
    return holds, sends, marks


def analyse(swaps, holds, sends, marks):
    """The figures of one rate from the panel's swaps and the publisher's log."""
    table = {}
    ends = [t for _, t in holds[1:]] + [marks["hold_end"]]
    for (index, start), end in zip(holds, ends):
        during = [digest for t, digest in swaps if start + HOLD_S / 2 < t < end]
        if during:
            table.setdefault(during[-1], set()).add(index)
    ambiguous = [d for d, ids in table.items() if len(ids) > 1]
    known = {d: next(iter(ids)) for d, ids in table.items() if len(ids) == 1}
    t0, t1 = sends[0][1], marks["end"]
    shown_swaps = [(t, d) for t, d in swaps if t0 <= t < t1]
    ages, first_seen, unknown = [], {}, 0
    for t, digest in shown_swaps:
        index = known.get(digest)
        if index is None:
            unknown += 1
            continue
        before = [(n, s) for n, (k, s) in enumerate(sends) if k == index and s < t]
        if not before:
            unknown += 1
            continue
        number, sent = before[-1]
        ages.append(t - sent)
        first_seen.setdefault(number, t - sent)
    seconds = t1 - t0
    return {"pictures_identified": len(known), "pictures_ambiguous": len(ambiguous),
            "panel_fps": len(shown_swaps) / seconds if seconds > 0 else 0.0,
            "sends": len(sends), "sends_shown": len(first_seen),
            "swaps_unidentified": unknown,
            "capture_to_screen": common.summary_ms(list(first_seen.values())),
            "age_shown": common.summary_ms(ages)}


def run_rate(rate, seconds, env, library):
    name = "camera_overlay_%d" % rate
    swap_log = common.out_path(name + "_swaps.log")
    send_log = common.out_path(name + "_sends.log")
    common.remove(swap_log, send_log)
    rviz_env = dict(env, LD_PRELOAD=library, RAPTOR_SWAP_LOG=swap_log, RAPTOR_SWAP_HASH="1")
    rviz = common.start(["rviz", "-d", RVIZ], rviz_env, log_name=name + "_rviz")
    with common.running(rviz, signal.SIGTERM):
        deadline = time.monotonic() + 90.0
        while not (os.path.exists(swap_log) and os.path.getsize(swap_log) > 2000):
            if rviz.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("rviz drew nothing; see build/bench/logs/%s_rviz.log" % name)
            time.sleep(0.2)
        camera = common.start([sys.executable, os.path.abspath(__file__), "--publish",
                               "--rate", str(rate), "--seconds", str(seconds),
                               "--log", send_log], env, log_name=name + "_camera")
        camera.wait(timeout=seconds + IMAGES * HOLD_S + 60)
        sizes = display.window_sizes(env)
    swaps = read_hashed(swap_log)
    holds, sends, marks = read_sends(send_log)
    # The Camera panel: the drawable whose pictures change with the sends (the 3D view's
    # do not: the arm stands still).
    changing = {d: len({digest for _, digest in s}) for d, s in swaps.items()}
    panel = max(changing, key=changing.get)
    view = max((d for d in swaps if d != panel),
               key=lambda d: (lambda s: s[0] * s[1])(sizes.get(hex(int(d, 16)), (0, 0))),
               default=None)
    result = analyse(swaps[panel], holds, sends, marks)
    result.update(rate=rate, seconds=seconds,
                  panel_size=list(sizes.get(hex(int(panel, 16)), (0, 0))))
    if view is not None:
        t0, t1 = sends[0][1], marks["end"]
        result["view_fps"] = display.frame_stats([t for t, _ in swaps[view]], t0, t1)["fps"]
    common.log("camera_overlay: %d frames/s: panel %.1f fps, capture to screen p50 %s p99 %s "
               "ms, age shown p50 %s p99 %s ms, %d of %d sends shown"
               % (rate, result["panel_fps"], _ms(result["capture_to_screen"]["p50_ms"]),
                  _ms(result["capture_to_screen"]["p99_ms"]),
                  _ms(result["age_shown"]["p50_ms"]), _ms(result["age_shown"]["p99_ms"]),
                  result["sends_shown"], result["sends"]))
    return result


def _ms(value):
    return "%.1f" % value if value is not None else "-"


def console_compose(sizes=((320, 240), (1280, 720), (1920, 1080)), repeats=200):
    """The console panel's own cost per new picture: console/image.py's compose() of the
    arm (ten segments and the tip) over a colour picture at opacity 0.6, ms (median of
    repeats). The Qt scaling to the panel comes on top (not measured here)."""
    import numpy as np
    from raptor_viz.console import image
    out = {}
    for width, height in sizes:
        rng = np.random.default_rng(0)
        pixels = rng.integers(0, 255, (height, width, 3), dtype=np.uint8)
        ends = rng.uniform([0, 0], [width, height], (11, 2))
        drawing = image.ArmDrawing([(tuple(a), tuple(b)) for a, b in zip(ends, ends[1:])],
                                   tuple(ends[-1]), width, height)
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            image.compose(pixels, drawing, "overlay", 0.6)
            times.append(time.perf_counter() - start)
        out["%dx%d" % (width, height)] = 1000.0 * float(np.median(times))
    common.log("camera_overlay: console compose %s ms" % ", ".join(
        "%s %.2f" % item for item in out.items()))
    return out


def run(rates=(15, 30), seconds=10.0):
    started = time.monotonic()
    library = display.build_shim()
    results = {"width": WIDTH, "height": HEIGHT, "rates": [],
               "console_compose_ms": console_compose()}
    package = common.TOP
    with common.Master("camera_overlay") as master, offscreen.Xvfb() as screen:
        env = screen.env(master.env())
        results["screen"] = screen.size
        description = common.roslaunch(master, os.path.join(package, "launch",
                                                            "description.launch"), {},
                                       log_name="camera_overlay_description", env=env)
        with common.running(description):
            master.wait_for_param("/robot_description")
            publisher = common.start(["rosrun", "robot_state_publisher",
                                      "robot_state_publisher", "joint_states:=raptor"],
                                     env, log_name="camera_overlay_rsp")
            with common.running(publisher):
                for rate in rates:
                    results["rates"].append(run_rate(rate, seconds, env, library))
    results["run_s"] = time.monotonic() - started
    return results


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--publish", action="store_true", help="be the stand-in camera")
    parser.add_argument("--rate", type=float, default=15.0)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--log", help="(--publish) where to log the sends")
    args = parser.parse_args(argv)
    if args.publish:
        return publish(args.rate, args.seconds, args.log)
    print(json.dumps(run(seconds=args.seconds), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
