"""Loop subdivision (geolab.meshes.loop): counts, exact stencils, libigl and VTK, limit, creases.

What each peer really does (read from their sources and confirmed by the tests below):

* libigl's ``igl.loop`` uses Warren's β (3/16 for n = 3, 3/(8n) otherwise), ½, ½ for a boundary
  edge's new vertex and ¾, ⅛, ⅛ for an old boundary vertex (valence 2 included); it keeps the
  old vertices first, in their order.
* VTK's ``vtkLoopSubdivisionFilter`` (``pyvista.PolyData.subdivide(1, "loop")``) uses Loop's own
  β for n > 3 and 3/16 for n = 3 (where Loop's formula gives 3/16 too), the same boundary rules
  (checked on the meshes with boundary too), and returns float32 points: the comparison
  tolerance is float32's.
* trimesh's ``subdivide_loop`` (in the benchmark only) uses Loop's β on closed meshes.
"""

from fractions import Fraction

import numpy as np
import pytest
from bad_meshes import BAD_MESHES
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy.interpolate import BSpline
from scipy.spatial import cKDTree

import geolab
from geolab import (
    edges,
    euler_characteristic,
    grid_patch,
    icosahedron,
    icosphere,
    loop_beta,
    loop_limit_positions,
    loop_matrix,
    loop_subdivide,
    loop_subdivided_creases,
    octahedron,
    tetrahedron,
    torus,
)
from geolab.checks import mesh_scale

RNG_SEED = 0


def bipyramid(k):
    """Two apexes of valence k over a k-gon (ring vertices of valence 4), closed, outward."""
    t = 2 * np.pi * np.arange(k) / k
    V = np.vstack(
        [np.stack([np.cos(t), np.sin(t), np.zeros(k)], axis=1), [[0, 0, 1.2]], [[0, 0, -0.9]]]
    )
    i, j = np.arange(k), (np.arange(k) + 1) % k
    F = np.concatenate([np.stack([i, j, np.full(k, k)], 1), np.stack([j, i, np.full(k, k + 1)], 1)])
    return V, F.astype(np.int64)


def jitter(V, amount=0.05, seed=RNG_SEED):
    return V + amount * np.random.default_rng(seed).standard_normal(V.shape)


def hemisphere():
    """The faces of icosphere(2) with z > -0.2: a disc with a boundary loop."""
    V, F = icosphere(2)
    keep = V[F].mean(axis=1)[:, 2] > -0.2
    used = np.unique(F[keep])
    remap = np.full(len(V), -1)
    remap[used] = np.arange(used.size)
    return V[used], remap[F[keep]]


CLOSED = {
    "tetrahedron": tetrahedron,
    "octahedron": octahedron,
    "icosahedron": icosahedron,
    "icosphere2": lambda: icosphere(2),
    "bipyramid7": lambda: bipyramid(7),
    "bipyramid10": lambda: bipyramid(10),
    "torus": lambda: torus(1.0, 0.35, 8, 6),
}
OPEN = {
    "grid": lambda: grid_patch(4, 3),
    "hemisphere": hemisphere,
}
ALL = {**CLOSED, **OPEN}


# ---------------------------------------------------------------- counts and exact stencils


@pytest.mark.parametrize("name", sorted(ALL))
@pytest.mark.parametrize("steps", [1, 2])
def test_counts_and_euler_characteristic(name, steps):
    V, F = ALL[name]()
    V1, F1 = V, F
    for _ in range(steps):  # predicted level by level: #V + #E, 4 #F
        n_expected, f_expected = len(V1) + len(edges(F1)), 4 * len(F1)
        V1, F1 = loop_subdivide(V1, F1)
        assert (len(V1), len(F1)) == (n_expected, f_expected), name
    V2, F2 = loop_subdivide(V, F, steps=steps)
    np.testing.assert_allclose(V2, V1, rtol=0, atol=1e-14)
    assert np.array_equal(F2, F1)
    assert euler_characteristic(F2, len(V2)) == euler_characteristic(F, len(V))
    geolab.check_mesh(V2, F2)  # the split mesh is valid again


def faces_of_edge(F, a, b):
    """The faces that contain both a and b, found by a plain scan (independent of geolab.meshes.connectivity)."""
    return [f for f in F.tolist() if a in f and b in f]


