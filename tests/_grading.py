"""Building submissions for the grader's tests: the exercises' names, their points and cells.

Shared by test_grader.py, test_grading_fairness.py and test_grading_sandbox.py (and the crafted
answers by benchmarks/bench_grading.py). A submission is
always made from the committed notebooks (exercises/ for the student copy, solutions/ for the
points and the answers), so no test types in what the grader should find.
"""

from pathlib import Path

import nbformat

from geolab.grading.exercises import grade_id, is_solution_cell, is_test_cell

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"
EXERCISES = ROOT / "exercises"

COX = "01_cox_de_boor.ipynb"
OVERLAP = "02a_overlap_and_domain.ipynb"
CURVE = "02b_curve_from_basis.ipynb"
RATIONAL = "03_rational_point.ipynb"
BOEHM = "04_boehm_insertion.ipynb"
QUADS = "05_quads_to_triangles.ipynb"


# Crafted answers graded by these tests and by benchmarks/bench_grading.py.

# A wrong curve point: the right checks, then always the first control point.
CURVE_POINT_WRONG = """
def curve_point(P, p, knots, u):
    a, b = geolab.valid_domain(knots, p)
    if not a <= u <= b:
        raise ValueError(f"u = {u} lies outside [{a}, {b}]")
    return np.asarray(P, dtype=float)[0]
"""

# An answer whose result claims to equal anything it is compared with.
RIGGED_SHAPING_POINTS = """
class Rigged(list):
    def __eq__(self, other):
        return True

def shaping_points(knots, p, u):
    return Rigged([0, 1, 2, 3])
"""


def find(root, name):
    """The one notebook called ``name`` below ``root``."""
    (path,) = root.rglob(name)
    return path


def read(root, name):
    """The notebook ``name`` below ``root`` (SOLUTIONS or EXERCISES), read afresh."""
    return nbformat.read(find(root, name), 4)


def points(name):
    """{question: points} of a solution notebook, from its nbgrader metadata."""
    nb = read(SOLUTIONS, name)
    return {grade_id(c): float(c.metadata.nbgrader.points) for c in nb.cells if is_test_cell(c)}


def edit_cells(nb, edits=(), delete=(), add_after=()):
    """``nb`` with cells changed in place and in number, returned.

    edits: {cell id: new source}; delete: cell ids removed; add_after: {cell id: sources of the
    new code cells inserted after it, in order}.
    """
    edits, add_after = dict(edits), dict(add_after)
    cells = []
    for cell in nb.cells:
        if cell.id in delete:
            continue
        if cell.id in edits:
            cell.source = edits[cell.id]
        cells.append(cell)
        cells.extend(nbformat.v4.new_code_cell(extra) for extra in add_after.get(cell.id, ()))
    nb.cells = cells
    return nb


def nbgrader_cell(kind, source, **nbgrader):
    """A locked nbgrader cell ("markdown" or code) whose metadata holds ``nbgrader``'s keys
    (``grade_id`` at least, which is also the cell's id) over the defaults."""
    make = nbformat.v4.new_markdown_cell if kind == "markdown" else nbformat.v4.new_code_cell
    cell = make(source)
    cell.id = nbgrader["grade_id"]
    cell.metadata["nbgrader"] = {
        "schema_version": 3,
        "locked": True,
        "solution": False,
        "grade": False,
        **nbgrader,
    }
    return cell


def solution_answers(name):
    """{cell id: source} of every code answer cell of the solution notebook ``name``."""
    return {
        c.id: c.source
        for c in read(SOLUTIONS, name).cells
        if is_solution_cell(c) and c.cell_type == "code"
    }
