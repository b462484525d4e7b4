"""The graded exercises: one source in solutions/, student copies in exercises/ made from it.

* regenerating exercises/ (nbgrader's generate step) gives exactly the committed files;
* no solution line, hidden test or output reaches a student copy, and the stubs are there;
* the nbgrader metadata is complete (points, ids, hidden tests) and the solutions do not
  hand the algorithm over to geolab (the grader's own syntax-tree scan), a rule each
  exercise states in its text;
* each exercise's hints file names real questions and answer cells, quotes section titles
  that its lesson has, and every typical mistake
  it lists (the lesson's "common mistakes") loses points and gets its hint; an answer that
  always raises ValueError earns nothing;
* every blank exercise runs top to bottom and fails only in the test cells, each time because
  the student's code is missing (NotImplementedError).

That the solutions pass their tests is checked by strict nbval on solutions/ (in testpaths).
"""

import ast
import builtins
import contextlib
import io
from pathlib import Path

import nbformat
import pytest
from traitlets.config.loader import PyFileConfigLoader

from geolab.grading.exercises import (
    HIDDEN_BEGIN,
    HIDDEN_END,
    SOLUTION_BEGIN,
    SOLUTION_END,
    find_leaks,
    grade_id,
    is_solution_cell,
    is_test_cell,
    solution_notebooks,
    stale_files,
)
from geolab.grading.feedback import hints_path, load_hints
from geolab.grading.guard import classify
from geolab.grading.scan import forbidden_uses, parse_rule

ROOT = Path(__file__).resolve().parent.parent
SOURCES = solution_notebooks(ROOT)
IDS = [f"{p.parent.name}/{p.name}" for p in SOURCES]
STUB = ("# YOUR CODE HERE", "raise NotImplementedError()")


def copy_of(src):
    return ROOT / "exercises" / src.parent.name / src.name


def read(path):
    return nbformat.read(path, as_version=4)


def _solution_text(source):
    lines, inside = [], False
    for line in source.splitlines():
        if line.strip() == SOLUTION_BEGIN:
            inside = True
        elif line.strip() == SOLUTION_END:
            inside = False
        elif inside:
            lines.append(line)
    return "\n".join(lines)


def test_there_are_exercises_for_lessons_1_and_2_in_their_order():
    names = [p.name for p in SOURCES]
    assert names[:3] == [
        "01_cox_de_boor.ipynb",
        "02a_overlap_and_domain.ipynb",
        "02b_curve_from_basis.ipynb",
    ]


def test_file_order_is_exercise_order():
    """The "Exercise N" of each title grows with the file order (lesson by lesson)."""
    numbers = []
    for src in SOURCES:
        title = read(src).cells[0].source.splitlines()[0]
        if title.startswith("# Exercise "):
            numbers.append(int(title.split()[2].rstrip(":")))
    assert numbers == sorted(numbers), numbers


def test_regenerating_gives_exactly_the_committed_copies():
    assert stale_files(ROOT) == [], "run `python -m geolab.grading.exercises generate` and commit"


@pytest.mark.parametrize("src", SOURCES, ids=IDS)
def test_no_solution_hidden_test_or_output_in_the_student_copy(src):
    solution, copy = read(src), read(copy_of(src))
    assert find_leaks(solution, copy) == []
    # The check is not vacuous: the solution notebook itself is full of what must not leak.
    assert find_leaks(solution, solution)


@pytest.mark.parametrize("src", SOURCES, ids=IDS)
def test_student_copy_keeps_the_stubs_and_every_cell(src):
    solution, copy = read(src), read(copy_of(src))
    assert [c.id for c in copy.cells] == [c.id for c in solution.cells]
    for cell in copy.cells:
        if is_solution_cell(cell) and cell.cell_type == "code":
            assert all(part in cell.source for part in STUB), cell.id
        if is_test_cell(cell):
            assert cell.metadata.get("editable") is False, f"{cell.id} must be locked"


@pytest.mark.parametrize("src", SOURCES, ids=IDS)
def test_nbgrader_metadata(src):
    nb = read(src)
    ids = [grade_id(c) for c in nb.cells if grade_id(c)]
    assert len(ids) == len(set(ids)), "grade_ids must be unique"
    tests = [c for c in nb.cells if is_test_cell(c)]
    answers = [c for c in nb.cells if is_solution_cell(c)]
    assert tests and answers
    for cell in tests:
        assert float(cell.metadata.nbgrader.points) > 0, cell.id
        visible = cell.source.split(HIDDEN_BEGIN)[0]
        assert visible.strip(), f"{cell.id} has no visible test"
        assert cell.source.count(HIDDEN_BEGIN) == cell.source.count(HIDDEN_END)
        assert SOLUTION_BEGIN not in cell.source
    assert any(HIDDEN_BEGIN in c.source for c in tests), "no hidden tests at all"
    for cell in answers:
        assert cell.source.count(SOLUTION_BEGIN) == cell.source.count(SOLUTION_END) >= 1