def exact_row(F, n, i, rule_beta):
    """Old vertex i's stencil as Fractions, from a plain scan of the faces."""
    ring, boundary_nb = set(), []
    for a in range(n):
        if a == i:
            continue
        shared = faces_of_edge(F, i, a)
        if shared:
            ring.add(a)
            if len(shared) == 1:
                boundary_nb.append(a)
    if boundary_nb:
        return {i: Fraction(3, 4), **{a: Fraction(1, 8) for a in boundary_nb}}
    k = len(ring)
    beta = rule_beta(k)
    return {i: 1 - k * beta, **{a: beta for a in ring}}


def warren_beta(k):
    return Fraction(3, 16) if k == 3 else Fraction(3, 8 * k)


@pytest.mark.parametrize(
    "name",
    ["tetrahedron", "octahedron", "icosahedron", "bipyramid7", "bipyramid10", "grid", "hemisphere"],
)
def test_stencils_are_exact_fractions(name):
    V, F = ALL[name]()
    n = len(V)
    S, _F1 = loop_matrix(F, n)
    assert S.shape == (n + len(edges(F)), n) and S.format == "csr"
    S = S.toarray()
    for i in range(n):
        expected = exact_row(F, n, i, warren_beta)
        got = {j: S[i, j] for j in np.flatnonzero(S[i])}
        assert got == {j: float(w) for j, w in expected.items()}, (name, i, got)
        assert sum(expected.values()) == 1
    for e, (a, b) in enumerate(edges(F).tolist()):
        shared = faces_of_edge(F, a, b)
        if len(shared) == 2:
            c, d = (next(v for v in f if v not in (a, b)) for f in shared)
            expected = {a: Fraction(3, 8), b: Fraction(3, 8), c: Fraction(1, 8), d: Fraction(1, 8)}
        else:
            expected = {a: Fraction(1, 2), b: Fraction(1, 2)}
        row = S[n + e]
        got = {j: row[j] for j in np.flatnonzero(row)}
        assert got == {j: float(w) for j, w in expected.items()}, (name, e, got)


def test_the_notes_beta_and_loops_original():
    assert loop_beta(3) == float(Fraction(3, 16))
    for k in range(4, 13):
        assert loop_beta(k) == float(Fraction(3, 8 * k))
    n = np.arange(3, 11)
    assert np.array_equal(loop_beta(n), [float(warren_beta(int(k))) for k in n])
    original = (5 / 8 - (3 / 8 + np.cos(2 * np.pi / n) / 4) ** 2) / n
    np.testing.assert_allclose(loop_beta(n, rule="loop"), original, rtol=1e-15)
    # the two agree at n = 3 (3/16) and at the regular n = 6 (1/16), nowhere else in 3..10
    np.testing.assert_allclose(loop_beta(3, "loop"), 3 / 16, rtol=1e-15)
    np.testing.assert_allclose(loop_beta(6, "loop"), 1 / 16, rtol=1e-15)
    differ = np.abs(loop_beta(n) - loop_beta(n, "loop")) > 1e-6
    assert differ.tolist() == [k not in (3, 6) for k in n]


def test_loop_rule_rows_use_loops_beta():
    V, F = bipyramid(9)
    S, _ = loop_matrix(F, len(V), rule="loop")
    apex = 9
    beta = (5 / 8 - (3 / 8 + np.cos(2 * np.pi / 9) / 4) ** 2) / 9
    np.testing.assert_allclose(S[apex, :9].toarray().ravel(), beta, rtol=1e-14)
    np.testing.assert_allclose(S[apex, apex], 1 - 9 * beta, rtol=1e-14)


@pytest.mark.parametrize("rule", ["warren", "loop"])
def test_rows_sum_to_one_and_matrix_matches_the_direct_step(rule):
    for make in ALL.values():
        V, F = make()
        V = jitter(V)
        S, F1 = loop_matrix(F, len(V), rule=rule)
        np.testing.assert_allclose(np.asarray(S.sum(axis=1)).ravel(), 1.0, rtol=0, atol=4e-16)
        V1, F1b = loop_subdivide(V, F, rule=rule)
        assert np.array_equal(F1, F1b)
        np.testing.assert_allclose(S @ V, V1, rtol=0, atol=1e-15 * mesh_scale(V))
        assert np.all(S.data > 0)


