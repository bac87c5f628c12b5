"""What the benchmarks share: a ROS master of their own, roslaunch, /proc readings, stats.

Every process is started in a session of its own and stopped by its process group id,
never by name: other roscores, Xvfbs and nodes may be running on the same machine.
"""
import contextlib
import os
import signal
import subprocess
import time
import xmlrpc.client

import numpy as np

BENCH = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(BENCH)
OUT = os.path.join(TOP, "build", "bench")
LAUNCH = os.path.join(BENCH, "launch")
from raptor_viz_dev import offscreen  # noqa: E402

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def log(message):
    print("bench: %s" % message, flush=True)


def out_path(name):
    os.makedirs(OUT, exist_ok=True)
    return os.path.join(OUT, name)


# -- processes -----------------------------------------------------------------------


def start(command, env=None, log_name=None):
    """A process in a new session (its own process group); output to build/bench/logs."""
    if log_name:
        os.makedirs(os.path.join(OUT, "logs"), exist_ok=True)
        output = open(os.path.join(OUT, "logs", log_name + ".log"), "w")
    else:
        output = subprocess.DEVNULL
    try:
        return subprocess.Popen(command, env=env, stdout=output, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)
    finally:
        if log_name:
            output.close()


def stop(process, sig=signal.SIGINT, timeout=20.0):
    """Signals the process's group (SIGINT: roslaunch and rospy shut down cleanly), then
    insists with SIGKILL."""
    if process is None or process.poll() is not None:
        return
    try:
        os.killpg(process.pid, sig)
        process.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
    except ProcessLookupError:
        pass


class Master(object):
    """A roscore on a free port; env() is the environment that talks to it."""

    def __init__(self, name="master"):
        self.port = offscreen.free_port()
        self.uri = "http://localhost:%d" % self.port
        self.name = name
        self.process = None

    def env(self, base=None):
        env = dict(os.environ if base is None else base)
        env["ROS_MASTER_URI"] = self.uri
        env.pop("ROS_NAMESPACE", None)
        return env

    def __enter__(self):
        self.process = start(["roscore", "-p", str(self.port)], self.env(),
                             log_name="roscore_" + self.name)
        proxy = xmlrpc.client.ServerProxy(self.uri)
        deadline = time.monotonic() + 30.0
        while True:
            try:
                code, _, _ = proxy.getParam("/bench", "/rosdistro")
                if code == 1:
                    return self
            except OSError:
                pass
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.__exit__()
                raise RuntimeError("roscore on port %d did not start" % self.port)
            time.sleep(0.1)

    def wait_for_node(self, name, timeout=30.0):
        """Waits until the master knows the node (it has registered)."""
        proxy = xmlrpc.client.ServerProxy(self.uri)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            code, _, uri = proxy.lookupNode("/bench", name)
            if code == 1:
                return uri
            time.sleep(0.1)
        raise RuntimeError("node %s did not register" % name)

    def wait_for_param(self, name, timeout=30.0):
        proxy = xmlrpc.client.ServerProxy(self.uri)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            code, _, _ = proxy.hasParam("/bench", name)
            if code == 1 and proxy.hasParam("/bench", name)[2]:
                return
            time.sleep(0.1)
        raise RuntimeError("parameter %s was not set" % name)

    def __exit__(self, *exc):
        stop(self.process)
        return False


def roslaunch(master, launch_file, args, log_name, env=None):
    """roslaunch of a file with name:=value arguments, on the given master."""
    command = ["roslaunch", "--wait", "-p", str(master.port), launch_file]
    command += ["%s:=%s" % item for item in sorted(args.items())]
    return start(command, master.env(env), log_name=log_name)


@contextlib.contextmanager
def running(process, sig=signal.SIGINT):
    try:
        yield process
    finally:
        stop(process, sig)


def wait_for_file(path, timeout, process=None):
    deadline = time.monotonic() + timeout
    while not os.path.exists(path):
        if time.monotonic() > deadline:
            raise RuntimeError("%s did not appear within %.0f s" % (path, timeout))
        if process is not None and process.poll() is not None:
            raise RuntimeError("%s: the process that writes it stopped (exit %s)"
                               % (path, process.returncode))
        time.sleep(0.05)


def remove(*paths):
    for path in paths:
        with contextlib.suppress(FileNotFoundError):
            os.remove(path)


# -- /proc ---------------------------------------------------------------------------


def read_stat(pid):
    """(command name, the fields after it) of /proc/PID/stat; the name may hold spaces
    and parentheses, so the fields start after its last ")". None if pid is gone."""
    try:
        with open("/proc/%s/stat" % pid) as stream:
            text = stream.read()
    except OSError:
        return None
    return text[text.index("(") + 1:text.rindex(")")], text.rsplit(")", 1)[1].split()