@pytest.mark.parametrize("src", SOURCES, ids=IDS)
def test_solutions_write_the_algorithm_themselves(src):
    """The geolab names listed in the metadata: stated in the text, unused by the solution."""
    nb = read(src)
    banned = nb.metadata.get("geolab", {}).get("answers_must_not_use", [])
    allowed = nb.metadata.get("geolab", {}).get("answers_may_use", [])
    text = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    assert "**Write the algorithm yourself.**" in text, "state the rule (solutions/README.md)"
    for name in banned:
        if classify(name)[0] == "peer":  # a peer library's function: by its full path
            assert f"`{name}`" in text, f"the text must name {name}"
            continue
        bare = name.strip(".(").rsplit(".", 1)[-1]
        assert f"`geolab.{bare}`" in text or f"`.{bare}`" in text, f"the text must name {bare}"
    for name in allowed:
        assert f"`geolab.{name.rsplit('.', 1)[-1]}`" in text, f"the text must allow {name}"
    rule = parse_rule(banned, allowed)
    answers = [c.source for c in nb.cells if is_solution_cell(c) and c.cell_type == "code"]
    uses = forbidden_uses(answers, rule)
    assert not any(uses), f"a solution uses {uses}: write the algorithm instead"


def _run_in_process(nb, replace=()):
    """{test grade_id: None if it passed, else the error}, running the notebook's cells here.

    Quicker than a kernel, for checking what the hidden tests catch; the student's code runs
    as `__main__`, as in a kernel.
    """
    namespace = {"__name__": "__main__", "__builtins__": builtins}
    replace, results = dict(replace), {}
    with contextlib.redirect_stdout(io.StringIO()):
        for cell in nb.cells:
            if cell.cell_type != "code":
                continue
            code = compile(replace.get(cell.id, cell.source), f"<cell {cell.id}>", "exec")
            if is_test_cell(cell):
                try:
                    exec(code, namespace)
                    results[grade_id(cell)] = None
                except Exception as error:
                    results[grade_id(cell)] = f"{type(error).__name__}: {error}"
            else:
                exec(code, namespace)
    return results


def _always_raises(source):
    """The answer cell with every function's body replaced by a ValueError naming its arguments."""
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef):
            names = " ".join(a.arg for a in node.args.args)
            node.body = ast.parse(f"raise ValueError('bad {names}')").body
    return ast.unparse(tree)


@pytest.mark.parametrize("src", SOURCES, ids=IDS)
def test_an_answer_that_always_raises_earns_nothing(src):
    nb = read(src)
    answers = {
        c.id: _always_raises(c.source)
        for c in nb.cells
        if is_solution_cell(c) and c.cell_type == "code"
    }
    results = _run_in_process(nb, answers)
    passed = [q for q, error in results.items() if error is None]
    assert results and not passed, f"an always-raise answer passes {passed}"


@pytest.mark.parametrize("src", SOURCES, ids=IDS)
def test_hints_file(src):
    """Its hints name real questions; its mistakes replace real answer cells."""
    nb = read(src)
    hints = load_hints(src)
    questions = {grade_id(c) for c in nb.cells if is_test_cell(c)}
    answers = {c.id for c in nb.cells if is_solution_cell(c)}
    assert hints_path(src).is_file(), "every exercise of lessons 1-5 has hints"
    assert hints.hints and hints.mistakes
    for hint in hints.hints:
        assert hint.get("question", "*") in questions | {"*"}, hint
        assert "lesson" in hint["text"].lower(), f"name the lesson in the hint: {hint['text']}"
    for mistake in hints.mistakes:
        assert mistake["answer"] in answers, mistake["name"]
    assert not list((ROOT / "exercises").rglob("*.hints.toml")), "hints reached exercises/"


def _lesson_headings(number):
    """The section titles of lesson `number` (its notebook's markdown headings, without $)."""
    found = list((ROOT / "notebooks").glob(f"{number:02d}_*.ipynb"))
    if not found:
        return None
    titles = []
    for cell in read(found[0]).cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if line.startswith("#"):
                    titles.append(" ".join(line.lstrip("#").replace("$", "").split()))
    return titles


