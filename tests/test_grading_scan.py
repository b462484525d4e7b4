"""Tests of the forbidden-names rule (geolab.grading.scan), without kernels.

The grader's own tests (test_grader.py) grade whole copying submissions; these check the scan
itself on the ways an answer can reach a geolab function: aliases, star and `as` imports,
submodules, importlib, sys.modules, getattr and vars, methods; and that a question depends
only on the answer cells its test calls.
"""

import pytest

from geolab.grading.scan import forbidden_uses, parse_rule, question_cells

@pytest.mark.parametrize("code, found", [
    ("def f(c, u):\n    return geolab.insert_knot(c, u)", ["geolab.insert_knot"]),
    ("import geolab as g\nf = g.insert_knot", ["geolab.insert_knot"]),
    ("from geolab import *\ndef f(c, u):\n    return insert_knot(c, u)", ["geolab.insert_knot"]),
    ("from geolab import insert_knot as mine", ["geolab.insert_knot"]),
    ("from geolab.splines.knot_insertion import insert_knot", ["geolab.insert_knot"]),
    ("import geolab.splines.knot_insertion as ki\nki.insert_knot", ["geolab.insert_knot"]),
    ("import importlib\nm = importlib.import_module('geolab')\nm.refine_knots",
     ["geolab.refine_knots"]),
    ("m = __import__('geolab')\nm.insert_knot", ["geolab.insert_knot"]),
    ("import sys\nsys.modules['geolab'].insert_knot", ["geolab.insert_knot"]),
    ("f = getattr(geolab, 'insert_knot')", ["geolab.insert_knot"]),
    ("f = getattr(geolab, 'insert_' + 'knot')", ["getattr(geolab, <computed name>)"]),
    ("f = vars(geolab)['insert_knot']", ["geolab.insert_knot", "vars(geolab)"]),
    ("curve.segment(0)", [".segment"]),
    ("def insert_one_knot(knots, p, P, u):\n    return knots, P", []),
    ("x = geolab.clamped_knots(5, 2)", []),
    ("def insert_knot(c, u):\n    return c  # a function of the student's own", []),
])
def test_forbidden_names_are_found_through_aliases(code, found):
    rule = parse_rule(["insert_knot", "refine_knots", ".segment("])
    assert forbidden_uses([code], rule) == [found]


def test_a_question_depends_only_on_the_answers_its_test_calls():
    cells = ["def basis_degree_zero(knots, i, u):\n"
             "    return geolab.basis_function(knots, i, 0, u)",
             "def helper(x):\n    return x",
             "def basis(knots, i, p, u):\n    return helper(basis_degree_zero(knots, i, u))",
             "def unrelated():\n    return 1"]
    assert question_cells("assert basis([0, 1], 0, 0, 0.5) == 1", cells)[0] == [0, 1, 2]
    assert question_cells("assert unrelated() == 1", cells)[0] == [3]
