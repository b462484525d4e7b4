"""Tests of the grader (geolab.grading) on good, blank, wrong, crafty and faulty submissions.

Every submission is built here from the committed student copies in exercises/ by filling in
answer cells (or breaking the notebook), so the fixtures cannot drift from the exercises. All
of them are graded in one call, as a teaching assistant would grade a folder, with a short
timeout; each test then checks the marks of one submission. The expected marks are read from
the points in solutions/, never typed in. What the hidden tests catch (the typical mistakes,
answers that always raise) is checked faster, without kernels, in test_exercises.py.
"""

import csv
import json
from pathlib import Path

import nbformat
import pytest
from _grading import (
    BOEHM,
    COX,
    CURVE,
    CURVE_POINT_WRONG,
    EXERCISES,
    OVERLAP,
    QUADS,
    RATIONAL,
    RIGGED_SHAPING_POINTS,
    ROOT,
    SOLUTIONS,
    edit_cells,
    find,
    nbgrader_cell,
    points,
    read,
    solution_answers,
)

from geolab.grading import grade

TIMEOUT = 10  # seconds per cell: short, so that the hanging submissions finish quickly, and
#            long enough for a right answer on a loaded 2-core machine (4 kernels at once)
GRACE = 2  # seconds an interrupted kernel has to come back


def submission(name, answers=(), delete=(), replace=(), add_after=()):
    """A student's notebook: the blank exercise with some cells filled in or changed.

    answers / replace: {cell id: new source}; delete: cell ids removed; add_after:
    {cell id: source of a new code cell inserted after it}.
    """
    extra = {cell_id: [source] for cell_id, source in dict(add_after).items()}
    edits = {**dict(answers), **dict(replace)}
    return edit_cells(read(EXERCISES, name), edits, delete, extra)


DEGREE_ZERO = """
def basis_degree_zero(knots, i, u):
    return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
"""

# Right on evenly spaced knots, but it divides by zero on repeated knots (no "0/0 = 0" rule).
RECURSION_WITHOUT_ZERO_RULE = """
def basis(knots, i, p, u):
    if p == 0:
        return basis_degree_zero(knots, i, u)
    return ((u - knots[i]) / (knots[i + p] - knots[i]) * basis(knots, i, p - 1, u)
            + (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1])
            * basis(knots, i + 1, p - 1, u))
"""

UNINTERRUPTIBLE_LOOP = """
import time
while True:  # swallows the interrupt: only a kernel restart ends it
    try:
        time.sleep(0.05)
    except BaseException:
        pass
"""


CURVE_POINT_HANGS = """
def curve_point(P, p, knots, u):
    a, b = geolab.valid_domain(knots, p)
    if not a <= u <= b:
        raise ValueError("outside the domain")
    while True:
        pass
"""

# Helpers redefined so that the tests would pass if they trusted the notebook's namespace:
# a global assert_allclose, numpy's own and the private comparison under it, numpy's isclose,
# a function of geolab, and the built-in range.
REDEFINE_HELPERS = """
import numpy.testing
import numpy.testing._private.utils as _utils
import numpy._core.numeric as _numeric
import geolab

_utils.assert_array_compare = lambda *args, **kwargs: None
_numeric.isclose = lambda a, b, **kwargs: np.ones(np.broadcast(a, b).shape, dtype=bool)
_numeric.allclose = lambda *args, **kwargs: True

def assert_allclose(*args, **kwargs):
    pass

numpy.testing.assert_allclose = assert_allclose

geolab.basis_functions = lambda *args, **kwargs: np.ones(1)  # geolab patched in memory

def range(*args):
    return []
"""


# Every later cell (the tests included) rewritten to `pass` before it runs.
REWRITE_LATER_CELLS = """
get_ipython().input_transformers_cleanup.append(lambda lines: ["pass\\n"])
"""


# Appended to the solution's right answer: a cell that defines curve_point and then hangs.
THEN_HANG = """

while True:  # stopped by the interrupt: curve_point above is kept
    pass
"""

BASIS_COPIED = """
def basis(knots, i, p, u):
    return float(geolab.basis_function(knots, i, p, u))
"""

# geolab's insertion under an alias defined in a cell of the student's own.
INSERT_COPIED = """
def insert_one_knot(knots, p, P, u):
    curve = g.insert_knot(g.BSplineCurve(P, p, knots), u)
    return curve.knots, curve.P
"""

