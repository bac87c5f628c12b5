#!/usr/bin/env python3
"""The watchers' false alarms on a healthy display: how late the parts' reports come, and
how often raptor_watch names a part that is in fact alive.

  bash tools/with-ros python3 bench/liveness.py [--minutes 10] [--busy 1]

display.launch with the emulator, the vehicle, the preview, the ghost and the console
(rendering with llvmpipe on an Xvfb of its own), on a roscore of its own, with --busy
processes each keeping a core busy, as a topside computer that runs other things. Once
every part the launch started has reported and raptor_watch's "Parts" says OK, for
--minutes: every /diagnostics report is
timed on arrival, per part; the gaps between one part's reports are the margin to its
silence (liveness.yaml silent_after_s); every "Parts" status that is not OK is a false
alarm (nothing was stopped). Prints one JSON object; docs/reliability.md quotes it.
"""
import argparse
import json
import multiprocessing
import os
import sys
import threading
import time

import common

from raptor_viz_dev import offscreen  # noqa: E402

import rospy  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402

from raptor_viz.display import liveness  # noqa: E402

LAUNCH = os.path.join(common.TOP, "launch", "display.launch")


def burn():
    while True:
        pass


class Record(object):
    def __init__(self):
        self.lock = threading.Lock()
        self.last = {}        # node -> monotonic time of its last report
        self.gaps = {}        # node -> [s]
        self.alarms = []      # (t, message) of a non-OK Parts after the start
        self.ok_at = None
        self.parts = 0
        self.expected = None  # the launch's parts: counting starts once all are heard

    def on_diagnostics(self, message):
        now = time.monotonic()
        with self.lock:
            seen = set()
            for status in message.status:
                node = liveness.node_of(status.name)
                if node not in liveness.PARTS or node in seen:
                    continue
                seen.add(node)
                if self.ok_at is not None and node in self.last:
                    self.gaps.setdefault(node, []).append(now - self.last[node])
                self.last[node] = now
                if status.name.endswith("raptor_watch: Parts"):
                    if self.ok_at is None:
                        if (status.level == 0 and self.expected is not None
                                and self.expected <= set(self.last)):
                            self.ok_at = now
                    elif self.ok_at is not None:
                        self.parts += 1
                        if status.level != 0:
                            self.alarms.append((now - self.ok_at, status.message))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--busy", type=int, default=1)
    options = parser.parse_args()
    settings = liveness.load()
    burners = [multiprocessing.Process(target=burn, daemon=True) for _ in range(options.busy)]
    record = Record()
    with common.Master("liveness") as master, offscreen.Xvfb() as screen:
        os.environ["ROS_MASTER_URI"] = master.uri
        launch = common.roslaunch(master, LAUNCH, {
            "source": "emulator", "vehicle": "generic_workclass", "preview": "true",
            "ghost": "true", "console": "true"}, log_name="liveness_launch",
            env=screen.env())
        with common.running(launch):
            rospy.init_node("bench_liveness", anonymous=True, disable_signals=True)
            master.wait_for_param("/raptor_watch/expected", timeout=120.0)
            with record.lock:
                record.expected = set(rospy.get_param("/raptor_watch/expected").split())
            rospy.Subscriber("/diagnostics", DiagnosticArray, record.on_diagnostics,
                             queue_size=1000)
            deadline = time.monotonic() + 180.0
            while record.ok_at is None and time.monotonic() < deadline:
                time.sleep(0.2)
            if record.ok_at is None:
                print(json.dumps({"error": "raptor_watch's Parts never OK within 180 s"}))
                return 1
            for burner in burners:
                burner.start()
            time.sleep(options.minutes * 60.0)
            for burner in burners:
                burner.terminate()
            rospy.signal_shutdown("done")
    with record.lock:
        gaps = {node: sorted(values) for node, values in record.gaps.items()}
    result = {
        "minutes": options.minutes, "busy_processes": options.busy,
        "report_period_s": settings.report_period_s,
        "silent_after_s": settings.silent_after_s,
        "parts_statuses": record.parts,
        "false_alarms": len(record.alarms),
        "alarms": record.alarms[:20],
        "report_gaps_s": {node: {"n": len(v), "p50": v[len(v) // 2],
                                 "p99": v[int(len(v) * 0.99)], "max": v[-1]}
                          for node, v in gaps.items() if v},
    }
    result["largest_gap_s"] = max(g["max"] for g in result["report_gaps_s"].values())
    result["margin_to_silence"] = result["largest_gap_s"] / settings.silent_after_s
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
