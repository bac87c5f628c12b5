"""The closed-form T_0^6 is derived from the table (sympy) and compared with eq. 3.20."""
import numpy as np
import pytest
import sympy

from raptor_viz.model import kinematics
from raptor_viz_dev import dh_symbolic
from sweeps import LONG

ALPHA3_AS_PRINTED_IN_A3 = (90, 0, 90, 90, -90, 0)


@pytest.fixture(scope="module")
def derived_table_3_1():
    return dh_symbolic.derive_t06()


def test_closed_form_with_our_entries_equals_the_numeric_model():
    table = kinematics.load_dh_table()
    closed_form = dh_symbolic.derive_t06(d_nonzero=(1, 4, 6))
    c, s, a, d = dh_symbolic.symbols()
    evaluate = sympy.lambdify(c + s + a + (d[0], d[3], d[5]), closed_form, "numpy")
    rng = np.random.default_rng(7)
    for q in rng.uniform(-np.pi, np.pi, (20, 6)):
        theta = q + table.theta_offset
        numeric = np.array(evaluate(*np.cos(theta), *np.sin(theta), *table.a[:4],
                                    table.d[0], table.d[3], table.d[5]), dtype=float)
        assert np.allclose(numeric, kinematics.forward(q, table), atol=1e-12)


def differing_entries(derived, seed=5):
    """The entries of the upper 3x4 where derived - printed eq. 3.20 is not 0 at random
    angles (c_i, s_i their cosine and sine) and lengths: a difference there is a real
    one, as compare_with_thesis's are, not a way of writing the same."""
    c, s, a, d = dh_symbolic.symbols()
    rng = np.random.default_rng(seed)
    theta = rng.uniform(-np.pi, np.pi, 6)
    values = dict(zip(c, np.cos(theta)))
    values.update(zip(s, np.sin(theta)))
    values.update(zip(a + d, rng.uniform(0.1, 1.0, len(a + d))))
    delta = derived - dh_symbolic.thesis_eq_3_20()
    return sorted((row, col) for row in range(3) for col in range(4)
                  if abs(float(delta[row, col].subs(values))) > 1e-9)


def test_printed_eq_3_20_is_not_the_product_of_table_3_1(derived_table_3_1):
    """Table 3.1 has alpha3 = 0 (elbow and wrist pitch axes parallel, as on the arm): all
    12 entries differ. make test evaluates the differences (0.1 s); make test-long also
    has compare_with_thesis simplify them (10 s: the next test checks that function on
    the printed A3, where 10 entries simplify to 0)."""
    assert len(differing_entries(derived_table_3_1)) == 12
    if LONG:
        assert len(dh_symbolic.compare_with_thesis(derived_table_3_1)) == 12


def test_printed_eq_3_20_follows_the_printed_a3_but_for_r31_and_r32():
    """The printed A3 has alpha3 = 90 deg; with it 10 of 12 entries of eq. 3.20 match and
    r31, r32 are misprinted (r32 repeats r33)."""
    derived = dh_symbolic.derive_t06(ALPHA3_AS_PRINTED_IN_A3)
    differences = dh_symbolic.compare_with_thesis(derived)
    assert sorted(differences) == [(2, 0), (2, 1)]
    assert differing_entries(derived) == [(2, 0), (2, 1)]      # the two agree
    printed = dh_symbolic.thesis_eq_3_20()
    assert printed[2, 1] == printed[2, 2]
