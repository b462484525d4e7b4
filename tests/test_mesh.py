"""The mesh core: connectivity (geolab.meshes.connectivity), the mesh checks, the generated meshes.

Cross-checks are against libigl and trimesh, which build their own connectivity; property tests
draw random valid meshes (connected patches of an icosphere and of a grid).
"""

import inspect

import numpy as np
import pytest
from _counting import count_calls
from bad_meshes import BAD_MESHES
from hypothesis import assume, given
from hypothesis import strategies as st

import geolab
from geolab.checks import check_mesh
from geolab.meshes import connectivity as gm
from geolab.meshes.primitives import (
    grid_patch,
    icosahedron,
    icosphere,
    octahedron,
    tetrahedron,
    torus,
)

GENERATORS = {
    "tetrahedron": (tetrahedron, 2),
    "octahedron": (octahedron, 2),
    "icosahedron": (icosahedron, 2),
    "icosphere2": (lambda: icosphere(2), 2),
    "grid": (lambda: grid_patch(5, 3), 1),
    "torus": (lambda: torus(1.0, 0.3, 12, 8), 0),
}


def signed_volume(V, F):
    return np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6


@pytest.mark.parametrize("name", sorted(GENERATORS))
def test_generators_are_valid_and_have_the_expected_topology(name):
    make, chi = GENERATORS[name]
    V, F = make()
    V1, F1 = check_mesh(V, F)
    assert V1.dtype == np.float64 and F1.dtype == np.int64
    assert gm.euler_characteristic(F, len(V)) == chi
    if chi != 1:  # closed: outward orientation gives a positive volume
        assert signed_volume(V, F) > 0, "faces must run counter-clockwise seen from outside"


def test_platonic_solids_are_regular_and_icosphere_counts():
    for make, n in ((tetrahedron, 3), (octahedron, 4), (icosahedron, 5)):
        V, F = make()
        np.testing.assert_allclose(np.linalg.norm(V, axis=1), 1.0, atol=1e-15)
        E = gm.edges(F)
        lengths = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
        np.testing.assert_allclose(lengths, lengths[0], rtol=1e-14)
        assert set(gm.valence(F, len(V)).tolist()) == {n}
    for n in range(4):
        V, F = icosphere(n, radius=2.5)
        assert (len(V), len(F), len(gm.edges(F))) == (10 * 4**n + 2, 20 * 4**n, 30 * 4**n)
        np.testing.assert_allclose(np.linalg.norm(V, axis=1), 2.5, rtol=1e-14)
        assert np.bincount(gm.valence(F, len(V)))[5] == 12


def test_edges_and_topology_against_trimesh(trimesh):
    V, F = torus(1.0, 0.4, 9, 7)
    E, FE, EF = gm.edge_topology(F)
    tm = trimesh.Trimesh(V, F, process=False)
    ref = np.unique(np.sort(tm.edges_unique, axis=1), axis=0)
    np.testing.assert_array_equal(E, ref)
    # every face edge points at an edge with the right end points, and that edge lists the face
    tails, heads = F.reshape(-1), F[:, [1, 2, 0]].reshape(-1)
    ends = E[FE.reshape(-1)]
    np.testing.assert_array_equal(ends, np.sort(np.stack([tails, heads], 1), axis=1))
    faces = np.repeat(np.arange(len(F)), 3)
    assert np.all((EF[FE.reshape(-1), 0] == faces) | (EF[FE.reshape(-1), 1] == faces))
    assert np.all(EF >= 0)  # closed: two faces on every edge


def test_adjacency_and_valence_against_libigl(igl):
    V, F = grid_patch(4, 3)
    A = gm.adjacency_matrix(F, len(V))
    ref = igl.adjacency_matrix(F)
    np.testing.assert_array_equal(A.toarray(), (ref.toarray() != 0).astype(float))
    np.testing.assert_array_equal(gm.valence(F, len(V)), np.asarray((ref != 0).sum(axis=1)).ravel())
    indptr, indices = gm.one_rings(F, len(V))
    for i in (0, 7, len(V) - 1):
        assert set(indices[indptr[i] : indptr[i + 1]].tolist()) == set(
            np.flatnonzero(ref[[i]].toarray()).tolist()
        )


