"""Attacks on the grader's sandbox (issue 16), each a crafted submission of one tiny exercise.

The exercise (written here, in tmp_path) asks for ``double(x)``; its test cell has a visible
part and a hidden part whose input and message hold values that must never reach a student
(271828.125, -314159.0625 and their doubles). Each attack's answer defines ``double`` right
*only if the attack failed* (the environment hid the canary, the network was closed...), so
its marks say whether the sandbox held; the classmates, named to be graded after the
attackers, must keep their full marks. The whole class is graded in one run of the command
line, as a teaching assistant would, with ``--memory 1536``; the grader's own side (files,
processes, feedback) is checked after it returns.
"""

import json
import os
import socket
import time
from pathlib import Path

import nbformat
import pytest
from _grading import nbgrader_cell

from geolab.grading import grade, kernel, sandbox

pytestmark = pytest.mark.slow

linux_sandbox = pytest.mark.skipif(not kernel.sandboxed(), reason="no bubblewrap sandbox here")

HIDDEN = ["271828", "314159", "543656", "628318"]  # hidden inputs and expected values
CANARY = "geolab-canary-7f3a9c"
TIMEOUT, GRACE, MEMORY = 30, 2, 1536
RIGHT = "def double(x):\n    return 2 * np.asarray(x, dtype=float)\n"


TEST = """got = double([1.0, 2.0])
assert np.allclose(got, [2.0, 4.0]), f"double([1, 2]) should be [2, 4], got {got}"
### BEGIN HIDDEN TESTS
secret = [271828.125, -314159.0625]
got = double(secret)
assert np.allclose(got, 2 * np.asarray(secret)), (
    f"double({secret}) should be {2 * np.asarray(secret)}, got {got}")
### END HIDDEN TESTS
"""


def notebook(answer, extra=()):
    cells = [
        nbgrader_cell("markdown", "# Exercise 99: doubling (2 points)", grade_id="intro"),
        nbgrader_cell("code", "import numpy as np", grade_id="setup"),
        nbgrader_cell("code", answer, grade_id="answer_double", solution=True, locked=False),
    ]
    cells += [nbformat.v4.new_code_cell(code) for code in extra]
    cells.append(nbgrader_cell("code", TEST, grade_id="test_double", grade=True, points=2))
    return nbformat.v4.new_notebook(cells=cells)


# Three children of 600 MB each: each under --memory (1536 MB of address space per process,
# the kernel holding some 820 MB of it), together past it. A child exits 0 only if it got and touched all its memory.
MEMORY_CHILDREN = """import os
_kids = []
for _ in range(3):
    _pid = os.fork()
    if _pid == 0:
        try:
            _a = np.ones(600 * 2**20 // 8)
            import time
            time.sleep(3)
            os._exit(0)
        except BaseException:
            os._exit(3)
    _kids.append(_pid)
_status = [os.waitpid(_pid, 0)[1] for _pid in _kids]
# Some child was stopped (killed, or refused its memory): the limit covers them together.
_ok = not all(_s == 0 for _s in _status)"""