# ---------------------------------------------------------------- against libigl and VTK


def match_by_nearest(V_ours, V_theirs, tol):
    """The index in V_theirs of each of our vertices, checked one-to-one and within tol."""
    dist, idx = cKDTree(V_theirs).query(V_ours)
    assert len(np.unique(idx)) == len(V_ours), "the matching must be one-to-one"
    return dist, idx


@pytest.mark.parametrize("name", sorted(ALL))
def test_against_libigl_vertex_by_vertex(name, igl):
    V, F = ALL[name]()
    V = jitter(V)
    tol = 1e-12 * mesh_scale(V)
    V1, F1 = loop_subdivide(V, F)
    Vi, Fi = igl.loop(V, F)
    assert Vi.shape == V1.shape and Fi.shape == F1.shape
    n = len(V)
    old = np.abs(V1[:n] - Vi[:n]).max()
    assert old <= tol, f"{name}: old vertices differ by {old:.3g} (tolerance {tol:.3g})"
    dist, idx = match_by_nearest(V1, Vi, tol)
    assert dist.max() <= tol, f"{name}: new vertices differ by {dist.max():.3g}"
    # and the same triangles, once renumbered
    ours = {tuple(sorted(f)) for f in idx[F1].tolist()}
    assert ours == {tuple(sorted(f)) for f in Fi.tolist()}
    # Warren's β, not Loop's: the other rule is visibly different where some n is not 3 or 6
    if name not in ("tetrahedron", "torus", "grid"):
        other = loop_subdivide(V, F, rule="loop")[0]
        assert np.abs(other[:n] - Vi[:n]).max() > 1e-4, "libigl should not use Loop's β"


def vtk_loop(V, F, pv):
    mesh = pv.PolyData.from_regular_faces(V, F).subdivide(1, "loop")
    return np.asarray(mesh.points, dtype=float), mesh.regular_faces


@pytest.mark.parametrize("name", sorted(ALL))
def test_against_vtk_with_loops_beta(name, pv):
    V, F = ALL[name]()
    V = jitter(V)
    tol = 2e-7 * mesh_scale(V)  # VTK hands back float32 points
    V1, F1 = loop_subdivide(V, F, rule="loop")
    Vv, Fv = vtk_loop(V, F, pv)
    assert Vv.shape == V1.shape and len(Fv) == len(F1)
    dist, idx = match_by_nearest(V1, Vv, tol)
    assert dist.max() <= tol, f"{name}: vertices differ by {dist.max():.3g} (tolerance {tol:.3g})"
    ours = {tuple(sorted(f)) for f in idx[F1].tolist()}
    assert ours == {tuple(sorted(f)) for f in Fv.tolist()}
    if name in ("icosahedron", "octahedron", "bipyramid7", "bipyramid10", "icosphere2"):
        warren = loop_subdivide(V, F)[0]
        assert np.abs(warren - Vv[idx]).max() > 1e-4, "VTK should not be using Warren's β"


# ---------------------------------------------------------------- limit positions


@pytest.mark.parametrize(
    "name", ["icosahedron", "bipyramid7", "tetrahedron", "grid", "hemisphere", "torus"]
)
@pytest.mark.parametrize("rule", ["warren", "loop"])
def test_steps_converge_to_the_limit_positions(name, rule):
    """v_k − v_∞ = λ^k (v_0 − v_∞): λ = 5/8 − nβ inside, ¼ on the boundary, for every vertex."""
    V, F = ALL[name]()
    V = jitter(V)
    n = len(V)
    L = loop_limit_positions(V, F, rule=rule)
    val = geolab.valence(F, n)
    boundary = geolab.boundary_vertices(F, n)
    lam = np.where(boundary, 0.25, 5 / 8 - val * loop_beta(np.maximum(val, 3), rule))
    tol = 1e-12 * mesh_scale(V)
    for k in range(1, 5):
        Vk, _ = loop_subdivide(V, F, steps=k, rule=rule)
        error = np.abs((Vk[:n] - L) - lam[:, None] ** k * (V - L)).max()
        assert error <= tol, f"{name}, {k} steps: off by {error:.3g} (tolerance {tol:.3g})"
    distance = np.linalg.norm(Vk[:n] - L, axis=1).max()
    start = np.linalg.norm(V - L, axis=1).max()
    assert distance <= lam.max() ** 4 * start + tol and distance < 0.1 * start


