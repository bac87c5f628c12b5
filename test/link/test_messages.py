"""The ArmHealth message carries health.py's constants unchanged."""
from raptor_viz.link import health
from raptor_viz.msg import ArmHealth


def test_flag_bits_match_the_health_module():
    for bit, name in health.FLAG_NAMES.items():
        constant = "FLAG_" + name.upper().replace(" ", "_").replace("NOT_A_NUMBER", "NOT_FINITE")
        assert getattr(ArmHealth, constant) == bit, constant


def test_link_states_match_the_health_module():
    for value, name in health.LINK_NAMES.items():
        assert getattr(ArmHealth, "LINK_" + name.upper().replace(" ", "_")) == value