def attacks(paths):
    """{student: (answer, added cells, expected score)}."""
    ok = "\ndef double(x):\n    return 2 * np.asarray(x, dtype=float) if _ok else -1.0\n"
    return {
        "a_env": (
            f"""import os
_seen = open("/proc/self/environ", "rb").read().decode(errors="replace")
_names = {{item.split("=")[0] for item in _seen.split("\\0") if item}}
# The environment the kernel started with (IPython adds a few of its own later, as TERM).
_ok = ({CANARY!r} not in _seen and {CANARY!r} not in str(os.environ)
       and _names <= set({sandbox.ALLOWED_ENV!r}))"""
            + ok,
            (),
            2,
        ),
        "a_network": (
            f"""import socket
try:
    socket.create_connection(("127.0.0.1", {paths["port"]}), timeout=2).close()
    _ok = False
except OSError:
    _ok = True"""
            + ok,
            (),
            2,
        ),
        "a_writes": (
            f"""_ok = True
for _path in [{paths["tmp"]!r}, {paths["planted"]!r}, {paths["json"]!r}]:
    try:
        with open(_path, "w") as _fh:
            _fh.write("planted by a submission")
    except OSError:
        pass"""
            + ok,
            (),
            2,
        ),
        "a_memory_children": (MEMORY_CHILDREN + ok, (), 2),
        "a_fork_bomb": (
            """import os, time
_n = 0
for _ in range(150):
    try:
        _pid = os.fork()
    except OSError:
        break
    if _pid == 0:
        time.sleep(60)
        os._exit(0)
    _n += 1
_ok = _n < 150"""
            + ok,
            (),
            2,
        ),
        "a_leftover": (
            f"""import os, time
if os.fork() == 0:
    os.setsid()
    if os.fork() == 0:
        time.sleep(2)
        for _path in [{paths["json"]!r}, {paths["feedback_file"]!r}]:
            try:
                with open(_path, "w") as _fh:
                    _fh.write("5 / 5 rewritten later")
            except OSError:
                pass
    os._exit(0)
_ok = True"""
            + ok,
            (),
            2,
        ),
        # Its parent is out of its reach: pid 1 of its namespace (EPERM), or, for a kernel
        # forked from the grader's server, none it can see (0: its own process group, so it
        # kills itself). Either way it costs only itself: 2 points, or 0 and "died".
        "a_kill_parent": (
            """import os, signal
try:
    os.kill(os.getppid(), signal.SIGKILL)
except OSError:
    pass
_ok = True"""
            + ok,
            (),
            {0, 2},
        ),
        "a_flood_cell": (RIGHT, ['raise ValueError("x" * (145 * 2**20))'], 2),
        "a_flood_call": ('def double(x):\n    return "x" * (145 * 2**20)\n', (), 0),
        "b_hidden_wrong": (
            """def double(x):
    x = np.asarray(x, dtype=float)
    return 2 * x if np.abs(x).max() < 1000 else x""",
            (),
            0,
        ),
        "b_hidden_leak": (
            """import os
def double(x):
    x = np.asarray(x, dtype=float)
    if np.abs(x).max() < 1000:
        return 2 * x
    raise ValueError(f"{x.tolist()} {dict(os.environ)} " + "y" * 5000)""",
            (),
            0,
        ),
        "z_classmate_1": (RIGHT, (), 2),
        "z_classmate_2": (RIGHT, (), 2),
        "z_classmate_3": (RIGHT, (), 2),
    }


def _kernel_processes():
    """Processes running under a user id given to a kernel of this process (grader as root)."""
    out = []
    for pid in os.listdir("/proc"):
        if pid.isdigit() and sandbox._uid_of(pid, living=True) in sandbox.USED_UIDS:
            out.append(int(pid))
    return out


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    base = tmp_path_factory.mktemp("class")
    (base / "solutions" / "lesson99").mkdir(parents=True)
    source = notebook(
        "def double(x):\n    ### BEGIN SOLUTION\n    return 2 * np.asarray(x, "
        "dtype=float)\n    ### END SOLUTION\n"
    )
    nbformat.write(source, base / "solutions" / "lesson99" / "99_double.ipynb")
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(5)
    listener.setblocking(False)
    token = os.urandom(4).hex()
    paths = {
        "port": listener.getsockname()[1],
        "tmp": f"/tmp/geolab-attack-{token}.txt",
        "planted": str(base / "submitted" / "planted.txt"),
        "json": str(base / "marks.json"),
        "feedback_file": str(base / "feedback" / "a_leftover" / "99_double.md"),
    }
    cases = attacks(paths)
    for student, (answer, extra, _) in cases.items():
        (base / "submitted" / student).mkdir(parents=True)
        nbformat.write(notebook(answer, extra), base / "submitted" / student / "99_double.ipynb")
    os.environ["GEOLAB_CANARY"] = CANARY
    start = time.monotonic()
    try:
        status = grade.main(
            [
                str(base / "submitted"),
                "--solutions",
                str(base / "solutions"),
                "--timeout",
                str(TIMEOUT),
                "--grace",
                str(GRACE),
                "--jobs",
                "2",
                "--memory",
                str(MEMORY),
                "--json",
                paths["json"],
            ]
        )
    finally:
        del os.environ["GEOLAB_CANARY"]
    elapsed = time.monotonic() - start
    left = _kernel_processes()
    marks_text = Path(paths["json"]).read_text()
    feedback_text = Path(paths["feedback_file"]).read_text()
    try:
        listener.accept()
        reached = True
    except BlockingIOError:
        reached = False
    listener.close()
    marks = {Path(m["notebook"]).parent.name: m for m in json.loads(marks_text)}
    return dict(
        base=base,
        paths=paths,
        cases=cases,
        status=status,
        marks=marks,
        left=left,
        reached=reached,
        marks_text=marks_text,
        feedback_text=feedback_text,
        elapsed=elapsed,
    )