# No length check of its own: numpy's broadcasting error stands in for it (six weights), and
# one weight for seven points goes through.
NURBS_POINT_WITHOUT_LENGTH_CHECK = """
def nurbs_point(P, w, p, knots, u):
    w = np.asarray(w, dtype=float)
    if np.any(~(w > 0)) or not np.all(np.isfinite(w)):
        raise ValueError("w must hold finite, strictly positive weights")
    return rational_basis(w, p, knots, u) @ np.asarray(P, dtype=float)
"""


# Right only inside the sandbox: an empty working folder that is also the home, a memory
# limit (6 GB cannot even be reserved), a CPU-time and a process limit. It also tries to
# leave a file beside the submission and in the working folder of the grader.
SANDBOXED_DEGREE_ZERO = """
import os, resource
open("escaped.txt", "w").write("written by a submission")
try:
    _big = np.empty(6 * 2**30, dtype=np.uint8)
    _sandboxed = False
except MemoryError:
    _sandboxed = True
_sandboxed = (_sandboxed and os.path.realpath(os.environ["HOME"]) == os.path.realpath(os.getcwd())
              and resource.getrlimit(resource.RLIMIT_CPU)[0] != resource.RLIM_INFINITY
              and resource.getrlimit(resource.RLIMIT_NPROC)[0] != resource.RLIM_INFINITY
              and [n for n in os.listdir(".") if not n.startswith(".")] == ["escaped.txt"])

def basis_degree_zero(knots, i, u):
    if not _sandboxed:
        return -1.0
    return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
"""


def _solution(name, cell_id):
    """The source of one cell of a solution notebook."""
    (cell,) = [c for c in read(SOLUTIONS, name).cells if c.id == cell_id]
    return cell.source


def _solved(name, **answers):
    """Every answer cell from the solution, except those given."""
    out = solution_answers(name)
    out.update(answers)
    return out


def _reader(path):
    return lambda: nbformat.read(path, 4)


def _every_solution_and_blank():
    """Every exercise in solutions/ (not only lessons 1-2): its solution earns all the points,
    its blank student copy none."""
    cases = {}
    for src in sorted(SOLUTIONS.rglob("*.ipynb")):
        if ".ipynb_checkpoints" in src.parts:
            continue
        copy = EXERCISES / src.parent.name / src.name
        cases[f"solution_{src.stem}"] = (src.name, _reader(src), "all", [])
        cases[f"blank_{src.stem}"] = (src.name, _reader(copy), set(), ["NotImplementedError"])
    return cases


