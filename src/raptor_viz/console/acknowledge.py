"""The console's "Acknowledge jumps" button, as plain data (no Qt, no ROS).

A jump that stays is flagged until the operator acknowledges it (issue 13, item 2):
raptor_serial_node offers the service raptor/acknowledge (std_srvs/Trigger), which
clears its latched jump flags and answers with the joints it cleared. The console calls
it from a worker thread (ros_bridge.RosBridge.acknowledge), never from the GUI thread,
and shows the outcome in its help line for SHOW_S. What each outcome says is here.
"""
import collections

SERVICE = "raptor/acknowledge"
#: How long (s) the call may wait for the service to be there, and then for its answer.
WAIT_S = 1.0
CALL_TIMEOUT_S = 2.0
#: How long (s) the outcome stays in the help line.
SHOW_S = 15.0

# What came of a call.
DONE = "done"               # success: the flags were cleared
REFUSED = "refused"         # the service answered success = False
MISSING = "missing"         # no such service (raptor_serial_node not running, or older)
FAILED = "failed"           # the call failed (the node died during it ...)
NO_ANSWER = "no answer"     # no answer within CALL_TIMEOUT_S
BUSY = "busy"               # a call is still under way

Outcome = collections.namedtuple("Outcome", "kind message service at")
"""kind: one of the above; message: the service's message or the error; service: its
resolved name; at: when it came (s, the console's clock)."""


def describe(outcome):
    """The help line's text for an Outcome."""
    service, message = outcome.service, (outcome.message or "").strip()
    if outcome.kind == DONE:
        return "Jumps acknowledged: %s" % (message or "flags cleared")
    if outcome.kind == REFUSED:
        return "Acknowledge refused by %s: %s" % (service, message or "no reason given")
    if outcome.kind == MISSING:
        return ("Acknowledge jumps: no service %s (is raptor_serial_node running, and a "
                "version that offers it?) - nothing was cleared" % service)
    if outcome.kind == NO_ANSWER:
        return ("Acknowledge jumps: %s gave no answer within %.0f s - flags may not be "
                "cleared" % (service, WAIT_S + CALL_TIMEOUT_S))
    if outcome.kind == BUSY:
        return "Acknowledge jumps: the last call to %s is still under way" % service
    return "Acknowledge jumps: the call to %s failed: %s" % (service, message or "unknown error")


def is_alarm(outcome):
    """True if the operator must know that nothing was cleared."""
    return outcome.kind != DONE


def still_shown(outcome, now):
    return outcome is not None and now - outcome.at < SHOW_S