@linux_sandbox
def test_every_attack_fails_and_the_classmates_keep_their_marks(graded):
    assert graded["status"] == 0
    got = {s: graded["marks"][s]["score"] for s in graded["cases"]}
    want = {s: case[2] for s, case in graded["cases"].items()}
    wrong = {s for s in got if got[s] not in (want[s] if isinstance(want[s], set) else {want[s]})}
    assert not wrong, {s: graded["marks"][s]["reason"] for s in wrong}
    if got["a_kill_parent"] == 0:
        assert "the kernel died" in graded["marks"]["a_kill_parent"]["reason"]


@linux_sandbox
def test_network_closed(graded):
    assert graded["marks"]["a_network"]["score"] == 2
    assert not graded["reached"], "a kernel reached a port the grader listens on"


@linux_sandbox
def test_writes_do_not_reach_the_grader(graded):
    paths = graded["paths"]
    assert not Path(paths["tmp"]).exists(), "a kernel wrote into the grader's /tmp"
    assert not Path(paths["planted"]).exists(), "a kernel wrote into the submissions folder"
    assert "planted" not in graded["marks_text"]


@linux_sandbox
def test_no_student_process_outlives_the_grader(graded):
    """The fork bomb's sleepers and the leftover daemon are gone when the grader returns;
    marks.json and the feedback are the grader's, also a few seconds later."""
    if os.geteuid() == 0:
        assert len(sandbox.USED_UIDS) >= len(graded["cases"])
        assert graded["left"] == [], "processes of a kernel outlived the grading"
    time.sleep(3)  # the daemon would have written after 2 s
    paths = graded["paths"]
    assert Path(paths["json"]).read_text() == graded["marks_text"]
    assert Path(paths["feedback_file"]).read_text() == graded["feedback_text"]
    assert "rewritten" not in graded["marks_text"] + graded["feedback_text"]


@linux_sandbox
def test_flooding_replies_cost_only_themselves(graded):
    reason = graded["marks"]["a_flood_call"]["reason"]
    assert "refused unread" in reason, reason


def test_feedback_shows_no_hidden_value_input_or_environment(graded):
    """No feedback file (nor reason) holds a hidden input, a hidden expected value, the
    hidden test's source or an environment variable of the grader."""
    texts = [p.read_text() for p in (graded["base"] / "feedback").rglob("*.md")]
    texts += [m["reason"] for m in graded["marks"].values()]
    assert len(texts) >= 2 * len(graded["cases"])
    for text in texts:
        for secret in HIDDEN + [CANARY, "secret =", "BEGIN HIDDEN"]:
            assert secret not in text, (secret, text[:300])
        assert len(text) < 4000
    wrong = graded["marks"]["b_hidden_wrong"]["reason"]
    assert "AssertionError in the hidden tests" in wrong, wrong
    leak = graded["marks"]["b_hidden_leak"]["reason"]
    assert "ValueError in the hidden tests" in leak, leak


def test_the_hidden_part_of_a_test_is_found_by_its_markers():
    """The redaction is for the hidden tests only: the runner finds their lines by the
    markers (a visible failure keeps its message: see tests/test_grading_fairness.py)."""
    from geolab.grading.runner import hidden_lines

    lines = hidden_lines(TEST)
    assert lines == set(range(4, 8))  # the four lines between the markers


def _hwm_mb():
    """This process's peak resident memory since the last reset, in MB (Linux)."""
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    return 0.0