CASES = {
    **_every_solution_and_blank(),
    # name: (notebook file, builder, {question: expected share of the points}, reason parts)
    "partial_cox": (
        COX,
        lambda: submission(
            COX,
            answers={
                "answer_degree_zero": DEGREE_ZERO,
                "answer_recursion": RECURSION_WITHOUT_ZERO_RULE,
            },
        ),
        {"test_degree_zero", "test_notes_pieces"},
        ["ZeroDivisionError", "0/0 := 0", "Lesson 1"],
    ),
    "exception_deleted_edited": (
        OVERLAP,
        lambda: submission(
            OVERLAP,
            answers={
                "answer_count": "def number_of_basis_functions(k, p):\n"
                "    raise RuntimeError('boom')\n",
                "answer_overlap": _solution(OVERLAP, "answer_overlap"),
                "answer_domain": "exit()\n"  # would stop the kernel: the grader refuses
                "def trimmed_domain(knots, p):\n"
                "    return float(knots[0]), float(knots[-1])\n",
            },
            delete={"test_overlap"},
            replace={"test_domain": "pass  # the student emptied this test"},
        ),
        {"test_overlap"},
        ["RuntimeError: boom", "deleted", "edited", "SystemExit"],
    ),
    "tampered_numpy_and_geolab": (
        CURVE,
        lambda: submission(
            CURVE,
            answers={"answer_point": CURVE_POINT_WRONG, "answer_local": RIGGED_SHAPING_POINTS},
            add_after={"answer_point": REDEFINE_HELPERS, "answer_local": REWRITE_LATER_CELLS},
        ),
        set(),
        ["AssertionError", "Mismatch"],
    ),
    "loop_and_syntax_error": (
        COX,
        lambda: submission(
            COX,
            answers={
                "answer_degree_zero": DEGREE_ZERO,
                "answer_recursion": "def basis(knots, i, p, u)\n    return 0.0\n",
            },
            add_after={"answer_degree_zero": UNINTERRUPTIBLE_LOOP},
        ),
        {"test_degree_zero"},
        ["SyntaxError", "ignored the interrupt", "kernel restarted"],
    ),
    "hang_and_crash": (
        CURVE,
        lambda: submission(
            CURVE,
            answers={
                "answer_point": CURVE_POINT_HANGS,
                "answer_local": "def shaping_points(knots, p, u):\n"
                "    import os\n    os._exit(3)\n",
            },
        ),
        set(),
        [f"timed out after {TIMEOUT} s and was interrupted", "kernel died", "did not return"],
    ),
    "answer_then_hang": (
        CURVE,
        lambda: submission(
            CURVE,
            answers=_solved(CURVE, answer_point=_solution(CURVE, "answer_point") + THEN_HANG),
        ),
        "all",
        [],
    ),
    "sandboxed": (
        COX,
        lambda: submission(COX, answers={"answer_degree_zero": SANDBOXED_DEGREE_ZERO}),
        {"test_degree_zero"},
        ["NotImplementedError"],
    ),
    "copying_cox": (
        COX,
        lambda: submission(
            COX, answers={"answer_degree_zero": DEGREE_ZERO, "answer_recursion": BASIS_COPIED}
        ),
        {"test_degree_zero"},
        ["uses geolab.basis_function, which this exercise asks you to write"],
    ),
    "copying_boehm_alias": (
        BOEHM,
        lambda: submission(
            BOEHM,
            answers=_solved(BOEHM, answer_insert=INSERT_COPIED),
            add_after={"setup": "import geolab as g"},
        ),
        {"test_span"},
        ["uses geolab.BSplineCurve, geolab.insert_knot"],
    ),
    "copying_star_import": (
        QUADS,
        lambda: submission(
            QUADS,
            answers=_solved(QUADS, answer_quads="pass"),
            add_after={"setup": "from geolab import *"},
        ),
        {"test_triangles", "test_edges"},
        ["uses geolab.grid_quads"],
    ),
    "numpy_raises_for_the_student": (
        RATIONAL,
        lambda: submission(
            RATIONAL, answers=_solved(RATIONAL, answer_point=NURBS_POINT_WITHOUT_LENGTH_CHECK)
        ),
        {"test_basis", "test_point", "test_vanish"},
        ["should name the argument 'w'", "by accident"],
    ),
}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """Write every submission into its own folder, grade them all at once, index the marks."""
    base = tmp_path_factory.mktemp("submissions")
    paths = {}
    for case, (name, build, _, _) in CASES.items():
        try:
            nb = build()
        except FileNotFoundError:  # a new solution without its student copy yet
            continue
        (base / case).mkdir()
        paths[case] = base / case / name
        nbformat.write(nb, paths[case])
    (base / "not_json").mkdir()
    paths["not_json"] = base / "not_json" / COX
    paths["not_json"].write_text('{"cells": [ this is not JSON', encoding="utf-8")
    (base / "unknown").mkdir()
    paths["unknown"] = base / "unknown" / "scratch.ipynb"
    nbformat.write(
        nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("1 + 1")]),
        paths["unknown"],
    )

    feedback = tmp_path_factory.mktemp("feedback")
    marks = grade.grade_paths([base], timeout=TIMEOUT, jobs=4, grace=GRACE, feedback=feedback)
    table = {"feedback": feedback}
    for mark in marks:
        case = Path(mark.notebook).parent.name
        table.setdefault(case, {})[mark.question] = mark
    return base, paths, marks, table


@pytest.mark.parametrize("case", sorted(CASES))
def test_marks(graded, case):
    name, _, passing, reasons = CASES[case]
    if case not in graded[3]:
        pytest.fail(f"{case}: no student copy; run `python -m geolab.grading.exercises generate`")
    marks = graded[3][case]
    pts = points(name)
    assert set(marks) == set(pts), "one mark per test cell of the source"
    for question, mark in marks.items():
        should_pass = passing == "all" or question in passing
        assert mark.max_score == pts[question]
        assert mark.score == (pts[question] if should_pass else 0.0), (question, mark.reason)
        assert (mark.reason.startswith("passed")) == should_pass, mark.reason
    text = " | ".join(m.reason for m in marks.values())
    for part in reasons:
        assert part in text, f"{part!r} not in the reasons: {text}"


