"""A node's own parameters: a bad value is one line naming the parameter, as the launch
check's line names the launch argument (the same rules, cli/arguments.py)."""
import pytest

from raptor_viz.nodes import parameters


def given(value):
    return lambda name, default: value


def not_set(name, default):
    return default


@pytest.mark.parametrize("value, expected", [(15, 15.0), (2.5, 2.5), ("30", 30.0),
                                             (1e-05, 1e-05)])
def test_a_positive_number_passes_as_a_float(value, expected):
    assert parameters.positive_number("~rate", 10.0, given(value)) == expected


def test_the_default_when_not_set():
    assert parameters.positive_number("~rate", 10.0, not_set) == 10.0


@pytest.mark.parametrize("value, line", [
    (0, "~window: must be a number > 0, not '0'"),
    (-1.5, "~window: must be a number > 0, not '-1.5'"),
    ("abc", "~window: 'abc' is not a number"),
    (float("nan"), "~window: 'nan' is not a number"),
    (True, "~window: 'true' is not a number"),
    ([1], "~window: '[1]' is not a number"),
])
def test_a_bad_value_is_one_line_naming_the_parameter(value, line):
    with pytest.raises(parameters.BadParameter) as raised:
        parameters.positive_number("~window", 10.0, given(value))
    assert str(raised.value).startswith(line)
    assert "\n" not in str(raised.value)