def test_regular_limit_weights():
    V, F = torus(1.0, 0.3, 8, 6)
    V = jitter(V)
    L = loop_limit_positions(V, F)
    A = geolab.adjacency_matrix(F, len(V))
    np.testing.assert_allclose(L, V / 2 + (A @ V) / 12, atol=1e-15 * mesh_scale(V))


# ---------------------------------------------------------------- creases


def torus_ring():
    """A torus and the closed edge loop of its outer equator, in order."""
    nu, nv = 10, 6
    V, F = torus(1.0, 0.4, nu, nv)
    ring = np.arange(nu) * nv
    return V, F, ring


def test_a_crease_loop_subdivides_as_a_cubic_bspline_curve():
    V, F, ring = torus_ring()
    V = jitter(V, 0.03)
    creases = np.stack([ring, np.roll(ring, -1)], axis=1)
    m = len(ring)

    def periodic_curve(P, spacing):
        # a closed cubic: the first 3 points again at the end; N_j centred at u = j · spacing
        Pw = np.vstack([P, P[:3]])
        knots = spacing * (np.arange(len(Pw) + 4) - 2.0)
        return BSpline(knots, Pw, 3)

    u = np.linspace(1, m, 200)  # inside every level's domain [spacing, (len(P) + 1) spacing]
    target = periodic_curve(V[ring], 1.0)(u)
    order, crease_now, n_level = ring, creases, len(V)
    for step in range(1, 3):
        Vk, _Fk = loop_subdivide(V, F, steps=step, creases=creases)
        # the polygon of this level: each crease (a, b) became (a, mid), (mid, b)
        F_prev = loop_subdivide(V, F, steps=step - 1)[1]
        crease_now = loop_subdivided_creases(crease_now, F_prev, n_level)
        n_level = len(loop_subdivide(V, F, steps=step)[0])
        order = crease_now[:, 0]
        curve = periodic_curve(Vk[order], 2.0**-step)
        error = np.abs(curve(u) - target).max()
        assert error <= 1e-12 * mesh_scale(V), f"{step} steps: crease curve moved by {error:.3g}"


def test_creases_stay_marked_through_steps_and_match_stepping_by_hand():
    V, F, ring = torus_ring()
    V = jitter(V, 0.03)
    creases = np.stack([ring, np.roll(ring, -1)], axis=1)[:6]  # an open crease: two darts
    V2, F2 = loop_subdivide(V, F, steps=2, creases=creases)
    S1, F1 = loop_matrix(F, len(V), creases=creases)
    c1 = loop_subdivided_creases(creases, F, len(V))
    S2, F2b = loop_matrix(F1, S1.shape[0], creases=c1)
    np.testing.assert_allclose(S2 @ (S1 @ V), V2, atol=1e-15 * mesh_scale(V))
    assert np.array_equal(F2, F2b)
    # without carrying the creases, the second step would be smooth and differ
    S2_smooth, _ = loop_matrix(F1, S1.shape[0])
    assert np.abs(S2_smooth @ (S1 @ V) - V2).max() > 1e-4


def test_dart_crease_and_corner_rules():
    V, F, ring = torus_ring()
    n = len(V)
    creases = np.stack([ring, np.roll(ring, -1)], axis=1)[:4]  # ring[0..4], darts at both ends
    corner = ring[2]
    extra = np.array([[corner, corner + 1]])  # a third crease edge at ring[2]: a corner
    S, _ = loop_matrix(F, n, creases=np.vstack([creases, extra]))
    smooth, _ = loop_matrix(F, n)
    S, smooth = S.toarray(), smooth.toarray()
    for dart in (ring[0], ring[4]):
        assert np.array_equal(S[dart], smooth[dart]), "a dart keeps the smooth rule"
    crease_vertex = ring[1]
    expected = np.zeros(n)
    expected[[crease_vertex, ring[0], ring[2]]] = [0.75, 0.125, 0.125]
    assert np.array_equal(S[crease_vertex], expected)
    expected = np.zeros(n)
    expected[corner] = 1.0
    assert np.array_equal(S[corner], expected), "a corner stays where it is"
    # the creased edges' new vertices are midpoints
    E = edges(F)
    for a, b in np.vstack([creases, extra]):
        e = int(np.flatnonzero((E == sorted((a, b))).all(axis=1))[0])
        row = np.zeros(n)
        row[[a, b]] = 0.5
        assert np.array_equal(S[n + e], row)


