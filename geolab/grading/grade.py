"""Grade submitted exercise notebooks on one machine: ``geolab-grade``.

    geolab-grade SUBMISSION.ipynb [FOLDER ...] [--timeout SECONDS] [--grace SECONDS]
                 [--jobs N] [--json FILE] [--csv FILE] [--feedback DIR] [--memory MB]
                 [--solutions DIR] [--require-sandbox]

(also ``python -m geolab.grading``). A folder stands for every notebook under it, so
``geolab-grade submitted/`` grades a whole class collected by nbgrader.

How a submission is graded
--------------------------
1. Its source is found in ``solutions/``: the notebook of the same file name, or else the one
   whose answer cells (nbgrader ``grade_id``) it shares most (a renamed file, or a file under
   a name the exercise had before).
2. A plan is assembled from the *source*, cell by cell: the set-up and test cells (hidden tests
   included) always come from ``solutions/``, never from the submission; only the student's
   answer cells (matched by ``grade_id``) and the code cells the student added (kept after the
   cell they followed) come from the submission. A deleted or edited test cell changes nothing.
3. The forbidden-names rule (:mod:`.scan`): a question whose answer uses one of the exercise's
   ``answers_must_not_use`` gets 0, "uses geolab.insert_knot, which this exercise asks you to
   write".
4. The student's cells run in a kernel of their own, sandboxed (:mod:`.kernel`,
   :mod:`.sandbox`): on Linux in bubblewrap, with no network, a read-only view of Python and
   a copy of geolab (not the repository), empty home and /tmp, an allow-listed environment,
   a cgroup and (as root) a user id of its own, so that memory and processes are limited for
   the kernel and its children together and nothing it starts outlives it. A cell past
   ``--timeout`` is interrupted and keeps what it had defined; a kernel that does not come
   back within ``--grace`` is restarted and the cells before are replayed. The reason column
   says which. Where the sandbox cannot be made, the grader says what does not hold (or,
   with ``--require-sandbox``, refuses).
5. Each test cell runs in the grader's own process (:mod:`.runner`), with trusted numpy and
   geolab; each call of a student function goes to the kernel and comes back as plain data.
   A test that runs without error earns its points, otherwise 0 with the reason: the
   assertion's message (expected, got, input), the last call of the student's code and the
   exercise's hint for that failure (:mod:`.feedback`). A failure inside the hidden tests
   shows only the exception's name: never their message, inputs or values.

A notebook that cannot be read gets 0 on every question of its source, with the reason;
nothing that one submission does affects another. The marks are printed as a table and
written, if asked, as JSON (a list of ``{notebook, question, score, max_score, reason}``) and
CSV, and one Markdown feedback file per notebook in ``--feedback`` (default: ``feedback/``
beside the marks file). Only this process writes them, after every kernel has ended.

This package knows notebooks, not geometry; ``import geolab`` does not load it.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import nbformat

from .exercises import (
    SOLUTIONS,
    course_root,
    grade_id,
    is_solution_cell,
    is_test_cell,
    solution_notebooks,
)
from .feedback import load_hints, write_feedback
from .kernel import Limits, kernel_pool, sandbox_problems, sandboxed
from .runner import Outcome, run_plan, short
from .guard import spec_of
from .scan import parse_rule, question_uses, tampering

__all__ = ["Mark", "Source", "load_sources", "grade_notebook", "grade_paths", "main",
           "DEFAULT_TIMEOUT", "DEFAULT_GRACE", "FIELDS"]

#: Default time one cell may run before it is interrupted, in seconds.
DEFAULT_TIMEOUT = 30
#: Default time an interrupted kernel has to come back before it is restarted, in seconds.
DEFAULT_GRACE = 5
#: Default memory limit of a kernel (address space), in MB.
DEFAULT_MEMORY = 4096

FIELDS = ("notebook", "question", "score", "max_score", "reason")


@dataclass
class Mark:
    """The grade of one question (one test cell) of one submission."""

    notebook: str
    question: str
    score: float
    max_score: float
    reason: str


# -- sources ---------------------------------------------------------------------------------
@dataclass
class Source:
    """A solution notebook, with its forbidden-names rule and its hints."""

    path: Path
    nb: nbformat.NotebookNode

    @property
    def rule(self):
        meta = self.nb.metadata.get("geolab", {})
        meta = meta if isinstance(meta, dict) else {}
        return parse_rule(meta.get("answers_must_not_use", []), meta.get("answers_may_use", []))

    @property
    def guard(self):
        """The rule for the run-time guard in the kernel (:mod:`.guard`)."""
        meta = self.nb.metadata.get("geolab", {})
        meta = meta if isinstance(meta, dict) else {}
        return spec_of(meta.get("answers_must_not_use", []), meta.get("answers_may_use", []))

    @property
    def hints(self):
        if not hasattr(self, "_hints"):
            self._hints = load_hints(self.path)
        return self._hints

    @property
    def answer_ids(self):
        return {grade_id(c) for c in self.nb.cells if is_solution_cell(c) and grade_id(c)}

    @property
    def cell_ids(self):
        return {grade_id(c) for c in self.nb.cells} | {c.get("id") for c in self.nb.cells}

    @property
    def questions(self):
        """(grade_id, points) of every test cell, in order."""
        return [(grade_id(c), _points(c)) for c in self.nb.cells if is_test_cell(c)]


def _points(cell):
    try:
        return float(cell.metadata["nbgrader"].get("points", 0) or 0)
    except (TypeError, ValueError):
        return 0.0


def load_sources(solutions=None):
    """The solution notebooks, keyed by file name."""
    if solutions is None:
        paths = solution_notebooks(course_root())
    else:
        paths = sorted(Path(solutions).rglob("*.ipynb"))
        paths = [p for p in paths if ".ipynb_checkpoints" not in p.parts]
    sources = {}
    for path in paths:
        if path.name in sources:
            raise ValueError(f"two solution notebooks are named {path.name}: {path}")
        sources[path.name] = Source(path, nbformat.read(path, as_version=4))
    return sources


def _match(path, nb, sources):
    if path.name in sources:
        return sources[path.name]
    if nb is None:
        return None
    # A renamed file: the source with which it shares an answer cell and the most cells.
    ids = ({grade_id(c) for c in nb.cells} | {c.get("id") for c in nb.cells}) - {None}
    candidates = [s for s in sources.values() if s.answer_ids & ids]
    return max(candidates, key=lambda s: len(s.cell_ids & ids), default=None)


# -- assembling the notebook to run ----------------------------------------------------------
def _key(cell):
    """How a submitted cell is recognised: its grade_id, else its nbformat cell id."""
    return grade_id(cell) or cell.get("id")


def _text(source):
    return "".join(source) if isinstance(source, list) else str(source or "")


def _assemble(source, submitted):
    """The cells to run, as (role, cell, name), and notes on what the submission changed.

    Roles: "setup" (a locked code cell of the source), "answer" (the student's version of an
    answer cell), "added" (a code cell the student added), "test" (a test cell of the source).
    """
    src_keys = {_key(c) for c in source.nb.cells}
    by_key, added_after, anchor = {}, {}, None
    for cell in submitted.cells:
        key = _key(cell)
        if key in src_keys and key not in by_key:
            by_key[key] = cell
            anchor = key
        elif cell.get("cell_type") == "code" and _text(cell.get("source")).strip():
            # A cell of the student's own, or a copy of a known cell (a pasted cell keeps its
            # grade_id; like nbgrader, the first keeps the role and the copy is a plain cell).
            added_after.setdefault(anchor, []).append(cell)

    notes = {}  # test grade_id -> note about the submitted copy of that cell
    plan = [("added", nbformat.v4.new_code_cell(_text(c.get("source"))), "added cell")
            for c in added_after.get(None, [])]
    for cell in source.nb.cells:
        key = _key(cell)
        if is_solution_cell(cell) and cell.cell_type == "code":
            mine = by_key.get(key)
            if mine is None:
                plan.append(("answer", None, key))  # deleted by the student
            else:
                plan.append(("answer", nbformat.v4.new_code_cell(_text(mine.get("source"))), key))
        elif is_test_cell(cell):
            mine = by_key.get(key)
            if mine is None:
                notes[key] = "test cell deleted in the submission; the original was run"
            elif _text(mine.get("source")).strip() not in (
                _visible(cell.source).strip(), cell.source.strip()
            ):
                notes[key] = "test cell edited in the submission; the original was run"
            plan.append(("test", nbformat.v4.new_code_cell(cell.source), key))
        elif cell.cell_type == "code":
            plan.append(("setup", nbformat.v4.new_code_cell(cell.source), key))
        for extra in added_after.get(key, []):
            plan.append(("added", nbformat.v4.new_code_cell(_text(extra.get("source"))),
                         f"added cell after {key}"))
    return plan, notes


def _visible(source):
    """A test cell as the student sees it (for telling whether they edited it)."""
    out, hidden = [], False
    for line in source.splitlines():
        if line.strip() == "### BEGIN HIDDEN TESTS":
            hidden = True
        elif line.strip() == "### END HIDDEN TESTS":
            hidden = False
        elif not hidden:
            out.append(line)
    return "\n".join(out)


# -- grading ---------------------------------------------------------------------------------
def _copying(source, plan):
    """{test grade_id: forbidden names its answers' definitions use} (the syntax scan)."""
    rule = source.rule
    if not rule:
        return {}
    out = {}
    student = [c.source for r, c, _ in plan if r in ("answer", "added") and c is not None]
    reached = tampering(student)
    for index, (role, cell, name) in enumerate(plan):
        if role == "test" and reached:  # the guard cannot be trusted: no question counts
            out[name] = [f"{', '.join(reached)} (which reach into the grader's checks)"]
            continue
        if role != "test":
            continue
        before = [c.source for i, (r, c, _) in enumerate(plan[:index])
                  if r in ("answer", "added") and c is not None]
        found = question_uses(cell.source, before, rule)
        if found:
            out[name] = found
    return out


def _copying_reason(found):
    names = ", ".join(found)
    which = "which this exercise asks you to write" if len(found) == 1 else (
        "which this exercise asks you to write yourself")
    return f"uses {names}, {which} (the rule is in the exercise's text)"


def grade_notebook(path, sources, timeout=DEFAULT_TIMEOUT, grace=DEFAULT_GRACE, limits=None,
                   details=None):
    """Grade one submitted notebook; return its list of :class:`Mark`.

    ``details``, if a dict, receives {question: (what went wrong, last call of the student's
    code, hint)} for each failed question, for the feedback file.
    """
    path = Path(path)
    label = str(path)
    details = {} if details is None else details
    nb, problem = None, None
    try:
        nb = nbformat.reads(path.read_text(encoding="utf-8"), as_version=4)
        if not isinstance(nb.get("cells"), list):
            raise ValueError("it has no list of cells")
    except Exception as exc:  # not JSON, not UTF-8, not a notebook, unreadable
        nb, problem = None, f"not a readable notebook ({type(exc).__name__}: {short(exc)})"
    source = _match(path, nb, sources)
    if source is None:
        reason = problem or "matches no notebook in solutions/ (by file name or answer cells)"
        return [Mark(label, "", 0.0, 0.0, short(reason))]
    if problem:
        return [Mark(label, q, 0.0, pts, short(problem)) for q, pts in source.questions]

    if limits is not None and not limits.cpu:
        # CPU seconds of one kernel process: every cell at its timeout, and some.
        cells = len(source.nb.cells) + len(nb.cells)
        limits = Limits(timeout * (cells + 2) + 30, limits.memory, limits.files,
                        limits.processes)
    try:
        plan, notes = _assemble(source, nb)
        copying = _copying(source, plan)
        # A question lost to copying is not run (its answer is not the student's own).
        to_run = [step for step in plan if not (step[0] == "test" and step[2] in copying)]
        results = run_plan(to_run, timeout, grace, limits, guard=source.guard)
    except Exception as exc:  # whatever happens, the other submissions still get graded
        reason = short(f"grading failed: {type(exc).__name__}: {exc}")
        return [Mark(label, q, 0.0, pts, reason) for q, pts in source.questions]
    marks = []
    for question, points in source.questions:
        if question in copying:
            outcome = Outcome(False, _copying_reason(copying[question]))
        else:
            outcome = results.get(question, Outcome(False, "the test did not run"))
        reason = outcome.reason
        if question in notes:
            reason = f"{reason} ({notes[question]})"
        hint = "" if outcome.passed or question in copying or outcome.forbidden else (
            source.hints.for_failure(question, outcome.detail or reason))
        if not outcome.passed:
            details[question] = (short(reason, 1000), outcome.last_call, hint)
            reason = short(reason, 300)
            if outcome.last_call:
                reason += f" | your code: {short(outcome.last_call, 200)}"
            if hint:
                reason += f" | hint: {hint}"
        marks.append(Mark(label, question, points if outcome.passed else 0.0, points, reason))
    return marks


def _expand(paths):
    """(notebook, path relative to the folder it was found in) for every argument."""
    out = []
    for p in map(Path, paths):
        if p.is_dir():
            out += [(q, q.relative_to(p)) for q in sorted(p.rglob("*.ipynb"))
                    if ".ipynb_checkpoints" not in q.parts]
        else:
            out.append((p, Path(p.name)))
    return out


def grade_paths(paths, solutions=None, timeout=DEFAULT_TIMEOUT, jobs=1, grace=DEFAULT_GRACE,
                limits=None, feedback=None, require_sandbox=False, warn=None):
    """Grade notebooks (folders stand for the notebooks under them); return all marks.

    ``jobs`` submissions are graded at the same time, each in its own sandboxed kernel
    (started ahead by a pool of ``jobs`` kernels); the marks come back in the order of the
    paths. With ``feedback`` (a folder), one Markdown file per notebook is written there, at
    the notebook's path relative to its folder, once every kernel has been ended.

    Where the sandbox does not fully hold (no bubblewrap, no cgroup), ``warn`` (default: print
    to stderr) receives what does not; with ``require_sandbox`` grading is refused there
    (RuntimeError) instead.
    """
    solutions = Path(solutions) if solutions else course_root() / SOLUTIONS
    sources = load_sources(solutions)  # fail early on a broken solutions/ folder
    for source in sources.values():
        source.hints  # noqa: B018  (read and check every hints file before grading)
    limits = limits or Limits(memory=DEFAULT_MEMORY)
    tasks = _expand(paths)
    problems = sandbox_problems() if tasks else []
    if problems:
        if require_sandbox and not sandboxed():
            raise RuntimeError("no sandbox here: " + " ".join(problems))
        say = warn or (lambda text: print(text, file=sys.stderr))
        say("geolab-grade: WARNING: " + " ".join(problems))

    def one(task):
        details = {}
        marks = grade_notebook(task[0], sources, timeout, grace, limits, details)
        return marks, details

    # The pooled kernels' CPU limit: every cell of the longest notebook at its timeout.
    cells = max([len(s.nb.cells) for s in sources.values()] or [0])
    pool_limits = Limits(limits.cpu or timeout * (2 * cells + 52) + 30, limits.memory,
                         limits.files, limits.processes)
    with kernel_pool(pool_limits, min(max(1, jobs), max(1, len(tasks)))):
        if jobs <= 1 or len(tasks) <= 1:
            results = list(map(one, tasks))
        else:
            # Threads suffice: the student's code runs in the kernels, one per thread; the
            # tests run here, briefly, between the kernels' answers.
            from concurrent.futures import ThreadPoolExecutor

            with ThreadPoolExecutor(max_workers=jobs) as pool:
                results = list(pool.map(one, tasks))
    # Every kernel, and every process a kernel started, has been ended: now write.
    if feedback is not None:
        for task, (marks, details) in zip(tasks, results):
            write_feedback(feedback, task[1], task[0], marks, details)
    return [mark for marks, _ in results for mark in marks]


def format_table(marks):
    """The marks as a plain-text table, with a total per notebook."""
    rows = [("notebook", "question", "score", "max", "reason")]
    by_nb = {}
    for i, m in enumerate(marks):
        rows.append((m.notebook, m.question, f"{m.score:g}", f"{m.max_score:g}", m.reason))
        total = by_nb.setdefault(m.notebook, [0.0, 0.0])
        total[0] += m.score
        total[1] += m.max_score
        if i + 1 == len(marks) or marks[i + 1].notebook != m.notebook:
            rows.append(("", "total", f"{total[0]:g}", f"{total[1]:g}", ""))
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    lines = []
    for r in rows:
        lines.append("  ".join([r[0].ljust(widths[0]), r[1].ljust(widths[1]),
                                r[2].rjust(widths[2]), r[3].rjust(widths[3]), r[4]]).rstrip())
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="geolab-grade",
        description="Grade submitted exercise notebooks against solutions/ (hidden tests "
        "included). Each submission runs in its own sandboxed kernel; the tests run here.",
    )
    parser.add_argument("submissions", nargs="+", help="notebooks, or folders of notebooks")
    parser.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT,
                        help=f"seconds one cell may run before it is interrupted "
                        f"(default {DEFAULT_TIMEOUT})")
    parser.add_argument("--grace", type=float, default=DEFAULT_GRACE,
                        help="seconds an interrupted kernel has to come back before it is "
                        f"restarted (default {DEFAULT_GRACE})")
    parser.add_argument("--json", metavar="FILE", help="write the marks as a JSON list")
    parser.add_argument("--csv", metavar="FILE", help="write the marks as CSV")
    parser.add_argument("--feedback", metavar="DIR",
                        help="write one Markdown feedback file per notebook here (default: "
                        "feedback/ beside the --json or --csv file, if one is given)")
    parser.add_argument("--jobs", type=int, default=1,
                        help="how many submissions to grade at once (default 1)")
    parser.add_argument("--memory", type=float, default=DEFAULT_MEMORY,
                        help=f"memory limit of each kernel in MB (default {DEFAULT_MEMORY}; "
                        "0: none)")
    parser.add_argument("--require-sandbox", action="store_true",
                        help="refuse to grade where the kernels cannot be sandboxed with "
                        "bubblewrap (default: grade, with a warning naming what does not hold)")
    parser.add_argument("--solutions", metavar="DIR",
                        help=f"the solution notebooks (default: the course's {SOLUTIONS}/)")
    args = parser.parse_args(argv)
    if args.timeout <= 0:
        parser.error("--timeout must be positive")
    if args.grace <= 0:
        parser.error("--grace must be positive")
    if args.jobs < 1:
        parser.error("--jobs must be at least 1")
    feedback = args.feedback
    if feedback is None and (args.json or args.csv):
        feedback = Path(args.json or args.csv).resolve().parent / "feedback"

    limits = Limits(cpu=0, memory=args.memory)  # cpu 0: set per notebook (see grade_notebook)
    try:
        marks = grade_paths(args.submissions, args.solutions, args.timeout, args.jobs,
                            args.grace, limits, feedback, args.require_sandbox)
    except RuntimeError as error:
        if str(error).startswith("no sandbox here"):
            print(f"geolab-grade: {error}", file=sys.stderr)
            return 2
        raise
    if not marks:
        parser.error("no notebooks found in " + " ".join(args.submissions))
    print(format_table(marks))
    records = [asdict(m) for m in marks]
    if args.json:
        Path(args.json).write_text(json.dumps(records, indent=1) + "\n", encoding="utf-8")
    if args.csv:
        with open(args.csv, "w", newline="", encoding="utf-8") as fh:
            writer = csv.DictWriter(fh, fieldnames=FIELDS)
            writer.writeheader()
            writer.writerows(records)
    return 0


if __name__ == "__main__":
    sys.exit(main())
