# Health of the Raptor's joint signals and of the serial link (src/raptor_viz/link/health.py),
# published by raptor_serial_node on raptor/health at status_rate and on every change.
# Positions are as measured: never clamped to the limits; NaN where not finite.
# Per-joint validity (docs/health.md): a joint whose newest value is unusable (NaN,
# infinite, sensor-fault bit) is flagged FLAG_NOT_MEASURED, with the cause in its own
# flag; it is left out of the JointState on raptor, while the other joints stay live.

std_msgs/Header header        # stamp: host time of this report

# link_state
uint8 LINK_NO_DATA=0          # port open, no valid frame yet
uint8 LINK_OK=1
uint8 LINK_STALE=2            # no valid frame for stale_periods periods: the pose is old
uint8 LINK_NO_PORT=3          # port missing or closed; reopening
uint8 link_state
string link_message           # one line for the operator
float32 frame_rate            # valid frames/s over the last second
float32 last_frame_age        # s since the newest frame that could be shown (its age)
float32 stale_after           # s: the age at which the link counts as stale now
uint32 frames                 # frames decoded since start
uint32 dropped                # frames missing by sequence number
uint32 rejected               # frames and bytes the decoder threw away (all classes)

# flags bits, per joint
uint16 FLAG_OUT_OF_LIMITS=1
uint16 FLAG_FROZEN=2
uint16 FLAG_JUMP=4
uint16 FLAG_SENSOR_FAULT=8
uint16 FLAG_NOT_FINITE=16
uint16 FLAG_STALE=32
uint16 FLAG_OFFSET=64         # jumped and not back: flagged until acknowledged
uint16 FLAG_NOT_MEASURED=128  # the newest frame had no usable value for the joint

string[] name                 # joint names, as in the URDF
float64[] position            # rad (jaw: m), as measured
uint16[] flags
float64[] limit_margin        # to the nearest limit, rad (jaw: m); negative outside
float32[] unchanged_for       # s since the value last changed; NaN while not measured
float32[] measured_age        # s since the joint's last usable value; NaN: none yet
uint32[] events               # flags raised since the node started, per joint
float64[] tracking_error      # command - measured, rad (jaw: m); NaN without commands
