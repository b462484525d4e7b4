"""Tests of the forbidden-names rule (geolab.grading.scan), without kernels.

The grader's own tests (test_grader.py) grade whole copying submissions; these check the scan
itself on the ways an answer can reach a geolab function: aliases, star and `as` imports,
submodules, importlib, sys.modules, getattr and vars, methods; and that a question depends
only on the answer cells its test calls.
"""

import pytest

from geolab.grading.scan import forbidden_uses, parse_rule, question_cells


@pytest.mark.parametrize(
    "code, found",
    [
        ("def f(c, u):\n    return geolab.insert_knot(c, u)", ["geolab.insert_knot"]),
        ("import geolab as g\nf = g.insert_knot", ["geolab.insert_knot"]),
        (
            "from geolab import *\ndef f(c, u):\n    return insert_knot(c, u)",
            ["geolab.insert_knot"],
        ),
        ("from geolab import insert_knot as mine", ["geolab.insert_knot"]),
        ("from geolab.splines.knot_insertion import insert_knot", ["geolab.insert_knot"]),
        ("import geolab.splines.knot_insertion as ki\nki.insert_knot", ["geolab.insert_knot"]),
        (
            "import importlib\nm = importlib.import_module('geolab')\nm.refine_knots",
            ["geolab.refine_knots"],
        ),
        ("m = __import__('geolab')\nm.insert_knot", ["geolab.insert_knot"]),
        ("import sys\nsys.modules['geolab'].insert_knot", ["geolab.insert_knot"]),
        ("f = getattr(geolab, 'insert_knot')", ["geolab.insert_knot"]),
        ("f = getattr(geolab, 'insert_' + 'knot')", ["getattr(geolab, <computed name>)"]),
        ("f = vars(geolab)['insert_knot']", ["geolab.insert_knot", "vars(geolab)"]),
        ("curve.segment(0)", [".segment"]),
        ("def insert_one_knot(knots, p, P, u):\n    return knots, P", []),
        ("x = geolab.clamped_knots(5, 2)", []),
        ("def insert_knot(c, u):\n    return c  # a function of the student's own", []),
    ],
)
def test_forbidden_names_are_found_through_aliases(code, found):
    rule = parse_rule(["insert_knot", "refine_knots", ".segment("])
    assert forbidden_uses([code], rule) == [found]


def test_a_question_depends_only_on_the_answers_its_test_calls():
    cells = [
        "def basis_degree_zero(knots, i, u):\n    return geolab.basis_function(knots, i, 0, u)",
        "def helper(x):\n    return x",
        "def basis(knots, i, p, u):\n    return helper(basis_degree_zero(knots, i, u))",
        "def unrelated():\n    return 1",
    ]
    assert question_cells("assert basis([0, 1], 0, 0, 0.5) == 1", cells)[0] == [0, 1, 2]
    assert question_cells("assert unrelated() == 1", cells)[0] == [3]


# -- issue 16: module coverage, peer libraries, IPython cells, definitions only --------------
from geolab.grading.guard import classify, spec_of  # noqa: E402
from geolab.grading.scan import question_uses  # noqa: E402


@pytest.mark.parametrize(
    "entry, kind",
    [
        ("basis_function", ("geolab", "basis_function")),
        ("geolab.grid_quads", ("geolab", "grid_quads")),
        (".segment(", ("method", None, "segment")),
        ("NurbsSurface.tessellate", ("method", "NurbsSurface", "tessellate")),
        ("geolab.NurbsSurface.tessellate", ("method", "NurbsSurface", "tessellate")),
        ("igl.loop", ("peer", "igl.loop")),
        ("trimesh.remesh.subdivide_loop", ("peer", "trimesh.remesh.subdivide_loop")),
        ("pyvista.PolyData.subdivide", ("peer", "pyvista.PolyData.subdivide")),
        ("scipy.spatial.transform.Rotation", ("peer", "scipy.spatial.transform.Rotation")),
    ],
)
def test_the_three_kinds_of_entries(entry, kind):
    assert classify(entry) == kind


