"""Random tensor-product control nets for the property tests of B-spline and NURBS surfaces."""

import numpy as np
from hypothesis import strategies as st

from geolab import clamped_knots, uniform_knots


def knot_vector(rng, kind, n_points, p):
    """Knots for ``n_points`` control points of degree p: "clamped", "uniform" or "random"
    (increasing, with random gaps)."""
    if kind == "clamped":
        return clamped_knots(n_points, p)
    if kind == "uniform":
        return uniform_knots(n_points + p)
    return np.cumsum(np.r_[0, rng.uniform(0.3, 2.0, n_points + p)])


@st.composite
def nets(draw, dim=3, min_p=0):
    """(P, p, q, knots_u, knots_v): a random net on clamped, uniform or random knots, of
    degree p >= ``min_p`` in u (up to 3) and 1 <= q <= 3 in v."""
    p, q = draw(st.integers(min_p, 3)), draw(st.integers(1, 3))
    n1, m1 = draw(st.integers(p + 1, p + 4)), draw(st.integers(q + 1, q + 4))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    kinds = st.sampled_from(["clamped", "uniform", "random"])
    ku = knot_vector(rng, draw(kinds), n1, p)
    kv = knot_vector(rng, draw(kinds), m1, q)
    return rng.uniform(-3, 3, (n1, m1, dim)), p, q, ku, kv


def grid(S, nu=9, nv=11):
    """nu × nv parameters spanning the surface's domain."""
    return np.linspace(*S.domain_u, nu), np.linspace(*S.domain_v, nv)