def process_ids():
    return [int(entry) for entry in os.listdir("/proc") if entry.isdigit()]


def descendants(pid):
    """Process ids below pid, from /proc (children of children included)."""
    parents = {}
    for entry in process_ids():
        stat = read_stat(entry)
        if stat is not None:
            parents.setdefault(int(stat[1][1]), []).append(entry)
    found, todo = [], [pid]
    while todo:
        for child in parents.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def cmdline(pid):
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as stream:
            return stream.read().replace(b"\0", b" ").decode(errors="replace").strip()
    except OSError:
        return ""


def find_descendant(pid, needle, timeout=30.0):
    """The descendant of pid whose command line contains needle (e.g. a node's script)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        for child in descendants(pid):
            text = cmdline(child)
            if needle in text and "roslaunch" not in text:
                return child
        time.sleep(0.1)
    raise RuntimeError("no process %r under %d" % (needle, pid))


def cpu_seconds(pid, split=False):
    """utime + stime of the process (all its threads), in seconds; split: both."""
    stat = read_stat(pid)
    if stat is None:
        raise FileNotFoundError("process %d is gone" % pid)
    fields = stat[1]
    user, system = int(fields[11]) / float(CLOCK_TICKS), int(fields[12]) / float(CLOCK_TICKS)
    return (user, system) if split else user + system


def all_cpu_seconds():
    """pid -> (comm, utime + stime in s) of every process (its threads included)."""
    found = {}
    for entry in process_ids():
        stat = read_stat(entry)
        if stat is not None:
            name, fields = stat
            found[entry] = (name, (int(fields[11]) + int(fields[12])) / float(CLOCK_TICKS))
    return found


def status_kb(pid, key):
    """A kB field of /proc/PID/status, e.g. VmRSS or VmHWM."""
    with open("/proc/%d/status" % pid) as stream:
        for line in stream:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    return None


def system_busy():
    """Busy jiffies of all CPUs since boot (user, nice, system, irq, softirq, steal), from
    /proc/stat. Idle time is not used: a tickless kernel accounts it late."""
    with open("/proc/stat") as stream:
        values = [int(v) for v in stream.readline().split()[1:]]
    return sum(values[:3]) + sum(values[5:8])


class CpuWindow(object):
    """CPU use of some processes between start() and stop(): percent of one core."""

    def __init__(self, pids):
        self.pids = dict(pids)       # name -> pid

    def start(self):
        self.t0 = time.monotonic()
        self.cpu0 = {name: cpu_seconds(pid, True) for name, pid in self.pids.items()}
        self.sys0 = system_busy()
        self.all0 = all_cpu_seconds()

    def stop(self):
        elapsed = time.monotonic() - self.t0
        result = {}
        for name, pid in self.pids.items():
            user, system = cpu_seconds(pid, True)
            user, system = user - self.cpu0[name][0], system - self.cpu0[name][1]
            result[name] = {
                "cpu_percent": 100.0 * (user + system) / elapsed,
                "user_percent": 100.0 * user / elapsed,
                "system_percent": 100.0 * system / elapsed,
                "rss_mb": status_kb(pid, "VmRSS") / 1024.0,
                "peak_rss_mb": status_kb(pid, "VmHWM") / 1024.0,
                "pid": pid}
        busy = (system_busy() - self.sys0) / float(CLOCK_TICKS)
        ours = set(self.pids.values())
        others = []
        for pid, (name, seconds) in all_cpu_seconds().items():
            if pid in ours or pid not in self.all0:
                continue
            share = 100.0 * (seconds - self.all0[pid][1]) / elapsed
            if share >= 0.5:
                others.append({"pid": pid, "name": name, "cpu_percent": share,
                               "command": cmdline(pid)[:120]})
        others.sort(key=lambda o: -o["cpu_percent"])
        result["_machine"] = {"busy_percent_of_all_cores":
                              100.0 * busy / (elapsed * os.cpu_count()),
                              "window_s": elapsed, "other_processes": others[:8]}
        return result


# -- statistics ------------------------------------------------------------------------


def summary_ms(seconds):
    """p50, p99, max (and count) of durations in seconds, in milliseconds."""
    values = np.asarray(seconds, dtype=float) * 1000.0
    if values.size == 0:
        return {"count": 0, "p50_ms": None, "p99_ms": None, "max_ms": None, "mean_ms": None}
    return {"count": int(values.size), "p50_ms": float(np.percentile(values, 50)),
            "p99_ms": float(np.percentile(values, 99)), "max_ms": float(values.max()),
            "mean_ms": float(values.mean())}


def best_rate(function, count, repeats=3):
    """Best items/s of `repeats` runs of function() that handles `count` items."""
    best = 0.0
    for _ in range(repeats):
        t0 = time.perf_counter()
        function()
        best = max(best, count / (time.perf_counter() - t0))
    return best
