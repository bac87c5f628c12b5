"""Symbolic derivation of T_0^6 (thesis eq. 3.19-3.20) from the D-H table, with sympy.

The closed form is derived from the table, never transcribed. The thesis's printed
eq. 3.20 is transcribed separately (THESIS_EQ_3_20) only to compare it with the
derivation; docs/kinematics.md records what the comparison finds.
"""
import sympy

#: Table 3.1 as printed: alpha_i in degrees; a1..a4 and d6 symbolic, d1..d5 zero.
TABLE_3_1_ALPHA_DEG = (90, 0, 0, 90, -90, 0)


def symbols():
    c = sympy.symbols("c1:7")
    s = sympy.symbols("s1:7")
    a = sympy.symbols("a1:5")
    d = sympy.symbols("d1:7")
    return c, s, a, d


def dh_matrix(c, s, d, a, alpha_deg):
    """A_i of eq. 3.18 with c = cos(theta_i), s = sin(theta_i) as plain symbols."""
    ca = sympy.cos(sympy.rad(alpha_deg))
    sa = sympy.sin(sympy.rad(alpha_deg))
    return sympy.Matrix([
        [c, -s * ca, s * sa, a * c],
        [s, c * ca, -c * sa, a * s],
        [0, sa, ca, d],
        [0, 0, 0, 1],
    ])


def derive_t06(alpha_deg=TABLE_3_1_ALPHA_DEG, d_nonzero=(6,), a_nonzero=(1, 2, 3, 4)):
    """T_0^6 = A1...A6 for the given alphas; d_i, a_i symbolic where listed, else 0."""
    c, s, a, d = symbols()
    product = sympy.eye(4)
    for i in range(6):
        a_i = a[i] if (i + 1) in a_nonzero else 0
        d_i = d[i] if (i + 1) in d_nonzero else 0
        product = product * dh_matrix(c[i], s[i], d_i, a_i, alpha_deg[i])
    return product.applyfunc(sympy.expand)


#: Eq. 3.20 as printed in the thesis (section 3.4.3). The printed matrix labels all
#: three translations d_x; they are d_x, d_y, d_z in the list that follows it.
THESIS_EQ_3_20 = {
    (0, 0): "c6*(c5*(c4*(c1*c2*c3 - c1*s2*s3) + s1*s4) + s5*(c1*c2*s3 + c1*c3*s2))"
            " - s6*(s4*(c1*c2*c3 - c1*s2*s3) - c4*s1)",
    (1, 0): "c6*(c5*(c4*(c2*c3*s1 - s1*s2*s3) - c1*s4) + s5*(c2*s1*s3 + c3*s1*s2))"
            " - s6*(c1*c4 + s4*(c2*c3*s1 - s1*s2*s3))",
    (2, 0): "s4*s6*(c2*s3 + c3*s2)",
    (0, 1): "-c6*(s4*(c1*c2*c3 - c1*s2*s3) - c4*s1)"
            " - s6*(c5*(c4*(c1*c2*c3 - c1*s2*s3) + s1*s4) + s5*(c1*c2*s3 + c1*c3*s2))",
    (1, 1): "-c6*(c1*c4 + s4*(c2*c3*s1 - s1*s2*s3))"
            " - s6*(c5*(c4*(c2*c3*s1 - s1*s2*s3) - c1*s4) + s5*(c2*s1*s3 + c3*s1*s2))",
    (2, 1): "-c5*(c2*c3 - s2*s3) - c4*s5*(c2*s3 + c3*s2)",
    (0, 2): "c5*(c1*c2*s3 + c1*c3*s2) - s5*(c4*(c1*c2*c3 - c1*s2*s3) + s1*s4)",
    (1, 2): "c5*(c2*s1*s3 + c3*s1*s2) - s5*(c4*(c2*c3*s1 - s1*s2*s3) - c1*s4)",
    (2, 2): "-c5*(c2*c3 - s2*s3) - c4*s5*(c2*s3 + c3*s2)",
    (0, 3): "a1*c1 - d6*(s5*(c4*(c1*c2*c3 - c1*s2*s3) + s1*s4) - c5*(c1*c2*s3 + c1*c3*s2))"
            " + a4*c4*(c1*c2*c3 - c1*s2*s3) + a2*c1*c2 + a4*s1*s4 - a3*c1*s2*s3"
            " + a3*c1*c2*c3",
    (1, 3): "a1*s1 - d6*(s5*(c4*(c2*c3*s1 - s1*s2*s3) - c1*s4) - c5*(c2*s1*s3 + c3*s1*s2))"
            " + a4*c4*(c2*c3*s1 - s1*s2*s3) + a2*c2*s1 - a4*c1*s4 - a3*s1*s2*s3"
            " + a3*c2*c3*s1",
    (2, 3): "a2*s2 - d6*(c5*(c2*c3 - s2*s3) + c4*s5*(c2*s3 + c3*s2))"
            " + a3*c2*s3 + a3*c3*s2 + a4*c4*(c2*s3 + c3*s2)",
}


def thesis_eq_3_20():
    """The printed eq. 3.20 as a sympy Matrix (bottom row 0 0 0 1)."""
    c, s, a, d = symbols()
    names = {str(x): x for x in c + s + a + d}
    matrix = sympy.zeros(4, 4)
    matrix[3, 3] = 1
    for (row, col), text in THESIS_EQ_3_20.items():
        matrix[row, col] = sympy.expand(sympy.sympify(text, locals=names))
    return matrix


def in_angles(expression):
    """c_i, s_i written back as cos(theta_i), sin(theta_i) and simplified, so that sums
    such as theta2 + theta3 + theta4 of the parallel pitch axes show."""
    c, s, _, _ = symbols()
    theta = sympy.symbols("theta1:7")
    to_angles = {c[i]: sympy.cos(theta[i]) for i in range(6)}
    to_angles.update({s[i]: sympy.sin(theta[i]) for i in range(6)})
    return sympy.simplify(expression.subs(to_angles))


def compare_with_thesis(derived):
    """Entries where the printed eq. 3.20 differs from `derived`: {(row, col): difference}.

    Both sides are reduced with the identities c_i^2 + s_i^2 = 1 before comparing, so
    a difference reported here is a real one, not a different way of writing the same.
    """
    printed = thesis_eq_3_20()
    differences = {}
    for row in range(3):
        for col in range(4):
            delta = in_angles(derived[row, col] - printed[row, col])
            if delta != 0:
                differences[(row, col)] = delta
    return differences


def main():
    """Prints the closed-form T_0^6 of Table 3.1 and how it compares with eq. 3.20."""
    labels = ("r11 r12 r13 dx".split(), "r21 r22 r23 dy".split(), "r31 r32 r33 dz".split())
    for title, alphas in (("Table 3.1 as printed (alpha3 = 0)", TABLE_3_1_ALPHA_DEG),
                          ("Table 3.1 with alpha3 = 90 deg, as the printed A3 has it",
                           (90, 0, 90, 90, -90, 0))):
        derived = derive_t06(alphas)
        print("# T_0^6 derived from %s" % title)
        for row in range(3):
            for col in range(4):
                print("%s = %s" % (labels[row][col], in_angles(derived[row, col])))
        differences = compare_with_thesis(derived)
        print("# differences from the printed eq. 3.20: %d of 12 entries" % len(differences))
        for (row, col), delta in sorted(differences.items()):
            print("#   %s: derived - printed = %s" % (labels[row][col], delta))
        print()


if __name__ == "__main__":
    main()
