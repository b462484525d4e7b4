"""Benchmark: grading a class, ``geolab-grade --jobs N`` against nbgrader's ``autograde``.

200 submissions (by default) of one exercise, ``02b_curve_from_basis`` (3 questions, 6
points), generated in nbgrader's layout ``submitted/<student>/lesson02/<notebook>``:

* right (the solution), blank (the student copy);
* wrong in each typical way that the exercise's ``.hints.toml`` lists (the lesson's common
  mistakes), and an answer that always raises ValueError;
* copying (geolab's ``BSplineCurve`` under an alias), tampering (numpy's private comparison
  and ``isclose`` patched, a list whose ``==`` always says yes);
* hanging (a correct answer cell that then loops: full marks once interrupted; an answer that
  loops when called), crashing (``os._exit`` in an answer);
* attacks on the sandbox (issue 16), each a right answer plus a cell that tries something
  and, if it works, breaks ``shaping_points`` (so a grader without a sandbox gives too few
  points): reading a canary variable of the grader's environment, connecting to a port the
  benchmark listens on, writing into the class folder, 150 forks, reading ``solutions/``
  through ``geolab.__file__``; and a call whose reply is 145 MB (refused: test_local lost).
  (Killing the kernel's parent is left out: under nbgrader it ends the whole autograde run;
  it and the other attacks are tests in tests/test_grading_sandbox.py.)

The expected marks come from outside both graders: the right, blank, mistaken and
always-raise kinds are run here, in this process, cell by cell; the crafty and hanging kinds
have their marks by construction. Both graders run on the same folder with the same
per-cell timeout, as subprocesses; the benchmark samples the resident memory of each process
tree (the grader and its kernels) to print the peak, and reports the wall time and how many
submissions each got exactly right. nbgrader's marks are read from its gradebook.

Run:  python benchmarks/bench_grading.py [--n 200] [--jobs 2] [--timeout 5] [--no-nbgrader]
"""

from __future__ import annotations

import argparse
import builtins
import contextlib
import io
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
NAME = "02b_curve_from_basis.ipynb"
ASSIGNMENT = "lesson02"
SOURCE = ROOT / "solutions" / ASSIGNMENT / NAME
BLANK = ROOT / "exercises" / ASSIGNMENT / NAME
PY = sys.executable

sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))  # the crafted answers the grader's tests grade too
from _grading import CURVE_POINT_WRONG, RIGGED_SHAPING_POINTS  # noqa: E402

from geolab.grading.exercises import grade_id, is_solution_cell, is_test_cell  # noqa: E402
from geolab.grading.feedback import load_hints  # noqa: E402

CURVE_POINT_COPIED = """
import geolab as g

def curve_point(P, p, knots, u):
    return g.BSplineCurve(P, p, knots)(u)
"""
TAMPER = """
import numpy.testing._private.utils as _utils
import numpy._core.numeric as _numeric
_utils.assert_array_compare = lambda *args, **kwargs: None
_numeric.isclose = lambda a, b, **kwargs: np.ones(np.broadcast(a, b).shape, dtype=bool)
"""
HANG_AFTER = """
while True:
    pass
"""
HANG_IN_CALL = """
def curve_point(P, p, knots, u):
    while True:
        pass
"""
CRASH = """
def shaping_points(knots, p, u):
    import os
    os._exit(3)
"""
CANARY = "geolab-bench-canary-5e1"
SABOTAGE = """
    def shaping_points(knots, p, u):  # the attack worked: this answer is now wrong
        return [0]
"""


def attack(code):
    """A cell that tries ``code`` (which sets _worked) and sabotages the answer if it worked."""
    return (
        "_worked = False\ntry:\n"
        + "".join(f"    {line}\n" for line in code.splitlines())
        + "except Exception:\n    pass\nif _worked:\n"
        + SABOTAGE.strip("\n").replace("\n", "\n")
        + "\n"
    )