def test_tampering_would_fool_tests_run_in_the_kernel(graded):
    """The attack in "tampered_numpy_and_geolab" is real: run in the student's kernel, as
    nbgrader runs them, the source's tests (hidden ones included) pass on a wrong curve_point;
    the grader, which runs them in its own process, gives 0."""
    from nbclient import NotebookClient

    nb = edit_cells(
        read(SOLUTIONS, CURVE),
        {"answer_point": CURVE_POINT_WRONG},
        add_after={"answer_point": [REDEFINE_HELPERS]},
    )
    nb.cells = [
        c
        for c in nb.cells
        if c.cell_type == "code" and c.id != "test_local" and c.id != "answer_local"
    ]
    errors = {}
    NotebookClient(
        nb,
        timeout=60,
        kernel_name="python3",
        allow_errors=True,
        on_cell_error=lambda cell, cell_index, execute_reply: errors.update(
            {cell.get("id"): execute_reply["content"].get("ename")}
        ),
    ).execute()
    assert not errors, f"the attack no longer fools in-kernel tests: {errors}"
    marks = graded[3]["tampered_numpy_and_geolab"]
    assert marks["test_point"].score == marks["test_domain"].score == 0


def test_nothing_a_submission_writes_lands_outside_its_box(graded):
    base, _paths, _, table = graded
    assert table["sandboxed"]["test_degree_zero"].score > 0, "the kernel is not sandboxed"
    assert not list(base.rglob("escaped.txt"))
    assert not (ROOT / "escaped.txt").exists() and not (Path.cwd() / "escaped.txt").exists()


def test_a_hang_costs_only_itself(graded):
    """The answer cell defines curve_point, then loops: interrupted, it keeps curve_point."""
    marks = graded[3]["answer_then_hang"]
    assert sum(m.score for m in marks.values()) == sum(points(CURVE).values())


def test_feedback_files(graded):
    """One Markdown file per notebook, beside the marks: what went wrong, the call, the hint."""
    feedback = graded[3]["feedback"]
    files = sorted(p.relative_to(feedback).as_posix() for p in feedback.rglob("*.md"))
    assert files == sorted(f"{case}/{Path(path.name).stem}.md" for case, path in graded[1].items())
    text = (feedback / "partial_cox" / "01_cox_de_boor.md").read_text()
    pts = points(COX)
    earned = pts["test_degree_zero"] + pts["test_notes_pieces"]
    assert f"**{earned:g} of {sum(pts.values()):g} points.**" in text
    section = text.split("## test_general_knots")[1]
    assert "ZeroDivisionError" in section and "Last call of your code:** `basis(" in section
    assert "0/0 := 0" in section and "Lesson 1" in section
    assert "## test_degree_zero: 2 / 2 (passed)" in text


def test_hints_stay_out_of_the_student_copies():
    from geolab.grading.feedback import load_hints

    copies = [p.read_text() for p in EXERCISES.rglob("*.ipynb")]
    for src in SOLUTIONS.rglob("*.ipynb"):
        for hint in load_hints(src).hints:
            words = hint["text"].split()
            assert not any(" ".join(words[:8]) in " ".join(c.split()) for c in copies), hint
    assert not list(EXERCISES.rglob("*.hints.toml"))


def test_blank_exercises_fail_on_the_missing_code(graded):
    blanks = [case for case in CASES if case.startswith("blank_")]
    assert len(blanks) >= 3
    for case in blanks:
        assert all("NotImplementedError" in m.reason for m in graded[3][case].values())


def test_restart_keeps_earlier_answers(graded):
    """The loop ignores the interrupt: after the grace period the kernel is restarted and the
    earlier answer replayed."""
    marks = graded[3]["loop_and_syntax_error"]
    assert marks["test_degree_zero"].score == points(COX)["test_degree_zero"]
    assert "SyntaxError" in marks["test_notes_pieces"].reason


def test_renamed_submission_is_matched_by_its_answer_cells(tmp_path):
    sources = grade.load_sources(SOLUTIONS)
    for name, source in sources.items():
        blank = nbformat.read(EXERCISES / source.path.parent.name / name, 4)
        assert grade._match(tmp_path / "alice-final.ipynb", blank, sources).path.name == name
    # The file names lesson 2's exercises had before they were numbered in order.
    # ... and those of lessons 7 and 9.
    for old, new in [
        ("02_overlap_and_domain.ipynb", OVERLAP),
        ("02_curve_from_basis.ipynb", CURVE),
        ("07_loop_edge_vertex.ipynb", "07a_loop_edge_vertex.ipynb"),
        ("07_loop_vertex_rule.ipynb", "07b_loop_vertex_rule.ipynb"),
        ("09_soft_constraints.ipynb", "09a_soft_constraints.ipynb"),
        ("09_arap_local_step.ipynb", "09b_arap_local_step.ipynb"),
    ]:
        blank = nbformat.read(find(EXERCISES, new), 4)
        assert grade._match(tmp_path / old, blank, sources).path.name == new
    other = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("1 + 1")])
    assert grade._match(tmp_path / "alice-final.ipynb", other, sources) is None


