"""How the nodes' main() runs (nodes/running.py): the worker thread of raptor_clearance
and raptor_preview stops when rospy's spin ends, however it ends; the rate loop of
raptor_camera, raptor_sim_publisher and raptor_tracer sleeps only after a step that asks
for it and ends at shutdown, also in the middle of a sleep. rospy is stood in for: no
master."""
import threading

import pytest
import rospy

from raptor_viz.nodes import running


class FakeRate(object):
    """rospy.Rate's stand-in: counts its sleeps; the one numbered interrupt_at raises
    ROSInterruptException, as rospy's does at shutdown."""

    def __init__(self, log, interrupt_at=None):
        self.log = log
        self.interrupt_at = interrupt_at

    def __call__(self, hz):
        self.log.append(("rate", hz))
        return self

    def sleep(self):
        self.log.append("sleep")
        if self.log.count("sleep") == self.interrupt_at:
            raise rospy.ROSInterruptException("shutdown in the sleep")


def shutdown_after(monkeypatch, checks):
    """rospy.is_shutdown() false for the first `checks` calls, then true."""
    calls = []

    def is_shutdown():
        calls.append(None)
        return len(calls) > checks
    monkeypatch.setattr(rospy, "is_shutdown", is_shutdown)


def test_the_rate_loop_sleeps_after_a_step_that_asks_and_ends_at_shutdown(monkeypatch):
    log = []
    monkeypatch.setattr(rospy, "Rate", FakeRate(log))
    shutdown_after(monkeypatch, 5)
    answers = iter([True, False, False, True, True])

    def step():
        log.append("step")
        return next(answers)
    running.rate_loop(15.0, step)
    assert log == [("rate", 15.0), "step", "sleep", "step", "step", "step", "sleep",
                   "step", "sleep"]


def test_a_shutdown_in_the_sleep_ends_the_loop_at_once(monkeypatch):
    log = []
    monkeypatch.setattr(rospy, "Rate", FakeRate(log, interrupt_at=2))
    shutdown_after(monkeypatch, 100)
    running.rate_loop(30.0, lambda: log.append("step") or True)
    assert log == [("rate", 30.0), "step", "sleep", "step", "sleep"]


def test_a_step_that_raises_ends_the_loop_with_its_error(monkeypatch):
    monkeypatch.setattr(rospy, "Rate", FakeRate([]))
    shutdown_after(monkeypatch, 100)

    def step():
        raise RuntimeError("a bug in the step")
    with pytest.raises(RuntimeError, match="a bug in the step"):
        running.rate_loop(10.0, step)


def worker_until_stopped(seen):
    def run(stop):
        seen["thread"] = threading.current_thread()
        seen["started"].set()
        stop.wait(10.0)
        seen["stopped"] = stop.is_set()
    return run


def test_the_worker_runs_while_rospy_spins_and_is_stopped_after(monkeypatch):
    seen = {"started": threading.Event()}
    worker = running.WorkerThread(worker_until_stopped(seen), "solver")
    assert not worker.is_alive()       # not before start(): a node reports that as ERROR

    def spin():
        assert seen["started"].wait(5.0)
        assert worker.is_alive() and not worker.stop.is_set()
        seen["spun"] = True
    monkeypatch.setattr(rospy, "spin", spin)
    assert worker.start() is worker
    worker.spin()
    worker.thread.join(5.0)
    assert seen["spun"] and seen["stopped"] and not worker.is_alive()
    assert seen["thread"].name == "solver" and seen["thread"].daemon


def test_the_worker_is_stopped_when_spin_raises(monkeypatch):
    seen = {"started": threading.Event()}
    worker = running.WorkerThread(worker_until_stopped(seen), "clearance").start()

    def spin():
        seen["started"].wait(5.0)
        raise KeyboardInterrupt()
    monkeypatch.setattr(rospy, "spin", spin)
    with pytest.raises(KeyboardInterrupt):
        worker.spin()
    worker.thread.join(5.0)
    assert seen["stopped"] and not worker.is_alive()
