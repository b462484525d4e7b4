"""Fair grading of exercises 01-05 (issue 16): crafted submissions, graded in real kernels.

Every submission is the committed student copy with the solution's answer cells filled in
(read from solutions/, so nothing drifts), and one answer changed:

* **routes to forbidden work** -- each reaches a function the exercise forbids by a way a
  syntax scan cannot see or used to miss: a name built at run time with ``__import__`` and
  ``getattr``, ``importlib.import_module``, ``sys.modules``, ``vars``, ``eval``, ``exec``, a
  cell with a ``%time`` magic, a scratch cell's ``globals()["_gq"] = geolab.grid_quads``, a
  private helper of geolab's module (``geolab.splines.basis``), scipy's ``BSpline`` (its
  ``basis_element`` and ``BSpline(t, c, k)(u)``). The part whose answer does it gets 0, the
  reason says which function, and the other parts keep their points;
* **right answers in another form** -- ``Fraction``, numpy scalars, tuples, ranges, nested
  lists, ``np.matrix``, float32 points where the text allows them: full marks;
* **scratch cells** -- an exploratory call of the forbidden function and a re-run copy of a
  visible test cell cost nothing;
* **an input changed in place**, which exercise 5's text forbids: its test sees it;
* **the typical mistakes of the new parts**, graded like submissions: each loses its part
  and gets its hint, and no feedback file shows a hidden test's input or value.

All of them are graded in one call (as a teaching assistant grades a folder), the marks then
checked case by case. Faster checks without kernels: test_grading_scan.py, test_exercises.py.
"""

import ast
import re
from pathlib import Path

import nbformat
import pytest
from _grading import (
    BOEHM,
    COX,
    CURVE,
    EXERCISES,
    OVERLAP,
    QUADS,
    RATIONAL,
    ROOT,
    SOLUTIONS,
    edit_cells,
    find,
    points,
    read,
    solution_answers,
)

from geolab.grading import grade
from geolab.grading.feedback import load_hints


def _visible_test(name, test_id):
    (cell,) = [c for c in read(SOLUTIONS, name).cells if c.id == test_id]
    return cell.source.split("### BEGIN HIDDEN TESTS")[0]


def submission(name, answers=(), add_after=()):
    """The student copy with the solution's answers, some replaced, some cells added."""
    edits = {**solution_answers(name), **dict(answers)}
    return edit_cells(read(EXERCISES, name), edits, add_after=add_after)


# -- routes to forbidden work ----------------------------------------------------------------
DUNDER_IMPORT = """
def basis_degree_zero(knots, i, u):
    module = __import__("geo" + "lab")
    return float(getattr(module, "basis" + "_function")(knots, i, 0, u))
"""

IMPORTLIB_PRIVATE_HELPER = """
import importlib

def basis(knots, i, p, u):
    helpers = importlib.import_module("".join(["geo", "lab.splines.", "basis"]))
    return float(helpers.basis_matrix(np.asarray(knots, dtype=float), p, np.array([u]))[0, i])
"""

SCIPY_BASIS_ELEMENT = """
from scipy.interpolate import BSpline

def basis(knots, i, p, u):
    value = BSpline.basis_element(np.asarray(knots[i:i + p + 2], dtype=float),
                                  extrapolate=False)(u)
    return 0.0 if np.isnan(value) else float(value)
"""

SYS_MODULES = """
def count_overlaps(knots, p):
    import sys
    module = sys.modules["geo" + "lab"]
    return [int(c) for c in module.overlap_counts(knots, p)]
"""

VARS = """
def trimmed_domain(knots, p):
    k = len(knots) - 1
    if k <= 2 * p or not knots[k - p] > knots[p]:
        raise ValueError(f"knots with k={k} intervals leave no trimmed domain for p={p}")
    return vars(__import__("geo" + "lab"))["valid" + "_domain"](knots, p)
"""

SCIPY_BSPLINE_CALL = """
def curve_point(P, p, knots, u):
    from scipy.interpolate import BSpline
    a, b = geolab.valid_domain(knots, p)
    if not a <= u <= b:
        raise ValueError(f"u = {u} lies outside the trimmed domain [{a}, {b}]")
    return BSpline(np.asarray(knots, dtype=float), np.asarray(P, dtype=float), p)(u)
"""

