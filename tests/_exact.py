"""The exact reference of the accuracy tests (and of benchmarks/bench_bspline_curve.py): de Boor's
algorithm in rational arithmetic, so that no round-off enters the value compared against."""

from fractions import Fraction


def exact_de_boor(t, Q, q, u):
    """C(u) exactly (a list of Fractions) for a float u on the trimmed domain, from the knots t
    and the control points Q (rows) of degree q, all given as Fractions.

    The span is the last non-empty interval [t_j, t_{j+1}) with t_j <= u (inside the trimmed
    domain), so a knot takes the piece on its right and the domain's end the piece on its left,
    as geolab and scipy do.
    """
    x = Fraction(float(u))
    k = len(t) - 1
    j = max(s for s in range(q, k - q) if t[s] < t[s + 1] and (t[s] <= x or s == q))
    d = [list(Q[j - q + r]) for r in range(q + 1)]
    for level in range(1, q + 1):
        for r in range(q, level - 1, -1):
            i = j - q + r
            a = (x - t[i]) / (t[i + q + 1 - level] - t[i])
            d[r] = [(1 - a) * c0 + a * c1 for c0, c1 in zip(d[r - 1], d[r])]
    return d[q]