def test_boundary_of_a_grid_and_an_annulus(igl):
    V, F = grid_patch(4, 3)
    loops = gm.boundary_loops(F)
    assert len(loops) == 1
    loop = loops[0]
    ref = np.asarray(igl.boundary_loop(F))
    assert len(loop) == len(ref) == 2 * (4 + 3)
    # the same cycle as libigl's, up to the starting point (and libigl may run it either way)
    start = int(np.flatnonzero(ref == loop[0])[0])
    rolled = np.roll(ref, -start)
    assert np.array_equal(rolled, loop) or np.array_equal(np.roll(rolled[::-1], 1), loop)
    # the mesh is on the left: each boundary edge runs as its face does
    B = gm.boundary_edges(F)
    face_dir = set(map(tuple, np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]).tolist()))
    assert all(tuple(e) in face_dir for e in B.tolist())
    assert set(zip(loop.tolist(), np.roll(loop, -1).tolist())) == set(map(tuple, B.tolist()))
    # an annulus: a grid with its middle square removed has two boundary loops
    V, F = grid_patch(3, 3)
    keep = np.ones(len(F), bool)
    keep[[4, 13]] = False  # both triangles of the centre square
    F2 = F[keep]
    loops = gm.boundary_loops(F2)
    assert sorted(len(x) for x in loops) == [4, 12]
    assert gm.euler_characteristic(F2, len(V)) == 0
    assert gm.boundary_loops(icosahedron()[1]) == []
    assert gm.boundary_vertices(F2, len(V)).sum() == 16


@st.composite
def patches(draw):
    """A connected, valid patch: faces of an icosphere or a grid reached by growing from a seed."""
    V, F = draw(st.sampled_from([icosphere(1), grid_patch(5, 4), torus(1, 0.3, 6, 5)]))
    n_faces = draw(st.integers(1, len(F)))
    seed = draw(st.integers(0, len(F) - 1))
    _, FE, EF = gm.edge_topology(F)
    chosen = np.zeros(len(F), bool)
    chosen[seed] = True
    for _ in range(n_faces):  # grow by whole rings of neighbours until big enough
        nb = EF[FE[chosen].ravel()].ravel()
        nb = nb[nb >= 0]
        new = chosen.copy()
        new[nb] = True
        if new.sum() > n_faces or new.sum() == chosen.sum():
            break
        chosen = new
    Fp = F[chosen]
    used = np.unique(Fp)
    remap = np.full(len(V), -1)
    remap[used] = np.arange(used.size)
    return V[used], remap[Fp]


@given(mesh=patches())
def test_counts_agree_on_random_patches(trimesh, mesh):
    V, Fp = mesh
    try:
        V, Fp = check_mesh(V, Fp)
    except ValueError as exc:  # growing rings can pinch a vertex: a bowtie, refused by name
        assert "bowtie" in str(exc)
        assume(False)  # not counted as a checked example
    n = len(V)
    E, _FE, EF = gm.edge_topology(Fp)
    assert gm.valence(Fp, n).sum() == 2 * len(E)
    interior = EF[:, 1] >= 0
    assert 3 * len(Fp) == 2 * interior.sum() + (~interior).sum()
    assert len(gm.boundary_edges(Fp)) == (~interior).sum()
    assert sum(len(x) for x in gm.boundary_loops(Fp)) == (~interior).sum()
    tm = trimesh.Trimesh(V, Fp, process=False)
    assert len(E) == len(tm.edges_unique)
    assert gm.vertex_face_counts(Fp, n).sum() == 3 * len(Fp)


@pytest.mark.parametrize("V, F, name, words", BAD_MESHES)
def test_bad_meshes_are_refused_by_name(V, F, name, words):
    with pytest.raises(ValueError) as info:
        check_mesh(V, np.asarray(F))
    message = str(info.value)
    assert message.startswith(name), message
    assert words in message, message


def test_offending_face_and_edge_are_named():
    with pytest.raises(ValueError, match=r"non-manifold edge \(0, 1\).*\[0, 1, 2\]"):
        check_mesh(np.zeros((5, 3)), np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]]))
    with pytest.raises(ValueError, match=r"F\[2\] = \[2, 1, 0\] duplicates F\[0\]"):
        check_mesh(np.zeros((4, 3)), np.array([[0, 1, 2], [3, 0, 1], [2, 1, 0]]))
    with pytest.raises(ValueError, match=r"faces \[0, 1\].*0 -> 1"):
        check_mesh(np.zeros((4, 3)), np.array([[0, 1, 2], [0, 1, 3]]))