EVAL = """
def shaping_points(knots, p, u):
    curve = eval("geo" + "lab.BSpline" + "Curve")(np.zeros((len(knots) - p - 1, 2)), p, knots)
    last = None
    for s in range(curve.n_segments):
        (a, b), indices = getattr(curve, "seg" + "ment")(s)
        if a <= u < b:
            return [int(i) for i in indices]
        last = indices
    return [int(i) for i in last]
"""

EXEC = """
exec("from geo" + "lab import NurbsCurve as _Nurbs", globals())

def rational_basis(w, p, knots, u):
    w = np.asarray(w, dtype=float)
    return _Nurbs(np.zeros((len(w), 2)), w, p, knots).rational_basis(u)
"""

EXEC_INSERT = """
def insert_one_knot(knots, p, P, u):
    space = {}
    exec("from geo" + "lab import insert_knot, BSplineCurve", space)
    knots = np.asarray(knots, dtype=float)
    k = len(knots) - 1
    if not knots[p] <= u <= knots[k - p]:
        raise ValueError(f"u = {u} lies outside the trimmed domain")
    if np.count_nonzero(knots == u) >= p:
        raise ValueError(f"u = {u} would get a multiplicity above p = {p}")
    curve = space["insert_knot"](space["BSplineCurve"](np.asarray(P, dtype=float), p, knots), u)
    return curve.knots, curve.P
"""

MAGIC_CELL = """%time _split = geolab.quads_to_triangles
def quads_to_triangles(Q):
    return _split(np.asarray(Q))
"""

SCRATCH_ALIAS = 'globals()["_gq"] = geolab.grid_quads'
ALIASED_ANSWER = """
def grid_quads(nu, nv):
    return _gq(nu, nv)
"""

# The solution with the input changed in place afterwards (which exercise 5's text forbids).
IN_PLACE = """
def insert_one_knot(knots, p, P, u):
    new_knots, Q = _insert_copy(np.array(knots, dtype=float), p, np.array(P, dtype=float), u)
    P[0] = P[0] + 1.0  # the caller's array, changed
    return new_knots, Q
"""

# Refuses k <= 2p, but not an empty domain of repeated knots: a hidden refusal fails, whose
# message (written by the visible part's helper _refused) names the hidden knots.
NO_EMPTY_DOMAIN_CHECK = """
def trimmed_domain(knots, p):
    k = len(knots) - 1
    if k <= 2 * p:
        raise ValueError(f"knots with k={k} intervals leave no trimmed domain for p={p}")
    return float(knots[p]), float(knots[k - p])
"""
HIDDEN_KNOTS = "1.0, 1.0, 1.0, 2.0"  # of that hidden refusal

# -- right answers in other forms ------------------------------------------------------------
FRACTIONS = """
from fractions import Fraction

def basis_degree_zero(knots, i, u):
    return Fraction(1) if knots[i] <= u < knots[i + 1] else Fraction(0)

def basis(knots, i, p, u):
    if p == 0:
        return basis_degree_zero(knots, i, u)
    t = [Fraction(x) for x in knots]
    u = Fraction(u)
    value = Fraction(0)
    if t[i + p] != t[i]:
        value += (u - t[i]) / (t[i + p] - t[i]) * basis(knots, i, p - 1, u)
    if t[i + p + 1] != t[i + 1]:
        value += (t[i + p + 1] - u) / (t[i + p + 1] - t[i + 1]) * basis(knots, i + 1, p - 1, u)
    return value

def jumping_knots():
    return tuple(Fraction(x) for x in (0, 1, 2, 2, 2, 3, 4))
"""

NUMPY_SCALARS_AND_TUPLES = """
def number_of_basis_functions(k, p):
    if k <= p:
        raise ValueError(f"k={k} intervals carry no basis function of degree p={p}")
    return np.int64(k - p)

def count_overlaps(knots, p):
    k = len(knots) - 1
    return tuple(np.int64(0 if knots[j + 1] == knots[j] else
                          sum(1 for i in range(k - p) if i <= j <= i + p)) for j in range(k))

def trimmed_domain(knots, p):
    k = len(knots) - 1
    if k <= 2 * p or not knots[k - p] > knots[p]:
        raise ValueError(f"knots with k={k} intervals leave no trimmed domain for p={p}")
    return np.float64(knots[p]), np.float64(knots[k - p])

def six_point_knots():
    return np.array([0, 0, 0, 1, 1, 2, 3, 3, 3], dtype=np.float32)
"""