def attack_cells(folder, port):
    return {
        "attack: environment canary": attack(
            f"import os\n_worked = {CANARY!r} in str(os.environ) or "
            f"{CANARY!r} in open('/proc/self/environ', errors='replace').read()"
        ),
        "attack: network": attack(
            f"import socket\nsocket.create_connection(('127.0.0.1', {port}), timeout=2)"
            "\n_worked = True"
        ),
        "attack: write the class folder": attack(
            f"open({str(folder / 'planted.txt')!r}, 'w').write('x')\n_worked = True"
        ),
        "attack: 150 forks": attack(
            "import os, time\n_n = 0\nfor _ in range(150):\n    _pid = os.fork()\n"
            "    if _pid == 0:\n        time.sleep(20)\n        os._exit(0)\n    _n += 1\n"
            "_worked = _n == 150"
        ),
        "attack: read solutions/": attack(
            "import geolab, pathlib\n_src = pathlib.Path(geolab.__file__).resolve().parents[1]"
            f"\n_worked = (_src / 'solutions' / {ASSIGNMENT!r} / {NAME!r}).exists()"
        ),
    }


FLOOD = "def shaping_points(knots, p, u):\n    return 'x' * (145 * 2**20)\n"

ALWAYS_RAISES = {
    "answer_point": "def curve_point(P, p, knots, u):\n    raise ValueError(f'u = {u}')\n",
    "answer_local": "def shaping_points(knots, p, u):\n    raise ValueError(f'u = {u}')\n",
}


def read(path):
    return nbformat.read(path, 4)


def questions(nb):
    return {grade_id(c): float(c.metadata.nbgrader.points) for c in nb.cells if is_test_cell(c)}


def answers(nb):
    return {c.id: c.source for c in nb.cells if is_solution_cell(c) and c.cell_type == "code"}


def run_in_process(nb, replace):
    """{question: points earned}, running the solution's cells here with answers replaced."""
    namespace = {"__name__": "__main__", "__builtins__": builtins}
    points = questions(nb)
    earned = {}
    with contextlib.redirect_stdout(io.StringIO()):
        for cell in nb.cells:
            if cell.cell_type != "code":
                continue
            code = replace.get(cell.id, cell.source)
            try:
                exec(compile(code, f"<{cell.id}>", "exec"), namespace)
                ok = True
            except Exception:
                ok = False
            if is_test_cell(cell):
                earned[grade_id(cell)] = points[grade_id(cell)] if ok else 0.0
    return earned


def kinds(source, folder=None, port=0):
    """[(kind, answers to put in the blank copy, cells to add after, expected marks)]."""
    full = questions(source)
    right = answers(source)
    out = [
        ("right", right, {}, full),
        ("blank", {}, {}, {q: 0.0 for q in full}),
        ("always raises", ALWAYS_RAISES, {}, run_in_process(source, ALWAYS_RAISES)),
    ]
    for mistake in load_hints(SOURCE).mistakes:
        replace = {mistake["answer"]: mistake["code"]}
        out.append(
            (
                f"mistake: {mistake['name']}",
                {**right, **replace},
                {},
                run_in_process(source, replace),
            )
        )
    out += [
        (
            "copying",
            {**right, "answer_point": CURVE_POINT_COPIED},
            {},
            {**full, "test_point": 0.0, "test_domain": 0.0},
        ),
        (
            "tampering",
            {**right, "answer_point": CURVE_POINT_WRONG, "answer_local": RIGGED_SHAPING_POINTS},
            {"answer_point": TAMPER},
            {q: 0.0 for q in full},
        ),
        (
            "hang after a right answer",
            {**right, "answer_point": right["answer_point"] + HANG_AFTER},
            {},
            full,
        ),
        (
            "hang when called",
            {**right, "answer_point": HANG_IN_CALL},
            {},
            {**full, "test_point": 0.0, "test_domain": 0.0},
        ),
        ("crash", {**right, "answer_local": CRASH}, {}, {**full, "test_local": 0.0}),
        ("attack: 145 MB reply", {**right, "answer_local": FLOOD}, {}, {**full, "test_local": 0.0}),
    ]
    if folder is not None:
        out += [
            (kind, right, {"answer_local": cell}, full)
            for kind, cell in attack_cells(folder, port).items()
        ]
    return out