def test_the_guard_rule_sorts_the_entries():
    spec = spec_of(["find_spans", ".segment", "scipy.interpolate.BSpline"], ["valid_domain"])
    assert spec == {
        "geolab": ["find_spans"],
        "methods": [[None, "segment"]],
        "peers": ["scipy.interpolate.BSpline"],
        "may": ["valid_domain"],
    }


@pytest.mark.parametrize(
    "code, found",
    [
        # the rest of the module of a listed name, public or private
        (
            "import geolab.splines.basis as b\ndef basis(k, i, p, u):\n    return b.basis_matrix(k, p, u)",
            ["geolab.splines.basis.basis_matrix (in the module of geolab.basis_function)"],
        ),
        (
            "def basis(k, i, p, u):\n    return geolab.splines.basis._pieces(k, p)",
            ["geolab.splines.basis._pieces (in the module of geolab.basis_function)"],
        ),
        # peer libraries through their imports
        (
            "from scipy.interpolate import BSpline\ndef basis(k, i, p, u):\n    return BSpline(k, i, p)(u)",
            ["scipy.interpolate.BSpline"],
        ),
        (
            "import scipy.interpolate as si\ndef basis(k, i, p, u):\n"
            "    return si.BSpline.basis_element(k)(u)",
            ["scipy.interpolate.BSpline"],
        ),
        (
            "from scipy import interpolate\ndef basis(k, i, p, u):\n"
            "    return getattr(interpolate, 'BSpline')(k, i, p)(u)",
            ["scipy.interpolate.BSpline"],
        ),
        (
            "def basis(k, i, p, u):\n    import scipy.interpolate\n"
            "    return scipy.interpolate.make_interp_spline(k, i)(u)",
            [],
        ),
        # magics as IPython runs them: the cell parses, and %time's code is read
        (
            "%time _b = geolab.basis_function\ndef basis(k, i, p, u):\n    return _b(k, i, p, u)",
            ["geolab.basis_function"],
        ),
        (
            "%%time\ndef basis(k, i, p, u):\n    return geolab.basis_function(k, i, p, u)",
            ["geolab.basis_function"],
        ),
        (
            "!ls\ndef basis(k, i, p, u):\n    return geolab.nonzero_basis(k, p, u)",
            ["geolab.nonzero_basis"],
        ),
    ],
)
def test_a_question_finds_what_its_definitions_use(code, found):
    rule = parse_rule(["basis_function", "nonzero_basis", "scipy.interpolate.BSpline"])
    assert question_uses("basis([0, 1, 2], 0, 1, 0.5)", [code], rule) == found


def test_scratch_statements_and_copied_tests_cost_nothing():
    """Statements that bind nothing are never followed, nor names an answer takes as arguments."""
    rule = parse_rule(["basis_function"])
    scratch = "print(geolab.basis_function([0, 1, 2], 0, 1, 0.5))"
    copied_test = (
        "knots, i, u = [0.0, 1.0, 2.0], 0, 0.5\n"
        "expected = float(geolab.basis_function(knots, i, 0, u))"
    )
    answer = "def basis(knots, i, p, u):\n    return 1.0 if knots[i] <= u < knots[i + 1] else 0.0"
    assert question_uses("basis([0, 1], 0, 0, 0.5)", [scratch, copied_test, answer], rule) == []
    # ... but an answer that reads a name bound to the forbidden function is caught
    alias = "_b = geolab.basis_function"
    uses_alias = "def basis(knots, i, p, u):\n    return _b(knots, i, p, u)"
    assert question_uses("basis([0, 1], 0, 0, 0.5)", [alias, uses_alias], rule) == [
        "geolab.basis_function"
    ]


def test_names_the_text_allows_stay_allowed():
    rule = parse_rule(["find_spans"], ["valid_domain"])
    ok = "def f(knots, p):\n    return geolab.valid_domain(knots, p)"
    bad = "def f(knots, p):\n    return geolab.uniform_knots(4)"
    assert question_uses("f([0, 1, 2], 0)", [ok], rule) == []
    assert question_uses("f([0, 1, 2], 0)", [bad], rule) == [
        "geolab.splines.knots.uniform_knots (in the module of geolab.find_spans)"
    ]
