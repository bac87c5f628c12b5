"""The trust harness over every variant (dev/raptor_viz_dev/trust.py): false alarms in
`minutes` of healthy arm, and each fault's detection. Simulated time: no master needed,
and a run gives the same numbers every time."""
import time

import rospy

from raptor_viz_dev import trust


def run(minutes):
    rospy.rostime.set_rostime_initialized(True)   # as init_node would; no master
    started = time.monotonic()
    rows = []
    for variant in trust.variants():
        result = trust.evaluate(variant, minutes)
        result["misses"] = trust.misses(result)
        rows.append(result)
    return {"minutes": minutes, "variants": rows, "seconds": time.monotonic() - started,
            "targets": {"event_s": trust.EVENT_TARGET_S, "frozen_s": trust.FROZEN_TARGET_S,
                        "stale_slack_s": trust.STALE_SLACK_S}}
