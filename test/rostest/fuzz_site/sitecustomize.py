"""Loaded at start by every Python process of test/fuzz_topics.test (its PYTHONPATH):
a thread that dies of an exception says so on /rosout, where fuzz_topics.py looks.

Python prints a dying thread's traceback on stderr only, which roslaunch sends to the
screen, never to a log; a rospy.Timer or worker thread that raises is gone without a
trace the test could read. This adds one rospy.logfatal, then does what Python does.
It stands in for Debian's sitecustomize (apport's hook, if installed), which it hides.
"""
import threading
import traceback

_python_hook = threading.excepthook


def _said_on_rosout(args):
    try:
        import rospy
        if not rospy.core.is_shutdown():
            rospy.logfatal("thread %s died: %s", args.thread.name if args.thread else "?",
                           "".join(traceback.format_exception(
                               args.exc_type, args.exc_value, args.exc_traceback)))
    except Exception:    # no rospy, or rosout not up: stderr only, as without this
        pass
    _python_hook(args)


threading.excepthook = _said_on_rosout

try:
    import apport_python_hook
except ImportError:
    pass
else:
    apport_python_hook.install()
