# The serial link from the arm's interface electronics (docs/protocol.md). Every key can
# be overridden by a private ROS parameter of raptor_serial_node (e.g. _port:=...).
# Every key must be here, with a value in range (src/raptor_viz/model/validation.py says
# which): a bad or missing one stops the node with one line naming it.
serial:
  # A device path, better its stable /dev/serial/by-id/... name, or a pyserial URL such as
  # socket://192.168.1.20:4001 for a serial-to-Ethernet converter in the ROV.
  port: /dev/ttyUSB0
  baud: 1000000            # bit/s; at 115200 the link carries at most 209 frames/s
  # The frame's seven values are the joints of config/raptor/joints.yaml, in its order
  # (docs/protocol.md).
  # Per-joint calibration, measured value -> joint value: q = sign * scale * raw + offset.
  # sign: +1 or -1 (dimensionless); scale: dimensionless; offset: rad (jaw: m).
  # Identity until the arm is calibrated against its zero pose (thesis Table 4.1 pose).
  calibration:
    shoulder_azimuth:   {sign: 1, scale: 1.0, offset: 0.0}
    shoulder_elevation: {sign: 1, scale: 1.0, offset: 0.0}
    elbow_pivot:        {sign: 1, scale: 1.0, offset: 0.0}
    wrist_pitch:        {sign: 1, scale: 1.0, offset: 0.0}
    wrist_yaw:          {sign: 1, scale: 1.0, offset: 0.0}
    wrist_rotate:       {sign: 1, scale: 1.0, offset: 0.0}
    jaw:                {sign: 1, scale: 1.0, offset: 0.0}
  # Reopening a vanished port: first retry after min, doubling up to max (s). max <= 0.5 s
  # keeps "publishing again within 1 s of the port's return".
  reopen_backoff_min_s: 0.05
  reopen_backoff_max_s: 0.5
  # socket:// links (a serial-to-Ethernet converter in the ROV). A connect that gets no
  # answer gives up after this long (s) and is retried with the reopen backoff. A
  # converter on the vehicle's LAN answers within milliseconds; 1 s leaves room for a
  # slow tether link and is a fifth of the 5 s each try blocked for without it (issue 14).
  socket_connect_timeout_s: 1.0
  # A socket:// link silent longer than this (s) is closed and reopened with the reopen
  # backoff: a converter that rebooted without closing TCP never sends on the old
  # connection again (issue 14). 0.5 s is 50 frames at the thesis's 100 Hz (Code 5.7) and
  # six times the longest healthy gap the stale floor allows for (health.yaml:
  # stale_min_s, 0.08 s), so a working link is not cut.
  socket_silence_s: 0.5
  # raptor/latest: the newest telemetry at most this often (Hz), never held back longer
  # than one period (src/raptor_viz/link/newest.py), for the nodes that show or check the
  # pose now and need no other frame: raptor_state_publisher (so tf), raptor_clearance,
  # raptor_watch, the preview. Every frame stays on raptor for the console, rosbag and
  # raptor_replay. Each subscriber of the full-rate raptor topic costs raptor_serial_node
  # a hand-off and a send per frame, and each node on it a decode per frame; tf of every
  # frame cost every tf listener (rviz, raptor_tracer, the overlay) as much again, while
  # rviz draws 30 pictures a second (docs/performance.md, issue 21). 100 Hz: a pose is on
  # tf at most 10 ms later than on raptor, a third of rviz's frame period (rviz/raptor.rviz
  # Frame Rate 30), the rate at which frame to pixel met its target; robot_state_publisher's
  # own default publish_frequency is 50.
  latest_rate_hz: 100