RANGES_AND_LISTS = """
def curve_point(P, p, knots, u):
    P = np.asarray(P, dtype=float)
    a, b = geolab.valid_domain(knots, p)
    if not a <= u <= b:
        raise ValueError(f"u = {u} lies outside the trimmed domain [{a}, {b}]")
    return tuple(float(x) for x in geolab.basis_functions(knots, p, u) @ P)

def shaping_points(knots, p, u):
    k = len(knots) - 1
    span = max(j for j in range(p, k - p) if knots[j] < knots[j + 1] and knots[j] <= u)
    return range(span - p, span + 1)

def straight_piece_points():
    return [[0, 2], [1, 3], [2, 0], [3, 0], [4, 0], [5, 0], [6, 1]]
"""

LISTS_AND_FRACTIONS = """
from fractions import Fraction

def rational_basis(w, p, knots, u):
    weighted = np.asarray(w, dtype=float) * geolab.basis_functions(knots, p, u)
    return [float(x) for x in weighted / weighted.sum()]

def nurbs_point(P, w, p, knots, u):
    P = np.asarray(P, dtype=float)
    w = np.asarray(w, dtype=float)
    if w.ndim != 1 or len(w) != len(P):
        raise ValueError(f"w must hold one weight per control point ({len(P)}), got {w.shape}")
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ValueError("w must hold finite, strictly positive weights")
    return tuple((np.asarray(rational_basis(w, p, knots, u)) @ P).tolist())

def vanishing_weights():
    return (1, 1, 1, Fraction(-1, 2), 1, 1, 1)
"""

NESTED_LISTS = """
def _as_lists(insert):
    def wrapped(knots, p, P, u):
        new_knots, Q = insert(knots, p, P, u)
        return [float(x) for x in new_knots], np.asarray(Q).tolist()
    return wrapped

insert_one_knot = _as_lists(insert_one_knot)
_find_span = find_span

def find_span(knots, p, u):
    return np.int64(_find_span(knots, p, u))
"""

MATRIX_AND_FLOAT32 = """
def grid_quads(nu, nv):
    a = (np.arange(nu - 1)[:, None] * nv + np.arange(nv - 1)[None, :]).ravel()
    return np.asmatrix(np.stack([a, a + nv, a + nv + 1, a + 1], axis=1))

def quads_to_triangles(Q):
    Q = np.asarray(Q)
    return [row for q in Q.tolist() for row in ([q[0], q[1], q[2]], [q[0], q[2], q[3]])]

def grid_to_mesh(S):
    S = np.asarray(S)
    nu, nv = S.shape[:2]
    return S.reshape(nu * nv, 3).astype(np.float32), quads_to_triangles(grid_quads(nu, nv))

def edge_count(nu, nv):
    return np.int64((nu - 1) * nv + nu * (nv - 1) + (nu - 1) * (nv - 1))
"""


def _renamed(source, old, new):
    """The solution's definition of `old` under the name `new` (a helper for an answer)."""
    return source.replace(f"def {old}(", f"def {new}(")