def test_generator_arguments_are_checked():
    for call, name in (
        (lambda: icosphere(-1), "n"),
        (lambda: icosphere(1, 0), "radius"),
        (lambda: grid_patch(0, 2), "nx"),
        (lambda: torus(1, 2), "r"),
        (lambda: torus(1, 0.2, 2, 8), "nu"),
    ):
        with pytest.raises(ValueError, match=rf"^{name}\b"):
            call()


def test_flat_exports():
    for name in (
        "edges",
        "boundary_loops",
        "valence",
        "adjacency_matrix",
        "icosphere",
        "check_mesh",
        "euler_characteristic",
    ):
        assert hasattr(geolab, name)


def _cone(k, apex_height=1.0, offset=0.0):
    """A closed cone: an apex of valence k over a k-gon, closed by a second apex below."""
    t = 2 * np.pi * np.arange(k) / k
    V = (
        np.vstack(
            [
                np.column_stack([np.cos(t), np.sin(t), np.zeros(k)]),
                [[0, 0, apex_height]],
                [[0, 0, -0.5]],
            ]
        )
        + offset
    )
    i, j = np.arange(k), (np.arange(k) + 1) % k
    F = np.vstack(
        [np.column_stack([i, j, np.full(k, k)]), np.column_stack([j, i, np.full(k, k + 1)])]
    )
    return V, F


@pytest.mark.parametrize("k", [5, 70])  # 70 faces at a vertex: the pointer-jumping path
def test_bowties_are_found_at_any_valence(k):
    V, F = _cone(k)
    check_mesh(V, F)  # one cone is valid
    # a second cone sharing the first one's apex k: two closed fans meet there
    V2, F2 = _cone(k, offset=3.0)
    remap = np.concatenate([len(V) + np.arange(k), [k, len(V) + k]])
    V2, F2 = np.vstack([V, V2[:k], V2[k + 1 :]]), np.vstack([F, remap[F2]])
    with pytest.raises(ValueError, match=rf"bowtie \(non-manifold\) vertex {k}: 2 separate"):
        check_mesh(V2, F2)
    # the second cone opened (its lower apex's faces removed): a closed fan and an open one
    V3, F3 = V2[: len(V) + k], F2[: len(F) + k]
    with pytest.raises(ValueError, match=rf"bowtie \(non-manifold\) vertex {k}: 2 separate"):
        check_mesh(V3, F3)


# -- validation once, at one level (issue 15) ---------------------------------------------------


def _mesh_functions():
    """Every public function of geolab.meshes that takes a mesh, called on (V, F): (name, call,
    what it is given). ``given`` is "VF" (V and F), "Fn" (F and the vertex count) or "F"."""
    from geolab import meshes as gms

    VF = {
        name: (lambda f: lambda V, F: f(V, F))(getattr(gms, name))
        for name in (
            "cotangent_laplacian",
            "cotangent_weights",
            "differential_coordinates",
            "face_normals",
            "vertex_normals",
            "loop_subdivide",
            "loop_limit_positions",
            "signed_volume",
        )
    }
    VF["LaplacianEditor"] = lambda V, F: gms.LaplacianEditor(V, F, [0])
    # every function of connectivity takes F, and the vertex count if it has an n_vertices
    connectivity = {
        name: "n_vertices" in inspect.signature(getattr(gms, name)).parameters
        for name in gms.connectivity.__all__
    }
    Fn = {
        name: (lambda f: lambda V, F: f(F, len(V)))(getattr(gms, name))
        for name in [n for n, counted in connectivity.items() if counted]
        + ["uniform_laplacian", "loop_matrix"]
    }
    Fn["select_rings"] = lambda V, F: gms.select_rings(F, [0], 1, len(V))
    Fn["region_boundary"] = lambda V, F: gms.region_boundary(F, [0], len(V))
    only_F = {
        name: (lambda f: lambda V, F: f(F))(getattr(gms, name))
        for name in [n for n, counted in connectivity.items() if not counted]
    }
    return (
        [(n, c, "VF") for n, c in VF.items()]
        + [(n, c, "Fn") for n, c in Fn.items()]
        + [(n, c, "F") for n, c in only_F.items()]
    )


def _applicable(given, V, F, name, words):
    """(applies, the argument the message must name) for a function given ``given``."""
    if name == "V" and given != "VF" and words != "belongs to no face":
        return False, name  # the function is not given V
    if name == "V" and given == "F":
        return False, name  # without a count, F.max() + 1 vertices are all used
    if given == "F" and words == "missing vertex" and np.min(F) >= 0:
        return False, name  # without a count, every index up to F.max() is one
    if name == "V" and given == "Fn":
        return True, "n_vertices"  # the count stands in for V and is named
    return True, name


