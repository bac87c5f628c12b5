"""How many samples a randomized sweep draws.

`make test` runs each sweep with a fixed seed and a count sized to what it must catch (a
broken branch, a wrong formula, a crash on a class of input: each shows in the first
few hundred samples); `make test-long` (RAPTOR_TEST_LONG=1) runs the counts that look
for rare cases. Every sweep says both counts, and why the short one is enough, where it
is drawn.
"""
import os

LONG = os.environ.get("RAPTOR_TEST_LONG") == "1"


def samples(short, long):
    """`long` under make test-long, `short` otherwise."""
    return long if LONG else short