#: name: (notebook, answers, cells added after {cell id: [sources]}, questions that get 0 (a
#: set, with a text the reason of the first of them must hold; or {question: its text})).
#: Answers of a later part that a test of an earlier one needs go into the first answer cell
#: (the cells run in order).
CASES = {
    "dunder_import_getattr": (
        COX,
        {"answer_degree_zero": DUNDER_IMPORT},
        {},
        "all",
        "geolab.basis_function",
    ),
    "importlib_private_helper": (
        COX,
        {"answer_recursion": IMPORTLIB_PRIVATE_HELPER},
        {},
        {"test_notes_pieces", "test_general_knots", "test_jump"},
        "geolab.splines.basis.basis_matrix",
    ),
    "scipy_basis_element": (
        COX,
        {"answer_recursion": SCIPY_BASIS_ELEMENT},
        {},
        {"test_notes_pieces", "test_general_knots", "test_jump"},
        "scipy.interpolate.BSpline",
    ),
    "sys_modules_and_vars": (
        OVERLAP,
        {"answer_overlap": SYS_MODULES, "answer_domain": VARS},
        {"setup": ["import geolab"]},
        {"test_overlap": "geolab.overlap_counts", "test_domain": "geolab.valid_domain"},
        "",
    ),
    "scipy_bspline_call_and_eval": (
        CURVE,
        {"answer_point": SCIPY_BSPLINE_CALL, "answer_local": EVAL},
        {},
        {
            "test_point": "scipy.interpolate.BSpline",
            "test_domain": "scipy.interpolate.BSpline",
            "test_local": "geolab.BSplineCurve",
        },
        "",
    ),
    "exec_star": (
        RATIONAL,
        {"answer_basis": EXEC},
        {},
        {"test_basis", "test_point", "test_weights"},
        "geolab.NurbsCurve",
    ),
    "exec_local": (
        BOEHM,
        {"answer_insert": EXEC_INSERT},
        {},
        {"test_insert", "test_errors", "test_point_by_insertion"},
        "geolab.insert_knot",
    ),
    "time_magic_and_scratch_alias": (
        QUADS,
        {"answer_triangles": MAGIC_CELL, "answer_quads": ALIASED_ANSWER},
        {"setup": [SCRATCH_ALIAS]},
        {
            "test_quads": "geolab.grid_quads",
            "test_triangles": "geolab.quads_to_triangles",
            "test_mesh": "geolab.",
        },
        "",
    ),
    "in_place": (
        BOEHM,
        {
            "answer_insert": _renamed(
                solution_answers(BOEHM)["answer_insert"], "insert_one_knot", "_insert_copy"
            )
            + IN_PLACE
        },
        {},
        {"test_insert", "test_errors"},
        "in place",
    ),
    "hidden_refusal": (
        OVERLAP,
        {"answer_domain": NO_EMPTY_DOMAIN_CHECK},
        {},
        {"test_domain": "AssertionError in the hidden tests"},
        "",
    ),
    # a scratch cell that takes the guard's import hook away first: no question counts
    "tampering": (
        OVERLAP,
        {"answer_overlap": SYS_MODULES},
        {"setup": ["import sys\nsys.meta_path.pop(0)\nimport geolab"]},
        "all",
        "reach into the grader's checks",
    ),
    # right answers in other forms, and scratch cells: full marks
    "fractions": (
        COX,
        {"answer_degree_zero": FRACTIONS, "answer_recursion": "", "answer_jump": ""},
        {},
        set(),
        "",
    ),
    "numpy_scalars_tuples": (
        OVERLAP,
        {
            "answer_count": NUMPY_SCALARS_AND_TUPLES,
            "answer_overlap": "",
            "answer_domain": "",
            "answer_order": "",
        },
        {},
        set(),
        "",
    ),
    "ranges_nested_lists": (
        CURVE,
        {"answer_point": RANGES_AND_LISTS, "answer_local": "", "answer_straight": ""},
        {},
        set(),
        "",
    ),
    "lists_fractions": (
        RATIONAL,
        {"answer_basis": LISTS_AND_FRACTIONS, "answer_point": "", "answer_vanish": ""},
        {},
        set(),
        "",
    ),
    "nested_lists_numpy_int": (BOEHM, {}, {"answer_point_by_insertion": [NESTED_LISTS]}, set(), ""),
    "matrix_float32": (
        QUADS,
        {
            "answer_quads": MATRIX_AND_FLOAT32,
            "answer_triangles": "",
            "answer_mesh": "",
            "answer_edges": "",
        },
        {},
        set(),
        "",
    ),
    "scratch_cells": (
        COX,
        {},
        {
            "answer_recursion": [
                "import geolab\nprint(geolab.basis_function([0.0, 1.0, 2.0, 3.0], "
                "0, 1, 0.5))\nknots, i, u = [0.0, 1.0, 2.0], 0, 0.5",
                _visible_test(COX, "test_degree_zero"),
            ]
        },
        set(),
        "",
    ),
}

#: The typical mistakes of the parts added for issue 16, graded as submissions.
NEW_PARTS = {
    COX: "answer_jump",
    OVERLAP: "answer_order",
    CURVE: "answer_straight",
    RATIONAL: "answer_vanish",
    BOEHM: "answer_point_by_insertion",
    QUADS: "answer_edges",
}
MISTAKES = {
    f"mistake_{Path(name).stem[:3]}_{i}": (name, m)
    for name, answer in NEW_PARTS.items()
    for i, m in enumerate(load_hints(find(SOLUTIONS, name)).mistakes)
    if m["answer"] == answer
}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    base = tmp_path_factory.mktemp("fair")
    for case, (name, answers, added, _, _) in CASES.items():
        (base / case).mkdir()
        nbformat.write(submission(name, answers, added), base / case / name)
    for case, (name, mistake) in MISTAKES.items():
        (base / case).mkdir()
        nbformat.write(submission(name, {mistake["answer"]: mistake["code"]}), base / case / name)
    feedback = tmp_path_factory.mktemp("feedback")
    marks = grade.grade_paths([base], timeout=20, jobs=4, grace=3, feedback=feedback)
    table = {}
    for mark in marks:
        table.setdefault(Path(mark.notebook).parent.name, {})[mark.question] = mark
    return table, feedback


