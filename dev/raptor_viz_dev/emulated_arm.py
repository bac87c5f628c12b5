"""The arm emulator, started by a rendering check once its windows are up.

A check that photographs rviz and the console needs its faults to come after both have
started: about 20 s on an idle 2-core machine with llvmpipe, 40 s or more on a busy one.
With the emulator in the launch, the faults' times had to leave room for the slowest
start (the fault gallery began at 85 s, and failed when a loaded machine was slower
still). Instead the launch runs display.launch with source:=serial on a link that does
not exist yet (the serial node shows NO PORT and retries every reopen_backoff_max_s),
and the check starts the emulator on that link when its windows are drawn: the faults'
times count from the emulator's start, which the check then knows to a few
milliseconds, however long the windows took.

The emulator is stopped as roslaunch stops it (SIGINT, then SIGTERM, then SIGKILL), by
its process id.
"""
import os
import signal
import subprocess
import threading
import time

#: The emulator prints its first line just before its first frame (cli/emulator.py).
FIRST_LINE_TIMEOUT_S = 60.0


class EmulatedArm(object):
    """raptor_emulator on `link` (a path it makes a pty link at) with `faults` (the
    emulator's --faults text); use as a context manager. `started`: time.monotonic() at
    the emulator's first frame, the zero of the faults' times."""

    def __init__(self, link, faults="", motion="chapter6", rate=100.0, env=None):
        self.command = ["rosrun", "raptor_viz", "raptor_emulator", "--rate", "%g" % rate,
                        "--motion", motion, "--link", link, "--faults", faults]
        self.env = env
        self.process = None
        self.started = None
        self.lines = []

    def __enter__(self):
        self.process = subprocess.Popen(self.command, stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, env=self.env,
                                        stdin=subprocess.DEVNULL, start_new_session=True)
        first = threading.Event()
        threading.Thread(target=self._read, args=(first,), daemon=True).start()
        if not first.wait(FIRST_LINE_TIMEOUT_S) or self.started is None:
            self.__exit__(None, None, None)
            raise RuntimeError("raptor_emulator did not start within %g s: %s"
                               % (FIRST_LINE_TIMEOUT_S, " | ".join(self.lines)))
        return self

    def _read(self, first):
        """Keeps the pipe drained (a full one would block the emulator's prints); marks
        the start at the line the emulator prints before its first frame."""
        for raw in self.process.stdout:
            line = raw.decode("utf-8", "replace").rstrip()
            self.lines.append(line)
            if self.started is None and " frames/s on " in line:
                self.started = time.monotonic()
                first.set()
        first.set()

    def __exit__(self, *exc):
        if self.process is None or self.process.poll() is not None:
            return False
        for stop, wait_s in ((signal.SIGINT, 5.0), (signal.SIGTERM, 5.0),
                             (signal.SIGKILL, None)):
            try:
                os.killpg(self.process.pid, stop)
            except ProcessLookupError:     # the group ended between the poll and now
                pass
            try:
                self.process.wait(timeout=wait_s)
                break
            except subprocess.TimeoutExpired:
                continue
        return False