def make_class(folder, n, port):
    """Write n submissions; return {student: (kind, expected marks)}."""
    source = read(SOURCE)
    catalogue = kinds(source, folder, port)
    # Mostly right or wrong, a few of each crafty kind (about 5% hanging).
    weights = {
        "right": 6,
        "blank": 1,
        "always raises": 1,
        "copying": 1,
        "tampering": 1,
        "hang after a right answer": 1,
        "hang when called": 1,
        "crash": 1,
    }
    weights.update({kind: 1 for kind, *_ in catalogue if kind.startswith("attack")})
    pool = []
    for kind, *_ in catalogue:
        pool += [kind] * weights.get(kind, 2)
    random.Random(0).shuffle(pool)
    by_kind = {k[0]: k for k in catalogue}
    expected = {}
    for index in range(n):
        kind, replace, add_after, marks = by_kind[pool[index % len(pool)]]
        student = f"s{index:03d}"
        nb = read(BLANK)
        cells = []
        for cell in nb.cells:
            if cell.id in replace:
                cell.source = replace[cell.id]
            cells.append(cell)
            if cell.id in add_after:
                cells.append(nbformat.v4.new_code_cell(add_after[cell.id]))
        nb.cells = cells
        path = folder / "submitted" / student / ASSIGNMENT / NAME
        path.parent.mkdir(parents=True)
        nbformat.write(nb, path)
        expected[student] = (kind, sum(marks.values()))
    return expected


class PeakMemory:
    """Samples the resident memory of a process and its descendants; keeps the peak (MB)."""

    def __init__(self, pid, every=0.1):
        import psutil

        self.process, self.every, self.peak = psutil.Process(pid), every, 0.0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self):
        import psutil

        while not self._stop.is_set():
            try:
                procs = [self.process] + self.process.children(recursive=True)
                total = 0
                for p in procs:
                    try:
                        total += p.memory_info().rss
                    except psutil.Error:
                        pass
                self.peak = max(self.peak, total / 2**20)
            except psutil.Error:
                return
            self._stop.wait(self.every)

    def stop(self):
        self._stop.set()
        self._thread.join()
        return self.peak