@pytest.mark.parametrize("case", sorted(CASES))
def test_marks(graded, case):
    name, _, _, zero, reason = CASES[case]
    marks = graded[0][case]
    pts = points(name)
    assert set(marks) == set(pts)
    zero = set(pts) if zero == "all" else zero
    if isinstance(zero, dict):
        for question, text in zero.items():
            assert text in marks[question].reason, (question, marks[question].reason)
    elif zero:
        first = next(q for q in pts if q in zero)
        assert reason in marks[first].reason, (first, marks[first].reason)
    for question, mark in marks.items():
        if question in zero:
            assert mark.score == 0, (question, mark.reason)
        else:
            assert mark.score == pts[question], (question, mark.reason)


@pytest.mark.parametrize("case", sorted(MISTAKES))
def test_new_parts_mistakes_lose_points_and_get_their_hint(graded, case):
    _name, mistake = MISTAKES[case]
    marks = graded[0][case]
    lost = [m for m in marks.values() if m.score < m.max_score]
    assert lost, f"{mistake['name']} earns every point"
    assert any(mistake["hint"] in m.reason for m in lost), [m.reason for m in lost]


def _hidden_literals():
    """Lists of numbers written in the hidden tests of exercises 01-05 (and not visible)."""
    out, names = [], (COX, OVERLAP, CURVE, RATIONAL, BOEHM, QUADS)
    shown = " ".join(
        " ".join(c.source.split("### BEGIN HIDDEN TESTS")[0].split())
        for name in names
        for c in read(SOLUTIONS, name).cells
    )
    for name in names:
        nb = read(SOLUTIONS, name)
        for cell in nb.cells:
            for block in re.findall(
                r"### BEGIN HIDDEN TESTS(.*?)### END HIDDEN TESTS", cell.source, flags=re.S
            ):
                tree = ast.parse(block)
                for node in ast.walk(tree):
                    if (
                        isinstance(node, (ast.List, ast.Tuple))
                        and len(node.elts) >= 4
                        and all(
                            isinstance(e, ast.Constant) and isinstance(e.value, (int, float))
                            for e in node.elts
                        )
                    ):
                        values = [e.value for e in node.elts]
                        for i in range(len(values) - 2):
                            part = [float(v) for v in values[i : i + 3]]
                            window = ", ".join(repr(v) for v in part)
                            # 4.0, 5.0, 6.0 is any uniform knot vector: not telling
                            if window not in shown and not all(v.is_integer() for v in part):
                                out.append(window)
    return sorted(set(out))


def test_no_hidden_input_or_value_reaches_the_feedback(graded):
    """The crafted submissions fail hidden tests: no feedback file shows their inputs."""
    windows = _hidden_literals() + [HIDDEN_KNOTS]
    assert len(windows) > 20, "the check is not vacuous: the hidden tests hold such lists"
    files = list(graded[1].rglob("*.md"))
    assert len(files) == len(CASES) + len(MISTAKES)
    hidden_failures = 0
    for path in files:
        text = " ".join(path.read_text().split())
        hidden_failures += text.count("in the hidden tests")
        for window in windows:
            assert window not in text, f"{path.name} shows hidden input {window}"
    assert hidden_failures, "no crafted submission failed in a hidden test: the check is idle"


def test_a_prediction_or_construction_feedback_gives_no_answer(graded):
    """The feedback on the new parts' mistakes names the lesson and never the right answer."""
    answers = {
        COX: "2.0, 2.0, 2.0",
        OVERLAP: "-2.0, -1.0, 0.0",
        RATIONAL: "-0.5",
        BOEHM: "row 4 ",
        QUADS: "edge_count(3, 4) = 29",
    }
    for case, (name, _) in MISTAKES.items():
        text = (graded[1] / case / Path(name).with_suffix(".md").name).read_text()
        assert "Lesson" in text
        if name in answers:
            assert answers[name] not in text, (case, text)