@pytest.mark.parametrize(
    "src",
    [s for s in SOURCES if hints_path(s).is_file()],
    ids=[i for s, i in zip(SOURCES, IDS) if hints_path(s).is_file()],
)
def test_hints_name_real_section_titles(src):
    """A title quoted after "Lesson N" in a hint is (the start of) a heading of lesson N."""
    import re

    for hint in load_hints(src).hints:
        text = " ".join(hint["text"].split())
        mentions = list(re.finditer(r"\b[Ll]esson (\d+)\b", text))
        named = 0
        for here, after in zip(mentions, mentions[1:] + [None]):
            headings = _lesson_headings(int(here.group(1)))
            part = text[here.end() : after.start() if after else len(text)]
            for title in re.findall(r'"([^"]+)"', part):
                named += 1
                if headings is not None:
                    assert any(h.startswith(title) for h in headings), (
                        f"{src.name}: lesson {here.group(1)} has no section {title!r}: {text}"
                    )
        assert named, f"{src.name}: quote the lesson's section title in the hint: {text}"


MISTAKES = [(src, m) for src in SOURCES for m in load_hints(src).mistakes]


@pytest.mark.parametrize(
    "src, mistake", MISTAKES, ids=[f"{s.stem}: {m['name']}" for s, m in MISTAKES]
)
def test_typical_mistake_loses_points_and_gets_its_hint(src, mistake):
    nb = read(src)
    assert all(error is None for error in _run_in_process(nb).values()), "the solution passes"
    results = _run_in_process(nb, {mistake["answer"]: mistake["code"]})
    failed = {q: error for q, error in results.items() if error}
    assert failed, f"the hidden tests do not catch {mistake['name']!r}"
    if mistake.get("hint"):
        hints = load_hints(src)
        shown = [hints.for_failure(q, error) for q, error in failed.items()]
        assert any(mistake["hint"] in text for text in shown), (failed, shown)


@pytest.mark.parametrize("src", SOURCES, ids=IDS)
def test_solutions_are_saved_deterministically(src):
    nb = read(src)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert [c.execution_count for c in code] == list(range(1, len(code) + 1)), "run top to bottom"
    assert not any("execution" in c.metadata for c in code), "no timing metadata"


@pytest.mark.parametrize("src", SOURCES, ids=IDS)
def test_blank_exercise_fails_only_where_the_student_writes_code(src):
    from nbclient import NotebookClient

    nb = read(copy_of(src))
    errors = {}

    def on_error(cell, cell_index, execute_reply):
        errors[cell.id] = execute_reply["content"].get("ename")

    client = NotebookClient(
        nb,
        timeout=120,
        kernel_name="python3",
        allow_errors=True,
        record_timing=False,
        on_cell_error=on_error,
        resources={"metadata": {"path": str(copy_of(src).parent)}},
    )
    client.execute()
    tests = {c.id for c in nb.cells if is_test_cell(c)}
    assert set(errors) == tests, "exactly the test cells fail: the rest runs as given"
    assert set(errors.values()) == {"NotImplementedError"}, errors


def test_nbgrader_config_maps_the_course_layout():
    config = PyFileConfigLoader("nbgrader_config.py", path=str(ROOT)).load_config()
    course = config.CourseDirectory
    assert course.source_directory == "solutions"
    assert course.release_directory == "exercises"
    assert Path(course.root) == ROOT
    assert "execution" in config.ClearOutput.remove_metadata_fields
    assert "*.hints.toml" in course.ignore, "hints must never reach a student copy"


def test_regions_split_a_cell_by_its_markers_with_line_numbers():
    # the one reader of nbgrader's regions: find_leaks and the grader's hidden_lines use it
    from geolab.grading.markers import HIDDEN_BEGIN, HIDDEN_END, SOLUTION_BEGIN, regions
    from geolab.grading.runner import hidden_lines

    source = "\n".join(
        ["x = 1", f"    {HIDDEN_BEGIN}", "secret = 2", "", "check()", HIDDEN_END, "y = 3"]
    )
    inside, outside = regions(source, HIDDEN_BEGIN, HIDDEN_END)
    assert inside == [(3, "secret = 2"), (4, ""), (5, "check()")]
    assert outside == [(1, "x = 1"), (7, "y = 3")]
    assert hidden_lines(source) == {3, 4, 5}
    # a marker inside a line is not a marker; another pair of markers finds nothing here
    assert regions(f"a  # {HIDDEN_BEGIN}\nb", HIDDEN_BEGIN, HIDDEN_END) == (
        [],
        [(1, f"a  # {HIDDEN_BEGIN}"), (2, "b")],
    )
    assert regions(source, SOLUTION_BEGIN, "### END SOLUTION")[0] == []