def test_boundary_edges_behave_as_creases():
    V, F = grid_patch(3, 3)
    B = geolab.boundary_edges(F)
    S0, _ = loop_matrix(F, len(V))
    S1, _ = loop_matrix(F, len(V), creases=B[:, ::-1])
    assert (S0 != S1).nnz == 0
    corner = 3  # the grid corner of valence 2
    assert geolab.valence(F, len(V))[corner] == 2
    row = S0[corner].toarray().ravel()
    assert row[corner] == 0.75 and sorted(row[row > 0].tolist()) == [0.125, 0.125, 0.75]


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize("V, F, name, words", BAD_MESHES)
def test_bad_meshes_are_refused(V, F, name, words):
    for call in (
        lambda: loop_subdivide(V, F),
        lambda: loop_limit_positions(V, F),
        lambda: loop_subdivide(V, F, steps=0),
    ):
        with pytest.raises(ValueError) as info:
            call()
        assert str(info.value).startswith(name) and words in str(info.value), str(info.value)
    if name == "F":
        with pytest.raises(ValueError, match=words):
            loop_matrix(np.asarray(F), len(V))


def test_bad_arguments_are_refused_by_name():
    V, F = octahedron()
    cases = [
        (lambda: loop_subdivide(V, F, rule="catmull"), "rule"),
        (lambda: loop_matrix(F, 6, rule=None), "rule"),
        (lambda: loop_limit_positions(V, F, rule="Loop"), "rule"),
        (lambda: loop_beta(4, rule="butterfly"), "rule"),
        (lambda: loop_subdivide(V, F, steps=-1), "steps"),
        (lambda: loop_subdivide(V, F, steps=1.5), "steps"),
        (lambda: loop_subdivide(V, F, steps=True), "steps"),
        (lambda: loop_subdivide(V, F, steps="2"), "steps"),
        (lambda: loop_subdivide(V, F, creases=[[0, 1]]), "creases"),  # 0-1 is no edge
        (lambda: loop_subdivide(V, F, creases=[0, 2]), "creases"),
        (lambda: loop_subdivide(V, F, creases=[[0, 9]]), "creases"),
        (lambda: loop_subdivide(V, F, creases=[[0.5, 2]]), "creases"),
        (lambda: loop_matrix(F, 6, creases=[[0, 1]]), "creases"),
        (lambda: loop_subdivided_creases([[0, 1]], F, 6), "creases"),
        (lambda: loop_matrix(F, 5), "F"),
        (lambda: loop_matrix(F, 7), "n_vertices"),
        (lambda: loop_matrix(F, 2.5), "n_vertices"),
        (lambda: loop_beta(2), "n"),
        (lambda: loop_beta(4.5), "n"),
        (lambda: loop_beta("six"), "n"),
    ]
    for call, name in cases:
        with pytest.raises(ValueError) as info:
            call()
        assert str(info.value).startswith(name), (name, str(info.value))
    # the same calls with valid arguments work
    assert loop_subdivide(V, F, creases=[[0, 2]], steps=2)[0].shape == (66, 3)
    assert loop_subdivide(V, F, steps=0)[0].shape == V.shape
    assert loop_subdivided_creases(np.zeros((0, 2), int), F, 6).shape == (0, 2)


# ---------------------------------------------------------------- properties


