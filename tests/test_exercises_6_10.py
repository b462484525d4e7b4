"""Exercises 7-13 (lessons 6-10): predictions that do not leak, bad inputs with one fault each.

* A wrong answer to a "predict" part fails, and what the student then reads (the failure
  message and the hint the grader picks for it) says that it is wrong and names the lesson and
  a section, but never holds the right value.
* 08(b): every bad input breaks one rule only, so an answer that tests the rules in another
  order (the unused vertices before the indices and the shape) still earns every point.

The typical mistakes of the new parts (stencils by knot insertion, the four-point tension, the
crease rule, the ARAP global step, the bend's fold-over) are graded by
tests/test_exercises.py, which runs every [[mistake]] of every hints file.
"""

import re
from fractions import Fraction
from pathlib import Path

import nbformat
import pytest
from test_exercises import _run_in_process  # (tests/ is on the path)

import geolab
from geolab.grading.feedback import load_hints

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"


def _run(src, replace):
    """{test grade_id: None or the failure "Type: message"}, the cells run here as __main__."""
    return _run_in_process(nbformat.read(src, as_version=4), replace)


def _numbers(text):
    """The numbers a reader sees in text, outside quoted section titles ("Step 4: ...")."""
    unquoted = re.sub(r'"[^"]*"', " ", text)
    found = []
    for token in re.findall(r"(?<![\w.\-])-?\d+(?:\.\d+)?(?:/\d+)?", unquoted):
        found.append(Fraction(token) if "/" in token else Fraction(float(token)))
    return found


def _words(text):
    return re.sub(r'"[^"]*"', " ", text)


# (exercise, answer cell, wrong answer, question, the right values that must not be shown,
#  right strings that must not be shown). The right values come from geolab or from the
#  solution's own meaning, never from the message under test.
WRONG_PREDICTIONS = [
    (
        "lesson06/06_cubic_subdivision_step.ipynb",
        "answer_predict",
        "def predicted_points(n_points, steps):\n    return n_points * 2**steps\n",
        "test_predict",
        [geolab.subdivided_point_count(5, "cubic", 3, closed=False)],
        [],
    ),
    (
        "lesson06/06_cubic_subdivision_step.ipynb",
        "answer_predict",
        "def predicted_points(n_points, steps):\n    return (n_points - 1) * 2**steps\n",
        "test_predict",
        [geolab.subdivided_point_count(5, "cubic", 3, closed=False)],
        [],
    ),
    (
        "lesson06/06_cubic_subdivision_step.ipynb",
        "answer_verdict",
        "def c1_tensions():\n    return [0.0, 1 / 16, 0.1, 0.15]\n",
        "test_verdict",
        [Fraction(1, 16), Fraction(1, 10), Fraction(3, 20)],
        [],
    ),
    (
        "lesson06/06_cubic_subdivision_step.ipynb",
        "answer_verdict",
        "def c1_tensions():\n    return [1 / 16, 0.1]\n",
        "test_verdict",
        [Fraction(3, 20)],
        [],
    ),
    (
        "lesson07/07a_loop_edge_vertex.ipynb",
        "answer_derive",
        "def midpoint_shift():\n    return 0.125\n\n\ndef boundary_edges_after(b):\n    return 2 * b\n",
        "test_derive",
        [Fraction(1, 4)],
        [],
    ),
    (
        "lesson07/07a_loop_edge_vertex.ipynb",
        "answer_derive",
        "def midpoint_shift():\n    return 0.25\n\n\ndef boundary_edges_after(b):\n    return b + 4\n",
        "test_derive",
        [len(geolab.boundary_edges(geolab.loop_subdivide(*geolab.grid_patch(3, 2))[1]))],
        [],
    ),
    (
        "lesson07/07b_loop_vertex_rule.ipynb",
        "answer_predictions",
        "def new_vertex_valences():\n    return {'interior': 6, 'boundary': 6}\n\n\n"
        "def irregular_after_four_steps():\n    return 12\n\n\n"
        "def beta_that_keeps_the_vertex():\n    return 0.0\n",
        "test_predictions",
        [4],
        [],
    ),
    (
        "lesson07/07b_loop_vertex_rule.ipynb",
        "answer_predictions",
        "def new_vertex_valences():\n    return {'interior': 6, 'boundary': 4}\n\n\n"
        "def irregular_after_four_steps():\n    return 642\n\n\n"
        "def beta_that_keeps_the_vertex():\n    return 0.0\n",
        "test_predictions",
        [12],
        [],
    ),
    (
        "lesson07/07b_loop_vertex_rule.ipynb",
        "answer_predictions",
        "def new_vertex_valences():\n    return {'interior': 6, 'boundary': 4}\n\n\n"
        "def irregular_after_four_steps():\n    return 12\n\n\n"
        "def beta_that_keeps_the_vertex():\n    return 3 / 16\n",
        "test_predictions",
        [0],
        [],
    ),
    (
        "lesson07/07b_loop_vertex_rule.ipynb",
        "answer_beta",
        "def beta(n):\n    return 3 / (8 * n)\n",
        "test_beta",
        [Fraction(3, 16), Fraction(0.1875)],
        [],
    ),
    (
        "lesson08/08_uniform_laplacian.ipynb",
        "answer_predict",
        "def predictions():\n    return {'self_factor': 0.75, 'neighbour_factor_valence_4': -0.25, "
        "'far_rows': 'unchanged'}\n",
        "test_predict",
        [1],
        [],
    ),
    (
        "lesson08/08_uniform_laplacian.ipynb",
        "answer_predict",
        "def predictions():\n    return {'self_factor': 1, 'neighbour_factor_valence_4': 0.25, "
        "'far_rows': 'unchanged'}\n",
        "test_predict",
        [Fraction(-1, 4)],
        [],
    ),
    (
        "lesson08/08_uniform_laplacian.ipynb",
        "answer_predict",
        "def predictions():\n    return {'self_factor': 1, 'neighbour_factor_valence_4': -0.25, "
        "'far_rows': 'changes by t'}\n",
        "test_predict",
        [],
        ["unchanged"],
    ),
]