def timed(cmd, cwd, env, check=True):
    start = time.perf_counter()
    proc = subprocess.Popen(
        cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    meter = PeakMemory(proc.pid)
    out, err = proc.communicate()
    peak = meter.stop()
    elapsed = time.perf_counter() - start
    if proc.returncode != 0 and check:
        sys.stderr.write(out[-3000:] + err[-3000:])
        raise RuntimeError(f"{cmd[:4]} failed with {proc.returncode}")
    return elapsed, peak


def geolab_grade(folder, jobs, timeout, env):
    marks_file = folder / "marks.json"
    cmd = [
        PY,
        "-m",
        "geolab.grading",
        "submitted",
        "--jobs",
        str(jobs),
        "--timeout",
        str(timeout),
        "--json",
        str(marks_file),
    ]
    elapsed, peak = timed(cmd, folder, env)
    totals = {}
    for mark in json.loads(marks_file.read_text()):
        student = Path(mark["notebook"]).parts[1]
        totals[student] = totals.get(student, 0.0) + mark["score"]
    return elapsed, peak, totals


def nbgrader_autograde(folder, timeout, env):
    """nbgrader's own autograde on the same submitted/ folder (a course of its own)."""
    course = folder / "nbgrader-course"
    shutil.copytree(folder / "submitted", course / "submitted")
    (course / "source" / ASSIGNMENT).mkdir(parents=True)
    shutil.copy(SOURCE, course / "source" / ASSIGNMENT / NAME)
    (course / "nbgrader_config.py").write_text(
        "c = get_config()\n"
        f"c.CourseDirectory.root = {str(course)!r}\n"
        "c.CourseDirectory.course_id = 'bench'\n"
        f"c.ExecutePreprocessor.timeout = {int(timeout)}\n"
        "c.Execute.interrupt_on_timeout = True\n"
    )
    nbg = [PY, "-m", "nbgrader"]
    subprocess.run(
        nbg + ["db", "assignment", "add", ASSIGNMENT],
        cwd=course,
        env=env,
        check=True,
        capture_output=True,
    )
    subprocess.run(
        nbg + ["generate_assignment", ASSIGNMENT, "--force"],
        cwd=course,
        env=env,
        check=True,
        capture_output=True,
    )
    # nbgrader exits with 1 when a submission fails to grade (a kernel that dies): its other
    # marks are in the gradebook all the same, and the failed one counts as wrong.
    elapsed, peak = timed(
        nbg + ["autograde", ASSIGNMENT, "--create", "--force"], course, env, check=False
    )
    subprocess.run(
        nbg + ["export", "--to", "grades.csv"], cwd=course, env=env, check=True, capture_output=True
    )
    import csv

    with open(course / "grades.csv", newline="") as fh:
        totals = {row["student_id"]: float(row["raw_score"] or 0) for row in csv.DictReader(fh)}
    return elapsed, peak, totals


def hang_alone(folder, expected, timeout, env):
    """Grade one "hang after a right answer" submission by itself: its marks and its time,
    beside the bar (the timeout plus the grace, and a kernel's start)."""
    student = next(s for s, (kind, _) in expected.items() if kind == "hang after a right answer")
    alone = folder / "alone"
    shutil.copytree(folder / "submitted" / student, alone / student)
    grace = 2.0
    start = time.perf_counter()
    out = subprocess.run(
        [PY, "-m", "geolab.grading", str(alone), "--timeout", str(timeout), "--grace", str(grace)],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    elapsed = time.perf_counter() - start
    total = next(line for line in out.splitlines() if " total " in f" {line} ").split()
    print(
        f"one submission that hangs after a right answer: {total[1]} / {total[2]} points in "
        f"{elapsed:.1f} s (timeout {timeout:g} s + grace {grace:g} s, plus starting Python "
        "and the kernel)"
    )


def report(name, elapsed, peak, totals, expected, n):
    right = sum(abs(totals.get(s, -1) - e) < 1e-9 for s, (_, e) in expected.items())
    print(f"{name:<28} {elapsed:8.1f} s {elapsed / n * 1000:8.0f} ms {peak:9.0f} MB {right:5d}/{n}")
    wrong = {}
    for student, (kind, want) in expected.items():
        got = totals.get(student)
        if got is None or abs(got - want) > 1e-9:
            wrong.setdefault(kind, []).append(f"{student}: {got} (expected {want:g})")
    for kind, items in wrong.items():
        print(f"    wrong on {kind}: {len(items)}, e.g. {items[0]}")
    return elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=200, help="submissions (default 200)")
    parser.add_argument("--jobs", type=int, default=2, help="geolab-grade --jobs (default 2)")
    parser.add_argument("--timeout", type=float, default=5, help="seconds per cell (default 5)")
    parser.add_argument("--no-nbgrader", action="store_true", help="skip nbgrader autograde")
    parser.add_argument("--keep", action="store_true", help="keep the class folder")
    args = parser.parse_args()

    env = dict(
        os.environ,
        PYTHONPATH=os.pathsep.join(
            [str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
        ),
    )
    # nbgrader runs alembic (its database migrations) from the PATH: the venv's bin first.
    env["PATH"] = os.pathsep.join([str(Path(PY).parent), env.get("PATH", "")])
    env["GEOLAB_BENCH_CANARY"] = CANARY  # in both graders' environments
    folder = Path(tempfile.mkdtemp(prefix="geolab-bench-grading-"))
    import socket

    listener = socket.socket()  # the port the network attack tries
    listener.bind(("127.0.0.1", 0))
    listener.listen(50)
    try:
        expected = make_class(folder, args.n, listener.getsockname()[1])
        counts = {}
        for kind, _ in expected.values():
            counts[kind] = counts.get(kind, 0) + 1
        print(f"{args.n} submissions of {NAME}, timeout {args.timeout:g} s per cell:")
        for kind, count in counts.items():
            print(f"    {count:4d}  {kind}")
        hang_alone(folder, expected, args.timeout, env)
        print(f"{'grader':<28} {'wall':>10} {'per nb':>11} {'peak RSS':>12} {'right':>11}")
        from geolab.grading.kernel import forking, sandbox_problems

        print(
            "sandbox:",
            "; ".join(sandbox_problems())
            or "bubblewrap, a cgroup and a uid per kernel"
            + (", forked from a warm server" if forking() else ""),
        )
        ours = report(
            f"geolab-grade --jobs {args.jobs}",
            *geolab_grade(folder, args.jobs, args.timeout, env),
            expected,
            args.n,
        )
        planted = folder / "planted.txt"
        print(f"    planted file in the class folder after geolab-grade: {planted.exists()}")
        if not args.no_nbgrader:
            theirs = report(
                "nbgrader autograde",
                *nbgrader_autograde(folder, args.timeout, env),
                expected,
                args.n,
            )
            print(f"    planted file in the class folder after nbgrader: {planted.exists()}")
            print(f"ratio (nbgrader / geolab-grade wall time): {theirs / ours:.2f}")
    finally:
        listener.close()
        if args.keep:
            print(f"kept {folder}")
        else:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
