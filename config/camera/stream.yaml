# How raptor_camera watches its source and reopens it (src/raptor_viz/camera/stream.py;
# docs/camera.md, "Network cameras"). Seconds. Checked when read: a missing key, an
# unknown one or a value <= 0 stops the node with one line.
stream:
  # No frame for this long: the picture is stale (/diagnostics "Camera" ERROR with its
  # age, one log line) and the node publishes nothing until a new frame: at the default
  # 15 frames/s that is 15 frames missed, longer than any hiccup of a healthy tether
  # link, and short enough that an operator is told before relying on an old picture
  # of a moving arm (the arm moves its jaws ~0.3 m in a second at full speed).
  stale_after_s: 1.0
  # A read waits at most this long (OpenCV's CAP_PROP_READ_TIMEOUT_MSEC, FFmpeg backend;
  # its own default is 30 s); then the source is closed and reopened. Above
  # stale_after_s, so that "stale" is said before the stream is dropped.
  read_timeout_s: 2.0
  # Opening a stream waits at most this long (CAP_PROP_OPEN_TIMEOUT_MSEC; FFmpeg's
  # default 30 s): an RTSP or HTTP camera on the tether answers within a second.
  open_timeout_s: 3.0
  # Reopening: first after reopen_first_s, then each wait reopen_factor times longer,
  # up to reopen_max_s: a camera that is gone for minutes is not hammered with
  # connections (some IP cameras accept few), and one that returns is picked up within
  # reopen_max_s.
  reopen_first_s: 0.5
  reopen_max_s: 8.0
  reopen_factor: 2.0
