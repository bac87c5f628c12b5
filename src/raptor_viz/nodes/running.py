"""How a node's main() runs once it is wired: a worker thread while rospy spins, or one
step at a fixed rate until shutdown. Not a node itself, as reporting.py is not.

WorkerThread: raptor_clearance and raptor_preview do their slow work (a pose's clearance,
a target's solve) in a thread of their own, so that the subscriber callbacks only store
the newest input; rospy.spin() keeps the main thread, and at shutdown the worker is told
to stop. It is a daemon: a solve in progress does not hold the process up.

rate_loop: raptor_camera, raptor_sim_publisher and raptor_tracer call one step at a
rospy.Rate until shutdown; a step may ask to go again at once (the camera after a failed
read, or when the stream's read already waited for its frame).

quiet_at_shutdown: rospy closes its topics in a pre-shutdown hook, before is_shutdown()
turns true; a publish from a timer, a worker or a callback in that window raises
"publish() to a closed topic", which would end a timer's thread with a trace. Nothing is
lost that anyone could receive; any other time the error is a real fault and is raised.
"""
import contextlib
import threading

import rospy


class WorkerThread(object):
    """run(stop) in a daemon thread called name: run returns once stop (a
    threading.Event) is set."""

    def __init__(self, run, name):
        self.stop = threading.Event()
        self.thread = threading.Thread(target=run, args=(self.stop,), name=name)
        self.thread.daemon = True

    def start(self):
        """Starts the thread; returns self."""
        self.thread.start()
        return self

    def is_alive(self):
        """Whether the worker still runs (a node reports ERROR when it does not)."""
        return self.thread.is_alive()

    def spin(self):
        """rospy.spin() until shutdown, then stop is set: also when spin raises."""
        try:
            rospy.spin()
        finally:
            self.stop.set()


def rate_loop(rate_hz, step):
    """step() at rate_hz (a rospy.Rate) until shutdown. step returns True to sleep the
    rest of the period, False to be called again at once. Ends when rospy shuts down,
    also in the middle of a sleep."""
    rate = rospy.Rate(rate_hz)
    while not rospy.is_shutdown():
        if not step():
            continue
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


@contextlib.contextmanager
def quiet_at_shutdown():
    """Swallows rospy.ROSException once rospy's shutdown has begun, else raises it."""
    try:
        yield
    except rospy.ROSException:
        if not rospy.core.is_shutdown_requested():
            raise