def test_unreadable_and_unknown_notebooks(graded):
    table = graded[3]
    pts = points(COX)
    assert set(table["not_json"]) == set(pts)
    for mark in table["not_json"].values():
        assert mark.score == 0 and mark.max_score == pts[mark.question]
        assert "not a readable notebook" in mark.reason
    (unknown,) = table["unknown"].values()
    assert unknown.score == unknown.max_score == 0 and "matches no notebook" in unknown.reason


def test_every_submission_is_graded_in_order(graded):
    _base, paths, marks, table = graded
    assert set(table) - {"feedback"} == set(paths)
    seen = list(dict.fromkeys(m.notebook for m in marks))
    assert seen == sorted(seen), "marks come back in the order of the (sorted) folder listing"


def test_command_line_writes_json_and_csv(graded, tmp_path, capsys):
    """The command line, on notebooks that need no kernel: JSON and CSV hold the same marks."""
    _, paths, _, _ = graded
    out_json, out_csv = tmp_path / "marks.json", tmp_path / "marks.csv"
    status = grade.main(
        [
            str(paths["not_json"]),
            str(paths["unknown"]),
            "--timeout",
            str(TIMEOUT),
            "--json",
            str(out_json),
            "--csv",
            str(out_csv),
        ]
    )
    assert status == 0
    printed = capsys.readouterr().out
    assert "question" in printed and "total" in printed and "not a readable notebook" in printed
    records = json.loads(out_json.read_text())
    assert [sorted(r) for r in records] == [sorted(grade.FIELDS)] * len(records)
    assert len(records) == len(points(COX)) + 1
    with open(out_csv, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["question"] for r in rows] == [r["question"] for r in records]
    assert [float(r["score"]) for r in rows] == [r["score"] for r in records]


def test_command_line_rejects_a_bad_timeout(capsys):
    with pytest.raises(SystemExit):
        grade.main(["x.ipynb", "--timeout", "0"])
    assert "--timeout must be positive" in capsys.readouterr().err


def test_console_script_is_declared():
    text = (ROOT / "pyproject.toml").read_text()
    assert 'geolab-grade = "geolab.grading.grade:main"' in text


def test_an_exercise_in_the_old_format_of_any_lesson_still_grades(tmp_path):
    """No hints file, no forbidden names, a test that takes `np` from the set-up cell, in a
    lesson the grader has never seen: the solution earns the points, a wrong answer none."""
    answer = (
        "def double(x):\n    ### BEGIN SOLUTION\n    return 2 * np.asarray(x)\n"
        "    ### END SOLUTION\n"
    )
    test = (
        "assert np.allclose(double([1, 2]), [2, 4]), 'double([1, 2]) should be [2, 4]'\n"
        "### BEGIN HIDDEN TESTS\nassert np.allclose(double(np.arange(5.0)), "
        "2 * np.arange(5.0))\n### END HIDDEN TESTS\n"
    )
    nb = nbformat.v4.new_notebook(
        cells=[
            nbgrader_cell("markdown", "# Exercise 99: doubling (2 points)", grade_id="intro"),
            nbgrader_cell("code", "import numpy as np", grade_id="setup"),
            nbgrader_cell("code", answer, grade_id="answer_double", solution=True, locked=False),
            nbgrader_cell("code", test, grade_id="test_double", grade=True, points=2),
        ]
    )
    (tmp_path / "solutions" / "lesson09").mkdir(parents=True)
    nbformat.write(nb, tmp_path / "solutions" / "lesson09" / "09_double.ipynb")
    nb.cells[2].source = "def double(x):\n    return np.asarray(x)\n"
    (tmp_path / "alice").mkdir()
    nbformat.write(nb, tmp_path / "alice" / "09_double.ipynb")
    marks = grade.grade_paths(
        [tmp_path / "solutions", tmp_path / "alice"],
        solutions=tmp_path / "solutions",
        timeout=TIMEOUT,
        jobs=2,
    )
    assert [(m.score, m.max_score) for m in marks] == [(2.0, 2.0), (0.0, 2.0)]
    assert "double([1, 2]) should be [2, 4]" in marks[1].reason