@pytest.mark.parametrize(
    "exercise, answer, code, question, values, strings",
    WRONG_PREDICTIONS,
    ids=[f"{e.split('/')[1][:3]}{q}-{i}" for i, (e, _, _, q, _, _) in enumerate(WRONG_PREDICTIONS)],
)
def test_a_wrong_prediction_is_told_wrong_without_the_right_value(
    exercise, answer, code, question, values, strings
):
    src = SOLUTIONS / exercise
    assert _run(src, {})[question] is None, "the solution passes"
    error = _run(src, {answer: code})[question]
    assert error, "the wrong prediction must lose its points"
    shown = error + "\n" + load_hints(src).for_failure(question, error)
    assert re.search(r"\bwrong\b|\bis not\b", shown), shown
    assert re.search(r'[Ll]esson \d+.{0,12}"[^"]+"', shown, re.S), (
        f"point to the lesson's section: {shown}"
    )
    seen = _numbers(shown)
    for value in values:
        assert Fraction(value) not in seen, f"the right value {value} is shown: {shown}"
    for text in strings:
        assert text not in _words(shown), f"the right answer {text!r} is shown: {shown}"


def test_the_numbers_check_can_fail():
    """The leak check sees a number where a message would give one away."""
    assert Fraction(33) in _numbers("expected 33 points, you predicted 40")
    assert Fraction(1, 4) in _numbers("k should be 0.25")
    assert Fraction(7, 16) in _numbers("the vertex keeps 7/16")
    assert Fraction(4) not in _numbers('the 1-to-4 split (lesson 7, "Step 4: ...")')


# 08(b): the same rules, tested in another order (unused vertices first); each bad input of
# the test cell breaks one rule, so this answer must earn the part's points too.
UNUSED_FIRST = """
def laplacian_entries(F, n_vertices):
    F = np.asarray(F)
    if isinstance(n_vertices, bool) or not isinstance(n_vertices, (int, np.integer)):
        raise ValueError(f"n_vertices must be a whole number, got {n_vertices!r}")
    if F.ndim == 2 and F.dtype.kind in "iu":
        inside = F[(F >= 0) & (F < n_vertices)]
        used = np.bincount(inside.ravel(), minlength=n_vertices)
        if np.any(used == 0):
            v = int(np.flatnonzero(used == 0)[0])
            raise ValueError(f"vertex {v} belongs to no face (n_vertices = {n_vertices})")
    if F.ndim != 2 or F.shape[1] != 3 or F.dtype.kind not in "iu":
        raise ValueError(f"F must be an integer array of shape (#F, 3), got {F.dtype} {F.shape}")
    if F.size == 0 or F.min() < 0 or F.max() >= n_vertices:
        raise ValueError(f"F must hold vertex indices 0 <= index < {n_vertices}")
    pairs = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    pairs = np.unique(np.sort(pairs, axis=1), axis=0)
    i = np.concatenate([pairs[:, 0], pairs[:, 1]])
    j = np.concatenate([pairs[:, 1], pairs[:, 0]])
    n_i = np.bincount(i, minlength=n_vertices).astype(float)
    diagonal = np.arange(n_vertices)
    return (np.concatenate([diagonal, i]), np.concatenate([diagonal, j]),
            np.concatenate([np.ones(n_vertices), -1.0 / n_i[i]]))
"""


def test_08b_each_bad_input_has_one_fault():
    results = _run(
        SOLUTIONS / "lesson08" / "08_uniform_laplacian.ipynb", {"answer_matrix": UNUSED_FIRST}
    )
    assert results["test_matrix"] is None and results["test_bad_input"] is None, results


def test_08b_the_order_check_can_fail():
    """The old input F - 1 (a -1 and an unused last vertex at once) fails this order: the check
    above is not vacuous."""
    import numpy as np

    namespace = {"np": np}
    exec(UNUSED_FIRST, namespace)
    V, F = geolab.grid_patch(3, 3)
    with pytest.raises(ValueError, match="belongs to no face"):
        namespace["laplacian_entries"](F - 1, len(V))