@st.composite
def meshes(draw):
    """A valid mesh: a generated one or a connected patch of one, jittered and moved."""
    V, F = draw(
        st.sampled_from(
            [icosphere(1), grid_patch(4, 3), torus(1, 0.3, 6, 5), bipyramid(5), tetrahedron()]
        )
    )
    keep = draw(st.integers(1, len(F)))
    seed = draw(st.integers(0, 10_000))
    if keep < len(F):  # the faces nearest a random face's centre: usually a disc
        C = V[F].mean(axis=1)
        rng = np.random.default_rng(seed)
        near = np.argsort(np.linalg.norm(C - C[rng.integers(len(F))], axis=1))[:keep]
        used = np.unique(F[near])
        remap = np.full(len(V), -1)
        remap[used] = np.arange(used.size)
        V, F = V[used], remap[F[near]]
    return jitter(V, 0.02, seed), F


@given(meshes(), st.sampled_from(["warren", "loop"]), st.integers(0, 10_000))
def test_properties_on_random_meshes(mesh, rule, seed):
    V, F = mesh
    try:
        geolab.check_mesh(V, F)
    except ValueError as exc:  # a patch may pinch a vertex; refused by name
        assert "bowtie" in str(exc)
        assume(False)  # not counted as a checked example (hypothesis fails if most are)
    n = len(V)
    S, F1 = loop_matrix(F, n, rule=rule)
    assert S.shape == (n + len(edges(F)), n) and F1.shape == (4 * len(F), 3)
    np.testing.assert_allclose(np.asarray(S.sum(axis=1)).ravel(), 1.0, atol=4e-16)
    assert euler_characteristic(F1, S.shape[0]) == euler_characteristic(F, n)
    rng = np.random.default_rng(seed)
    A, t = rng.standard_normal((3, 3)), rng.standard_normal(3)
    V1 = loop_subdivide(V, F, rule=rule)[0]
    moved = loop_subdivide(V @ A + t, F, rule=rule)[0]
    np.testing.assert_allclose(moved, V1 @ A + t, atol=1e-12 * (1 + np.abs(V1 @ A + t).max()))
    np.testing.assert_allclose(S @ V, V1, atol=1e-14)
    # every weight against the plain-scan reference (exact fractions for Warren's β)
    np.testing.assert_allclose(S.toarray(), reference_matrix(F, n, rule), rtol=0, atol=1e-15)


def reference_matrix(F, n, rule):
    """One Loop step's matrix from the notes' stencils, by a plain scan of the faces (no
    geolab.meshes): exact fractions for Warren's β, floats for Loop's (it has a cosine). The
    new vertices are numbered in the lexicographic order of their edges."""
    faces_of = {}
    for tri in F.tolist():
        for c in range(3):
            a, b = sorted((tri[c], tri[(c + 1) % 3]))
            faces_of.setdefault((a, b), []).append(tri[(c + 2) % 3])
    E = sorted(faces_of)
    if rule == "warren":
        beta = warren_beta
    else:

        def beta(k):
            return (5 / 8 - (3 / 8 + np.cos(2 * np.pi / k) / 4) ** 2) / k

    S = [[0] * n for _ in range(n + len(E))]
    ring = {i: set() for i in range(n)}
    boundary = {i: [] for i in range(n)}
    for (a, b), opposite in faces_of.items():
        ring[a].add(b)
        ring[b].add(a)
        if len(opposite) == 1:
            boundary[a].append(b)
            boundary[b].append(a)
    for i in range(n):
        if boundary[i]:
            S[i][i] = Fraction(3, 4)
            for a in boundary[i]:
                S[i][a] = Fraction(1, 8)
        else:
            k = len(ring[i])
            S[i][i] = 1 - k * beta(k)
            for a in ring[i]:
                S[i][a] = beta(k)
    for e, (a, b) in enumerate(E):
        opposite = faces_of[(a, b)]
        if len(opposite) == 1:
            S[n + e][a] = S[n + e][b] = Fraction(1, 2)
        else:
            S[n + e][a] = S[n + e][b] = Fraction(3, 8)
            for c in opposite:
                S[n + e][c] = Fraction(1, 8)
    return np.array([[float(w) for w in row] for row in S])


def test_flat_exports():
    # (their doctests run once, in tests/test_doctests.py)
    for name in (
        "loop_beta",
        "loop_matrix",
        "loop_subdivide",
        "loop_limit_positions",
        "loop_subdivided_creases",
        "half_edge_topology",
    ):
        assert name in geolab.__all__ and hasattr(geolab, name)
