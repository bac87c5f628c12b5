# Liveness of the display's parts (src/raptor_viz/display/liveness.py, docs/reliability.md):
# every raptor_viz node reports on /diagnostics at a fixed rate, and a part not heard
# for silent_after_s is named as silent, in rviz (raptor_watch), in the console and on
# /diagnostics (raptor_watch's "Parts" status; the analyzer file
# config/diagnostic_analyzers.yaml gives rqt_robot_monitor the same timeout).
liveness:
  # Every node's /diagnostics period (s). Twice a second, so that a silence can be told
  # from a late report well within the 2 s the operator is promised (issue 20).
  report_period_s: 0.5
  # A part not heard for this long (s) is silent: dead or hung. Three periods: a report
  # may come a whole second late (a loaded 2-core topside computer, rviz rendering in
  # software) before it is called silent; with the check below, a dead part is named at
  # most silent_after_s + 1/check_rate_hz = 1.6 s after its last report.
  silent_after_s: 1.5
  # A part the launch started that has not reported yet is "starting" (WARN, as a link
  # that received nothing yet) for this long (s) after the watcher started, then silent
  # (ERROR). Measured (test/liveness.test, the console rendering on Xvfb beside it, the
  # watcher's "first heard" log lines): at the launch, the slowest first report came
  # 2.8 s after the watcher's start (raptor_preview, which builds its solver and
  # collision models first); a respawned watcher heard all ten parts within 0.6 s.
  # Ten times the slowest, for a topside computer busier than the test's.
  start_grace_s: 30.0
  # How often the watcher looks (Hz).
  check_rate_hz: 10.0
  # tf is not current when the newest pose on tf is older than the newest joint state by
  # more than this (s): its publisher hangs while its /diagnostics still come, or it
  # is robot_state_publisher, which sends no diagnostics. Half a second: over six times
  # the link's stale floor (health.yaml stale_min_s, 80 ms), which the tf publisher's
  # own queueing and a loaded host can add to a healthy pose.
  tf_lag_s: 0.5
  # Markers of a part that must be refreshed: drawn with this lifetime (s) and sent
  # again at least every report_period_s, so that a part that dies or hangs takes its
  # last warnings and verdicts off the screen by itself instead of leaving them there.
  marker_lifetime_s: 1.5
