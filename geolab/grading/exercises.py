"""Course tooling: generate the student copies in ``exercises/`` from ``solutions/``.

    python -m geolab.grading.exercises generate        # rewrite exercises/ from solutions/
    python -m geolab.grading.exercises check           # exit 1 if exercises/ is stale or leaks
    python -m geolab.grading.exercises run-solutions   # re-execute solutions/ in place (outputs)

``solutions/<assignment>/<name>.ipynb`` is the only copy anyone edits. It follows nbgrader's
conventions: answer regions between ``### BEGIN SOLUTION`` and ``### END SOLUTION`` in cells
marked as solution cells, graded test cells with points, and hidden tests between
``### BEGIN HIDDEN TESTS`` and ``### END HIDDEN TESTS`` (see ``solutions/README.md``).

``generate`` runs nbgrader's own generate step (``nbgrader generate_assignment --no-db --force``)
on every assignment folder, with the course's ``nbgrader_config.py``: nbgrader's preprocessors
lock the cells, replace every solution region by ``# YOUR CODE HERE`` and
``raise NotImplementedError()``, drop the hidden tests, clear all outputs and compute the cell
checksums. No stripping is done here, so the copies in the repository are exactly those that
nbgrader releases on JupyterHub. The result depends only on the solution notebooks: nbgrader
writes no timestamps into a release, its checksums are hashes of the cells, and nbformat writes
JSON with sorted keys.

Hints files (``NN_name.hints.toml``) stay in ``solutions/``: ``nbgrader_config.py`` ignores
them, and :func:`find_leaks` reports one found in ``exercises/``.

This module knows notebooks, not geometry; ``import geolab`` does not load it.
"""

from __future__ import annotations

import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import nbformat

from .._headless import HEADLESS_3D
from .markers import HIDDEN_BEGIN, HIDDEN_END, SOLUTION_BEGIN, SOLUTION_END, regions

__all__ = [
    "course_root",
    "assignments",
    "solution_notebooks",
    "generate",
    "stale_files",
    "find_leaks",
    "run_solutions",
    "is_solution_cell",
    "is_test_cell",
    "grade_id",
    "main",
]

#: The folders of the course directory (the names nbgrader_config.py gives nbgrader).
SOLUTIONS = "solutions"
EXERCISES = "exercises"

#: How long one cell of a solution may run when the solutions are re-executed.
SOLUTION_CELL_TIMEOUT = 120

#: Headless plotting for every kernel the grading package starts, so that a kernel started
#: outside pytest renders off screen too: the one definition of ``geolab/_headless.py``, which
#: conftest.py and course.py read as well.
HEADLESS = HEADLESS_3D


# -- the course directory --------------------------------------------------------------------
def course_root(start=None):
    """The course directory: the nearest folder holding ``nbgrader_config.py`` and ``solutions/``.

    Searched upwards from ``start`` (default: the working directory), then from the folder
    above this package (a clone of the repository with geolab installed in editable mode).
    """
    candidates = [Path(start or os.getcwd()).resolve()]
    candidates.append(Path(__file__).resolve().parents[2])
    for base in candidates:
        for folder in [base, *base.parents]:
            if (folder / "nbgrader_config.py").is_file() and (folder / SOLUTIONS).is_dir():
                return folder
    raise FileNotFoundError(
        "no course directory found (a folder with nbgrader_config.py and solutions/); "
        "run this inside the geolab repository or pass --course DIR"
    )


def assignments(root):
    """The assignment ids: the folders of ``solutions/`` that hold notebooks, sorted."""
    src = Path(root) / SOLUTIONS
    return sorted(d.name for d in src.iterdir() if d.is_dir() and any(d.glob("*.ipynb")))


def solution_notebooks(root):
    """Every solution notebook, as paths sorted by assignment then name."""
    src = Path(root) / SOLUTIONS
    return [nb for a in assignments(root) for nb in sorted((src / a).glob("*.ipynb"))]


# -- nbgrader cell metadata ------------------------------------------------------------------
def _nbgrader(cell):
    meta = cell.get("metadata", {}).get("nbgrader", {})
    return meta if isinstance(meta, dict) else {}


def grade_id(cell):
    """The nbgrader ``grade_id`` of a cell, or None."""
    value = _nbgrader(cell).get("grade_id")
    return value if isinstance(value, str) and value else None


def is_solution_cell(cell):
    """A cell in which the student writes (nbgrader "solution" cell)."""
    return bool(_nbgrader(cell).get("solution"))


def is_test_cell(cell):
    """An autograded test cell: a code cell that is an nbgrader "grade" cell with points."""
    meta = _nbgrader(cell)
    return cell.get("cell_type") == "code" and bool(meta.get("grade")) and not meta.get("solution")


# -- generating ------------------------------------------------------------------------------
def _nbgrader_env():
    env = dict(os.environ, **HEADLESS)
    env.setdefault("PYTHONHASHSEED", "0")
    return env


def generate(root=None, output=None, quiet=True):
    """Write the student copy of every assignment with nbgrader's generate step.

    Parameters
    ----------
    root : path, optional
        The course directory (default: :func:`course_root`).
    output : path, optional
        Where the copies go (default: ``exercises/`` of the course). Assignment folders there
        whose source is gone are removed.
    quiet : bool
        Hide nbgrader's log unless it fails.

    Returns
    -------
    written : list of Path
        The notebooks written, sorted.
    """
    root = Path(root) if root else course_root()
    out = Path(output).resolve() if output else root / EXERCISES
    out.mkdir(parents=True, exist_ok=True)
    ids = assignments(root)
    if ids:
        # One nbgrader run for all assignments: the assignment id is a glob to nbgrader.
        cmd = [
            sys.executable,
            "-m",
            "nbgrader",
            "generate_assignment",
            "*",
            "--no-db",
            "--force",
            f"--CourseDirectory.release_directory={out}",
        ]
        proc = subprocess.run(cmd, cwd=root, env=_nbgrader_env(), capture_output=True, text=True)
        if proc.returncode != 0 or not quiet:
            sys.stderr.write(proc.stdout + proc.stderr)
        if proc.returncode != 0:
            raise RuntimeError("nbgrader generate_assignment failed (see its log above)")
    for folder in sorted(out.iterdir()):
        if folder.is_dir() and folder.name not in ids and any(folder.glob("*.ipynb")):
            shutil.rmtree(folder)  # an assignment whose source was removed
    return sorted(p for aid in ids for p in (out / aid).glob("*.ipynb"))


