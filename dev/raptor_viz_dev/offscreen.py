"""Free ports and X displays, and an Xvfb of our own, for the demo and rendering tests.

Processes started here are stopped by their process id, never by name: other programs
on the same machine may run their own roscore or Xvfb.
"""
import os
import select
import socket
import subprocess
import sys
import threading
import time

X_SOCKET_DIR = "/tmp/.X11-unix"
#: The screen grabber (tools/screenshot), kept running per screen (Xvfb.screenshot).
SCREENSHOT_TOOL = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "tools", "screenshot")


def free_port():
    """A TCP port nobody listens on now (for a ROS master of our own)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class Xvfb(object):
    """A virtual screen with Mesa's software OpenGL; use as a context manager.

    Xvfb picks its display number itself (-displayfd) and writes it to a pipe: two
    tests that start one at the same moment (pytest -n 2, rostests side by side) never
    pick the same free number, as a look for a free lock file and then a start would."""

    def __init__(self, width=1280, height=800, depth=24):
        self.size = "%dx%dx%d" % (width, height, depth)
        self.display = None
        self.process = None
        self.grabber = None
        self.grabber_lock = threading.Lock()   # the gallery's checks share a screen

    def __enter__(self):
        read_end, write_end = os.pipe()
        try:
            self.process = subprocess.Popen(
                ["Xvfb", "-displayfd", str(write_end), "-screen", "0", self.size,
                 "-nolisten", "tcp", "+extension", "GLX", "+render", "-noreset"],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, pass_fds=(write_end,))
        finally:
            os.close(write_end)
        number = self._read_display(read_end, deadline=time.monotonic() + 10.0)
        if number is None:
            self.__exit__(None, None, None)
            raise RuntimeError("Xvfb did not start (no display number within 10 s)")
        deadline = time.monotonic() + 10.0
        while not os.path.exists(os.path.join(X_SOCKET_DIR, "X%d" % number)):
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.__exit__(None, None, None)
                raise RuntimeError("Xvfb :%d did not start" % number)
            time.sleep(0.05)
        self.display = ":%d" % number
        return self

    def _read_display(self, read_end, deadline):
        """The number Xvfb writes, a line, once it listens; None if it ends first."""
        text = b""
        try:
            while not text.endswith(b"\n"):
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    return None
                ready, _, _ = select.select([read_end], [], [], remaining)
                if not ready:
                    return None
                chunk = os.read(read_end, 64)
                if not chunk:              # Xvfb ended without a number
                    return None
                text += chunk
        finally:
            os.close(read_end)
        return int(text.strip())

    def screenshot(self, path):
        """Saves this screen as a PNG at path and returns path; RuntimeError if it could
        not. One `tools/screenshot --serve` serves the screen's pictures, not a new
        Python with Qt for each (0.15 CPU s and 0.2-0.5 s a picture: the render tests
        take hundreds)."""
        with self.grabber_lock:
            if self.grabber is None or self.grabber.poll() is not None:
                self.grabber = subprocess.Popen(
                    [sys.executable, SCREENSHOT_TOOL, "--serve"], env=self.env(),
                    stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
            try:
                self.grabber.stdin.write(path + "\n")
                self.grabber.stdin.flush()
                answer = self.grabber.stdout.readline().strip()
            except OSError as error:     # the grabber ended: a pipe closed
                answer = str(error)
        if answer != "ok":
            raise RuntimeError("screenshot of %s into %s: %s" % (
                self.display, path, answer or "the grabber ended"))
        return path

    def stop_grabber(self):
        with self.grabber_lock:
            grabber, self.grabber = self.grabber, None
        if grabber is not None and grabber.poll() is None:
            grabber.stdin.close()        # it ends at the end of its input
            try:
                grabber.wait(timeout=5)
            except subprocess.TimeoutExpired:
                grabber.kill()
                grabber.wait()

    def env(self, base=None):
        """An environment that renders on this screen with llvmpipe. Qt on X (xcb),
        whatever the caller's own: the pytests' Qt runs offscreen, and a grabber or a
        console that inherited that would draw and grab nothing."""
        env = dict(os.environ if base is None else base)
        env.update(DISPLAY=self.display, LIBGL_ALWAYS_SOFTWARE="1", QT_X11_NO_MITSHM="1",
                   QT_QPA_PLATFORM="xcb")
        return env

    def __exit__(self, *exc):
        self.stop_grabber()
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        return False