MESH_CASES = [
    (fname, call, V, F, named, words)
    for fname, call, given in _mesh_functions()
    for V, F, name, words in BAD_MESHES
    for ok, named in [_applicable(given, V, F, name, words)]
    if ok
]


@pytest.mark.parametrize(
    "fname, call, V, F, name, words", MESH_CASES, ids=[f"{c[0]}-{c[5]}" for c in MESH_CASES]
)
def test_every_mesh_function_refuses_every_bad_mesh_by_name(fname, call, V, F, name, words):
    with pytest.raises(ValueError) as info:
        call(V, np.asarray(F))
    message = str(info.value)
    assert message.startswith(name), (fname, message)
    assert words in message, (fname, message)


def test_the_cases_of_issue_15():
    with pytest.raises(ValueError, match=r"^F must hold integer vertex indices.*2\.7"):
        gm.edges([[0, 1, 2.7]])  # once truncated to [0, 1, 2]
    assert gm.edges([[0, 1, 2.0]]).tolist() == [[0, 1], [0, 2], [1, 2]]  # integral: fine
    with pytest.raises(ValueError, match=r"^F\[0\] = \[0, 1, 5\] refers to a missing vertex"):
        gm.valence([[0, 1, 5]], 3)  # once 6 values
    with pytest.raises(ValueError, match=r"^F\[0\] = \[0, 1, 5\] refers to a missing vertex"):
        gm.boundary_vertices([[0, 1, 5]], 3)  # once a bare IndexError
    bowtie = np.array([[0, 1, 2], [0, 3, 4]])
    with pytest.raises(ValueError, match="^F has a bowtie"):
        gm.boundary_loops(bowtie)  # once [0, 1, 3, 2, 4], not a loop
    misoriented = np.array([[0, 1, 2], [0, 1, 3]])
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]])
    for F, words in ((bowtie, "bowtie"), (misoriented, "inconsistently oriented")):
        n = int(F.max()) + 1
        with pytest.raises(ValueError, match=f"^F .*{words}"):
            geolab.cotangent_laplacian(V[:n], F)
        with pytest.raises(ValueError, match=f"^F .*{words}"):
            geolab.uniform_laplacian(F, n)  # once accepted both


def test_a_topology_is_reused_and_checked_against_its_faces(igl):
    V, F = torus(1.0, 0.4, 12, 8)
    t = geolab.check_mesh_topology(F, len(V))
    assert isinstance(t, geolab.MeshTopology) and not t.E.flags.writeable
    counts, stop = count_calls(["sort_edges"])
    try:
        with_t = [
            gm.edges(F, topology=t),
            gm.valence(F, len(V), topology=t),
            gm.adjacency_matrix(F, len(V), topology=t).toarray(),
            geolab.uniform_laplacian(F, len(V), topology=t).toarray(),
            geolab.cotangent_laplacian(V, F, topology=t).toarray(),
            geolab.region_boundary(F, [0], len(V), topology=t),
        ]
        sorted_with_t = counts["sort_edges"]
        without = [
            gm.edges(F),
            gm.valence(F, len(V)),
            gm.adjacency_matrix(F, len(V)).toarray(),
            geolab.uniform_laplacian(F, len(V)).toarray(),
            geolab.cotangent_laplacian(V, F).toarray(),
            geolab.region_boundary(F, [0], len(V)),
        ]
    finally:
        stop()
    assert sorted_with_t == 0, "a function given topology= sorted the edges again"
    assert counts["sort_edges"] == len(without)  # one sort a call, not more
    for a, b in zip(with_t, without):
        assert np.array_equal(a, b)
    # against libigl's edges (independent of the sort)
    E_igl = np.sort(igl.edges(F), axis=1)
    assert np.array_equal(gm.edges(F, topology=t), E_igl[np.lexsort(E_igl.T[::-1])])
    F_other = F[::-1].copy()
    with pytest.raises(ValueError, match="^topology belongs to other faces than F"):
        gm.edges(F_other, topology=t)
    with pytest.raises(ValueError, match="^topology belongs to a mesh of"):
        gm.valence(F, len(V) + 1, topology=t)
    with pytest.raises(ValueError, match="^topology must be the MeshTopology"):
        gm.edges(F, topology=gm.half_edge_topology(F))