def _tree(folder):
    folder = Path(folder)
    if not folder.is_dir():
        return set()
    return {
        p.relative_to(folder).as_posix()
        for p in folder.rglob("*")
        if p.is_file()
        and p.name != ".gitkeep"
        and ".ipynb_checkpoints" not in p.parts
        and "__pycache__" not in p.parts
    }


def stale_files(root=None):
    """Regenerate into a temporary folder and list what differs from ``exercises/``.

    Returns a sorted list of relative paths that are missing, extra or different (empty when
    ``exercises/`` is exactly what :func:`generate` writes).
    """
    root = Path(root) if root else course_root()
    with tempfile.TemporaryDirectory(prefix="geolab-exercises-") as tmp:
        generate(root, tmp)
        fresh, committed = _tree(tmp), _tree(root / EXERCISES)
        differ = {
            name
            for name in fresh & committed
            if not filecmp.cmp(Path(tmp) / name, root / EXERCISES / name, shallow=False)
        }
        return sorted((fresh ^ committed) | differ)


# -- checking a student copy -----------------------------------------------------------------
def _regions(source, begin, end):
    """(inside, outside): the lines between begin/end markers and all other lines."""
    inside, outside = regions(source, begin, end)
    return [line for _, line in inside], [line for _, line in outside]


def find_leaks(solution_nb, student_nb):
    """Everything of a solution notebook that must not reach its student copy.

    Lists (as readable strings) every line that occurs only inside a solution region or a
    hidden-test region of the source and yet appears in the student copy, any nbgrader marker
    left in the copy, and any code cell of the copy with outputs or an execution count.
    """
    secret, public = set(), set()
    for cell in solution_nb.cells:
        src = cell.source
        hidden, rest = _regions(src, HIDDEN_BEGIN, HIDDEN_END)
        solution, rest = _regions("\n".join(rest), SOLUTION_BEGIN, SOLUTION_END)
        secret.update(line.strip() for line in hidden + solution if line.strip())
        public.update(line.strip() for line in rest if line.strip())
    secret -= public
    problems = []
    for index, cell in enumerate(student_nb.cells):
        where = f"cell {index} ({cell.get('id', '?')})"
        for line in cell.source.splitlines():
            text = line.strip()
            if text in secret:
                problems.append(f"{where}: solution or hidden-test line {text!r}")
            elif text in (SOLUTION_BEGIN, SOLUTION_END, HIDDEN_BEGIN, HIDDEN_END):
                problems.append(f"{where}: nbgrader marker {text!r} left in")
        if cell.cell_type == "code" and (cell.get("outputs") or cell.get("execution_count")):
            problems.append(f"{where}: has outputs or an execution count")
    return problems


# -- executing the solutions -----------------------------------------------------------------
def run_solutions(root=None, notebooks=None, timeout=SOLUTION_CELL_TIMEOUT):
    """Re-execute solution notebooks in place, top to bottom in a fresh kernel each.

    Outputs are stored (strict nbval compares them); per-cell timing metadata is not, so that
    running twice gives the same file. Returns the paths executed.
    """
    from ._notebooks import execute_in_place

    root = Path(root) if root else course_root()
    paths = [Path(p).resolve() for p in notebooks] if notebooks else solution_notebooks(root)
    for path in paths:
        nb = execute_in_place(path, timeout)
        path.write_text(nbformat.writes(nb) + "\n", encoding="utf-8")
    return paths


# -- command line ----------------------------------------------------------------------------
def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python -m geolab.grading.exercises",
        description="Generate and check the student copies (exercises/) of solutions/.",
    )
    parser.add_argument("--course", help="the course directory (default: found from here)")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("generate", help="rewrite exercises/ from solutions/ with nbgrader")
    sub.add_parser("check", help="fail if exercises/ differs from a fresh generate, or leaks")
    run = sub.add_parser("run-solutions", help="re-execute solution notebooks in place")
    run.add_argument("notebooks", nargs="*", help="solution notebooks (default: all)")
    args = parser.parse_args(argv)
    root = course_root(args.course)

    if args.command == "generate":
        for path in generate(root):
            print(path.relative_to(root).as_posix())
        return 0
    if args.command == "run-solutions":
        for path in run_solutions(root, args.notebooks or None):
            print(f"executed {path}")
        return 0
    problems = [f"stale: {name}" for name in stale_files(root)]
    for src in solution_notebooks(root):
        copy = root / EXERCISES / src.parent.name / src.name
        if copy.is_file():
            leaks = find_leaks(nbformat.read(src, 4), nbformat.read(copy, 4))
            problems += [f"{copy.relative_to(root).as_posix()}: {p}" for p in leaks]
    for line in problems:
        print(line)
    if problems:
        print(
            "run `python -m geolab.grading.exercises generate` and commit exercises/",
            file=sys.stderr,
        )
        return 1
    print("exercises/ is up to date and leaks nothing")
    return 0


if __name__ == "__main__":
    sys.exit(main())