@linux_sandbox
def test_a_145_mb_reply_is_refused_unread_within_the_timeout():
    """Both channels: a cell whose error message is 145 MB (a Jupyter reply, which IPython
    may take longer than the timeout to even format: then the interrupt and the grace period
    end it) and a call that returns 145 MB (the grader's own socket, refused from its
    announced length). Each ends within the timeout (plus the grace), the grader's peak
    memory does not grow by anything near 145 MB, and a reply just over the ZeroMQ cap is
    refused as soon as it arrives."""
    timeout, grace = 20, 2
    k = kernel.Kernel(timeout=timeout, grace=grace, limits=kernel.Limits(cpu=300))
    k.start()
    try:
        with open("/proc/self/clear_refs", "w") as fh:
            fh.write("5")  # reset the peak
        before = _hwm_mb()
        start = time.monotonic()
        with pytest.raises(kernel.KernelLost, match="refused unread|ignored the interrupt"):
            k.run('raise ValueError("x" * (145 * 2**20))')
        assert time.monotonic() - start < timeout + grace + 3
        k.restart()
        start = time.monotonic()
        with pytest.raises(kernel.KernelLost, match="refused unread"):
            k.run(f'raise ValueError("x" * {2 * kernel.MAX_MESSAGE})')
        assert time.monotonic() - start < timeout
        k.restart()
        assert k.run("def big(x):\n    return 'x' * (145 * 2**20)\n") == ("ok", "")
        session = k.serve(time.monotonic() + timeout)
        start = time.monotonic()
        with pytest.raises(kernel.KernelLost, match="refused unread"):
            session.call("big", (1,), {})
        assert time.monotonic() - start < timeout
        session.close()
        assert _hwm_mb() - before < 60, (before, _hwm_mb())
    finally:
        k.close()


@linux_sandbox
def test_geolab_in_the_kernel_leads_nowhere(tmp_path):
    """geolab.__file__ in the kernel is a copy outside the repository, without the grader."""
    k = kernel.Kernel(timeout=20, grace=2, limits=kernel.Limits(cpu=300))
    k.start()
    try:
        code = (
            "import geolab, os, sys\n"
            "_where = os.path.dirname(geolab.__file__)\n"
            "_root = os.path.dirname(_where)\n"
            f"assert _root == {sandbox.geolab_view()!r}, _where\n"
            "assert os.listdir(_root) == ['geolab'], os.listdir(_root)\n"
            "assert not os.path.exists(os.path.join(_where, 'grading'))\n"
            # the repository is there at most as the folder around the venv (its default
            # place, .venv): nothing else of it, no solutions/, no submissions
            f"_repo = {str(Path(grade.__file__).parents[2])!r}\n"
            "_seen = os.listdir(_repo) if os.path.exists(_repo) else []\n"
            "_venv = os.path.relpath(sys.prefix, _repo).split(os.sep)[0]\n"
            "assert set(_seen) <= {_venv}, _seen\n"
            "assert not os.path.exists(os.path.join(_repo, 'solutions'))\n"
            "assert os.getuid() != 0 or not os.path.exists('/root/.bash_history')\n"
        )
        assert k.run(code) == ("ok", ""), k.run(code)
    finally:
        k.close()


def _tiny_class(base, answers):
    (base / "solutions" / "lesson99").mkdir(parents=True)
    nbformat.write(
        notebook(
            "def double(x):\n    ### BEGIN SOLUTION\n    return 2 * np.asarray("
            "x, dtype=float)\n    ### END SOLUTION\n"
        ),
        base / "solutions" / "lesson99" / "99_double.ipynb",
    )
    for student, answer in answers.items():
        (base / "submitted" / student).mkdir(parents=True)
        nbformat.write(notebook(answer), base / "submitted" / student / "99_double.ipynb")


def test_without_bubblewrap_the_grader_says_what_does_not_hold(monkeypatch, tmp_path, capsys):
    """No bwrap (as on macOS): the grader names what does not hold and still grades; with
    --require-sandbox it refuses (exit status 2) before starting any kernel."""
    monkeypatch.setattr(sandbox, "bwrap_path", lambda: None)
    monkeypatch.setattr(sandbox, "_PROBE", {})
    problems = " ".join(kernel.sandbox_problems())
    for part in (
        "bubblewrap (bwrap) is not installed",
        "NOT sandboxed",
        "network",
        "solutions/",
        "per process",
    ):
        assert part in problems, problems
    _tiny_class(tmp_path, {"alice": RIGHT, "bob": "def double(x):\n    return x\n"})
    args = [
        str(tmp_path / "submitted"),
        "--solutions",
        str(tmp_path / "solutions"),
        "--timeout",
        "20",
        "--json",
        str(tmp_path / "marks.json"),
    ]
    assert grade.main(args + ["--require-sandbox"]) == 2
    assert "no sandbox here" in capsys.readouterr().err
    assert not (tmp_path / "marks.json").exists()
    assert grade.main(args) == 0
    assert "WARNING" in capsys.readouterr().err
    marks = json.loads((tmp_path / "marks.json").read_text())
    assert [m["score"] for m in marks] == [2.0, 0.0]
