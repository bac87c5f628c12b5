"""The ArmHealth message carries health.py's constants unchanged."""
from raptor_viz.link import health
from raptor_viz.msg import ArmHealth


def test_flag_bits_match_the_health_module():
    constants = {name: getattr(health, name) for name in dir(health)
                 if name.startswith("FLAG_") and isinstance(getattr(health, name), int)}
    assert sorted(constants.values()) == sorted(health.FLAG_NAMES)
    for name, bit in constants.items():
        assert getattr(ArmHealth, name) == bit, name


def test_link_states_match_the_health_module():
    for value, name in health.LINK_NAMES.items():
        assert getattr(ArmHealth, "LINK_" + name.upper().replace(" ", "_")) == value
