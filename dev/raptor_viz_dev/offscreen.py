"""Free ports and X displays, and an Xvfb of our own, for the demo and rendering tests.

Processes started here are stopped by their process id, never by name: other programs
on the same machine may run their own roscore or Xvfb.
"""
import os
import socket
import subprocess
import time

X_SOCKET_DIR = "/tmp/.X11-unix"


def free_port():
    """A TCP port nobody listens on now (for a ROS master of our own)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def free_display(start=90):
    """An X display number with neither a socket nor a lock file."""
    number = start
    while (os.path.exists(os.path.join(X_SOCKET_DIR, "X%d" % number))
           or os.path.exists("/tmp/.X%d-lock" % number)):
        number += 1
    return number


class Xvfb(object):
    """A virtual screen with Mesa's software OpenGL; use as a context manager."""

    def __init__(self, width=1280, height=800, depth=24):
        self.size = "%dx%dx%d" % (width, height, depth)
        self.display = None
        self.process = None

    def __enter__(self):
        number = free_display()
        self.process = subprocess.Popen(
            ["Xvfb", ":%d" % number, "-screen", "0", self.size, "-nolisten", "tcp",
             "+extension", "GLX", "+render", "-noreset"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 10.0
        while not os.path.exists(os.path.join(X_SOCKET_DIR, "X%d" % number)):
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.__exit__(None, None, None)
                raise RuntimeError("Xvfb :%d did not start" % number)
            time.sleep(0.05)
        self.display = ":%d" % number
        return self

    def env(self, base=None):
        """An environment that renders on this screen with llvmpipe."""
        env = dict(os.environ if base is None else base)
        env.update(DISPLAY=self.display, LIBGL_ALWAYS_SOFTWARE="1", QT_X11_NO_MITSHM="1")
        return env

    def __exit__(self, *exc):
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        return False