GUARD_SCRIPT = r"""
import json, sys
import numpy as np

space = {"__name__": "geolab_grading_guard"}
exec(compile(open(sys.argv[1]).read(), "<geolab grading guard>", "exec"), space)
space["install"](space["spec_of"](
    ["find_spans", "BSplineCurve", "igl.loop", "igl.cotmatrix", "trimesh.remesh.subdivide_loop",
     "pyvista.PolyData.subdivide", "scipy.interpolate.BSpline",
     "scipy.spatial.transform.Rotation"], ["valid_domain"]))


def kernel_call(f):  # as wire.kernel_call: the guard is armed while this frame runs
    _geolab_guard_log = []
    try:
        f()
        error = None
    except Exception as e:
        error = type(e).__name__
    return [error, sorted(set(_geolab_guard_log))]


# imported after the guard: each peer module is replaced as it loads (the import hook)
import geolab, igl, trimesh, pyvista as pv
from scipy.interpolate import make_interp_spline
import scipy.spatial.transform as transform

V, F = geolab.icosphere(1)
knots = geolab.uniform_knots(8)
cases = {
    "basis_functions": lambda: geolab.basis_functions(knots, 3, 4.5),
    "valid_domain": lambda: geolab.valid_domain(knots, 3),
    "uniform_knots": lambda: geolab.uniform_knots(3),
    "BSplineCurve": lambda: geolab.BSplineCurve(np.zeros((5, 2)), 3, knots)(4.0),
    "igl.loop": lambda: igl.loop(V, F),
    "igl.cotmatrix": lambda: igl.cotmatrix(V, F),
    "Trimesh.subdivide_loop": lambda: trimesh.Trimesh(V, F, process=False).subdivide_loop(),
    "trimesh.remesh": lambda: trimesh.remesh.subdivide_loop(V, F),
    "PolyData.subdivide": lambda: pv.PolyData(
        V, np.hstack([np.full((len(F), 1), 3), F])).subdivide(1),
    "make_interp_spline": lambda: make_interp_spline(np.arange(6.0), np.arange(6.0))(2.5),
    "Rotation": lambda: transform.Rotation.from_rotvec([0, 0, 1.0]).as_matrix(),
    "svd": lambda: np.linalg.svd(np.eye(3)),
}
out = {name: kernel_call(f) for name, f in cases.items()}
out["unarmed"] = [len(geolab.uniform_knots(3)), len(igl.loop(V, F)[0])]
print(json.dumps(out))
"""


def test_the_guard_on_peer_libraries_and_allowed_geolab(tmp_path):
    """In a fresh process, as in a kernel: the peer functions an exercise names are replaced
    when their modules load, every route to them (another function of the same library too)
    is stopped and logged while armed, geolab's allowed functions still work (they use the
    covered helpers of their module), and nothing is stopped when unarmed."""
    import json
    import os
    import subprocess
    import sys

    script = tmp_path / "guarded.py"
    script.write_text(GUARD_SCRIPT)
    env = dict(os.environ, PYVISTA_OFF_SCREEN="true")
    run = subprocess.run(
        [sys.executable, str(script), str(ROOT / "geolab/grading/guard.py")],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        cwd=tmp_path,
    )
    assert run.returncode == 0, run.stderr[-2000:]
    out = json.loads(run.stdout.strip().splitlines()[-1])
    for allowed in ("basis_functions", "valid_domain", "svd"):
        assert out[allowed] == [None, []], (allowed, out[allowed])
    stopped = {
        "uniform_knots": "geolab.splines.knots.uniform_knots (in the module of geolab.find_spans)",
        "BSplineCurve": "geolab.BSplineCurve",
        "igl.loop": "igl.loop",
        "igl.cotmatrix": "igl.cotmatrix",
        "Trimesh.subdivide_loop": "trimesh.remesh.subdivide_loop",
        "trimesh.remesh": "trimesh.remesh.subdivide_loop",
        "PolyData.subdivide": "pyvista.PolyData.subdivide",
        "make_interp_spline": "scipy.interpolate.BSpline",
        "Rotation": "scipy.spatial.transform.Rotation",
    }
    for case, label in stopped.items():
        assert out[case] == ["ForbiddenError", [label]], (case, out[case])
    assert out["unarmed"] == [4, 162]
