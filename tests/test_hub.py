"""A class rehearsal on a real JupyterHub (README, "For instructors"; issue 19).

One hub runs the course's own configuration, ``hub/jupyterhub_config.py``, loaded unchanged
and then overlaid (``_overlay`` below) with only what a test must change:

* ports and folders: everything on 127.0.0.1 on free ports, the database, the proxy's pid file
  and the students' home directories in a temporary folder;
* logins: JupyterHub's dummy authenticator (any name, no password), and an API token for the
  rehearsal (a service with admin scopes), as the instructor's script would have;
* the spawner: ``SimpleLocalProcessSpawner``: every student's server is a process of the user
  running the test, with its own home folder. The system-user ``LocalProcessSpawner`` would
  need five Unix accounts made (and removed) on the machine, and CI runs as root in a
  container where that would change the machine for everyone; the rehearsal is about the
  hub, the course and the culling, which are the same either way;
* the culling times, shortened so that culling happens within the test: kernels idle 20 s
  (checked every 5 s) instead of 1200 s (120 s); servers idle 40 s (every 10 s) instead of
  3600 s (300 s); servers report their activity every 5 s instead of 300 s.

The proxy is configurable-http-proxy from npm, installed on the first run into a cache folder
(``$GEOLAB_HUB_CACHE``, default ``~/.cache/geolab/hub``) from ``hub/package-lock.json`` with
``npm ci``; node 20 or newer is needed.

The rehearsal, with five students:

1. each is created through the hub's REST API and gets a server;
2. each opens the course's nbgitpuller link, which clones the course from a bare git repository
   made in the temporary folder from this checkout (no network);
3. each opens two lessons through the kernel API and runs their first code cells over the
   kernel's websocket, as JupyterLab would; the memory of each student's server (the server
   and its kernels, with psutil) is recorded and printed;
4. one student edits a lesson, the instructor pushes a change to the same lesson and a new
   file, and the student opens the link again: the edit is kept, the new file arrives;
5. each student answers exercise 1 (some correctly, some not); the instructor collects the
   notebooks from the home folders and grades them with ``geolab-grade``, one marks file per
   student;
6. the idle kernels, then the idle servers, are culled; the times are printed.

The hub and everything it started are stopped at the end (the whole process group, and any
process left with a student's home folder as its working directory).
"""

import hashlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.parse
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import psutil
import pytest

from tests._jupyter_api import Server, code_cells

ROOT = Path(__file__).resolve().parent.parent
HUB_DIR = ROOT / "hub"
STUDENTS = ["ada", "blaise", "carl", "emmy", "sofia"]
#: students who answer exercise 1 with the solution's code (the others hand in a blank copy)
SOLVERS = {"ada", "carl", "sofia"}
#: the student who edits a lesson before the instructor's update
EDITOR = "ada"
#: the two lessons each student opens, and how many code cells of each are run (the imports,
#: the first computations, and for lesson 7 its first 3D view, rendered off screen)
LESSONS = {"notebooks/01_basis_functions.ipynb": 4, "notebooks/07_loop_subdivision.ipynb": 3}
EXERCISE = "exercises/lesson01/01_cox_de_boor.ipynb"
SOLUTION = ROOT / "solutions" / "lesson01" / "01_cox_de_boor.ipynb"
#: the rehearsal's culling times (seconds), in place of the configuration's
KERNEL_CULL = {"GEOLAB_KERNEL_CULL_IDLE_TIMEOUT": 20, "GEOLAB_KERNEL_CULL_INTERVAL": 5}
SERVER_CULL = {"GEOLAB_SERVER_CULL_TIMEOUT": 40, "GEOLAB_SERVER_CULL_EVERY": 10}
#: the longest the whole rehearsal may take before it is stopped (seconds)
DEADLINE = 420
TOKEN = hashlib.sha256(os.urandom(32)).hexdigest()


def _free_port():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def _proxy_command():
    """configurable-http-proxy from npm, installed once per lock file into a cache folder."""
    if not (shutil.which("node") and shutil.which("npm")):
        pytest.skip("node and npm are needed for configurable-http-proxy (node 20 or newer)")
    lock = (HUB_DIR / "package-lock.json").read_bytes()
    cache = Path(os.environ.get("GEOLAB_HUB_CACHE", Path.home() / ".cache" / "geolab" / "hub"))
    folder = cache / hashlib.sha256(lock).hexdigest()[:16]
    command = folder / "node_modules" / ".bin" / "configurable-http-proxy"
    if not command.exists():
        folder.mkdir(parents=True, exist_ok=True)
        for name in ("package.json", "package-lock.json"):
            shutil.copy(HUB_DIR / name, folder / name)
        subprocess.run(
            ["npm", "ci", "--no-audit", "--no-fund", "--ignore-scripts"],
            cwd=folder,
            check=True,
            capture_output=True,
            timeout=300,
        )
    return str(command)


def _git(*args, cwd=None):
    subprocess.run(
        ["git", "-c", "user.name=Instructor", "-c", "user.email=instructor@example.org", *args],
        cwd=cwd,
        check=True,
        capture_output=True,
        timeout=120,
    )


def _course_remote(base):
    """A bare repository holding this checkout's HEAD (as ``main``), and an instructor's clone."""
    remote = base / "remote" / "geolab"
    _git("init", "--bare", "-q", "-b", "main", str(remote))
    _git("push", "-q", str(remote), "HEAD:refs/heads/main", cwd=ROOT)
    instructor = base / "instructor"
    _git("clone", "-q", "-b", "main", str(remote), str(instructor))
    return remote, instructor


def _overlay(base, ports, proxy):
    """The rehearsal's config: the course's hub/jupyterhub_config.py, then the test's changes."""
    headless = {
        k: os.environ[k]
        for k in (
            "PYVISTA_OFF_SCREEN",
            "PYVISTA_JUPYTER_BACKEND",
            "VTK_DEFAULT_OPENGL_WINDOW",
            "MPLBACKEND",
        )
        if k in os.environ
    }
    headless.update(PYTHONPATH=str(ROOT), JUPYTERHUB_ACTIVITY_INTERVAL="5")
    text = f"""
load_subconfig({str(HUB_DIR / "jupyterhub_config.py")!r})
c.JupyterHub.ip = "127.0.0.1"
c.JupyterHub.port = {ports["public"]}
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = {ports["hub"]}
c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:{ports["api"]}"
c.ConfigurableHTTPProxy.command = [{proxy!r}]
c.ConfigurableHTTPProxy.pid_file = {str(base / "proxy.pid")!r}
c.JupyterHub.db_url = "sqlite:///{base / "jupyterhub.sqlite"}"
c.JupyterHub.cookie_secret_file = {str(base / "cookie_secret")!r}
c.JupyterHub.last_activity_interval = 5
c.JupyterHub.authenticator_class = "dummy"
c.Authenticator.allow_all = True
c.JupyterHub.spawner_class = "simple"
c.SimpleLocalProcessSpawner.home_dir_template = {str(base / "home" / "{username}")!r}
c.Spawner.start_timeout = 180
c.Spawner.http_timeout = 180
c.Spawner.environment.update({headless!r})
if {os.geteuid() == 0!r}:
    c.Spawner.args = ["--allow-root"]
c.JupyterHub.services.append({{"name": "rehearsal", "api_token": {TOKEN!r}}})
c.JupyterHub.load_roles.append({{"name": "rehearsal", "services": ["rehearsal"],
    "scopes": ["admin:users", "admin:servers", "access:servers", "list:users"]}})
"""
    path = base / "rehearsal_config.py"
    path.write_text(text)
    return path


def _server_processes(name, base):
    """The processes of a student's session: the single-user server, its kernels, anything
    they started (psutil), found by the student's name and home folder in their environment
    (so that a kernel whose server has gone still counts)."""
    home = str(base / "home" / name)
    found = []
    for proc in psutil.process_iter(["pid"]):
        env = _environ(proc)
        if env.get("JUPYTERHUB_USER") == name and env.get("HOME") == home:
            found.append(proc)
    return found


def _kernels_of(name, base):
    return [p for p in _server_processes(name, base) if "ipykernel" in " ".join(_cmdline(p))]


def _cmdline(proc):
    try:
        return proc.cmdline()
    except (psutil.Error, OSError):
        return []


def _memory_mb(procs):
    """(RSS, USS) in MB summed over processes: RSS counts shared pages once per process, USS
    only the pages no other process holds; a container's memory use lies between the two."""
    rss = uss = 0
    for proc in procs:
        try:
            info = proc.memory_full_info()
        except psutil.Error:
            continue
        rss += info.rss
        uss += info.uss
    return rss / 2**20, uss / 2**20


def _pull(user, remote):
    """Open the student's nbgitpuller link, then pull as the link's page does (its API)."""
    query = urllib.parse.urlencode(
        {"repo": str(remote), "branch": "main", "urlpath": "lab/tree/geolab/notebooks"}
    )
    status, page = user.get_text("git-pull?" + query)
    assert status == 200 and "nbgitpuller" in page.lower()
    status, events = user.get_text("git-pull/api?" + query, timeout=180)
    phases = [
        json.loads(line[5:])["phase"] for line in events.splitlines() if line.startswith("data:")
    ]
    assert phases and phases[-1] == "finished", events[-2000:]


def _answered(nb):
    """Exercise 1 with every answer cell replaced by the solution's."""
    solution = {
        c.id: c.source
        for c in nbformat.read(SOLUTION, 4).cells
        if c.cell_type == "code" and c.metadata.get("nbgrader", {}).get("solution")
    }
    for cell in nb["cells"]:
        if cell.get("id") in solution:
            cell["source"] = solution[cell["id"]]
    return nb


class Rehearsal:
    """The hub, the students' records, and what the rehearsal measured."""

    def __init__(self, base):
        self.base = base
        self.log = base / "hub.log"
        self.times = {}
        self.memory = {}
        self.kernel_culled = {}
        self.server_culled = {}
        self.last_use = {}
        self.edit = {}
        self.marks = {}
        self.grading = None

    def hub(self, path, method="GET", body=None):
        return Server(self.url + "hub/api/", TOKEN).request(method, path, body)

    def user(self, name):
        return Server(self.url + "user/" + name + "/", TOKEN, timeout=120)


def _start_hub(rehearsal, proxy):
    base = rehearsal.base
    ports = {"public": _free_port(), "hub": _free_port(), "api": _free_port()}
    config = _overlay(base, ports, proxy)
    env = dict(
        os.environ,
        PATH=os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")]),
    )
    env.update({k: str(v) for k, v in {**KERNEL_CULL, **SERVER_CULL}.items()})
    with open(rehearsal.log, "w") as log:
        rehearsal.proc = subprocess.Popen(
            [sys.executable, "-m", "jupyterhub", "-f", str(config)],
            cwd=base,
            env=env,
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    rehearsal.url = "http://127.0.0.1:{}/".format(ports["public"])
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if rehearsal.proc.poll() is not None:
            raise AssertionError("the hub stopped:\n" + rehearsal.log.read_text()[-3000:])
        try:
            rehearsal.hub("")
            return
        except OSError:
            time.sleep(1)
    raise AssertionError("the hub did not answer in 120 s:\n" + rehearsal.log.read_text()[-3000:])


def _stop_hub(rehearsal):
    """Stop the hub's process group, then anything still working in a student's home."""
    proc = getattr(rehearsal, "proc", None)
    if proc is None:
        return
    try:
        family = psutil.Process(proc.pid).children(recursive=True)
    except psutil.Error:
        family = []
    for sig, wait in ((signal.SIGTERM, 20), (signal.SIGKILL, 5)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            break
        try:
            proc.wait(wait)
            break
        except subprocess.TimeoutExpired:
            continue
    home = str(rehearsal.base / "home")
    for p in psutil.process_iter(["pid"]):
        try:
            if p.cwd().startswith(home):
                family.append(p)
        except (psutil.Error, OSError):
            continue
    for p in family:
        try:
            p.kill()
        except psutil.Error:
            pass


def _spawn(rehearsal, name):
    """Start the student's server through the hub's API and wait until it is ready."""
    t0 = time.monotonic()
    rehearsal.hub(f"users/{name}/server", "POST")
    while time.monotonic() - t0 < 240:
        if rehearsal.hub("users/" + name)["servers"].get("", {}).get("ready"):
            rehearsal.times[name + ":spawn"] = time.monotonic() - t0
            return
        time.sleep(1)
    tail = rehearsal.log.read_text()[-3000:]
    raise AssertionError(f"{name}'s server was not ready in 240 s:\n{tail}")


def _student(rehearsal, remote, instructor, name):
    """One student's session: server, the course by link, the exercise, two lessons.

    Each student starts as soon as their own server is ready (as in a class), so that no
    server sits idle long enough for the rehearsal's short server culling to take it."""
    _spawn(rehearsal, name)
    t0 = time.monotonic()
    user = rehearsal.user(name)
    _pull(user, remote)
    if name == EDITOR:
        _edit_and_update(rehearsal, user, remote, instructor)
    nb = user.read_notebook("geolab/" + EXERCISE)
    if name in SOLVERS:
        nb = _answered(nb)
    user.write_notebook("geolab/" + EXERCISE, nb)
    for lesson, count in LESSONS.items():
        kernel = user.start_kernel("geolab/" + lesson)
        cells = code_cells(user.read_notebook("geolab/" + lesson), count)
        replies = user.run(kernel, cells)
        assert [status for status, _ in replies] == ["ok"] * len(cells), replies
    # what the student's status bar shows (jupyter-resource-usage), against the limit
    metrics = user.request("GET", "api/metrics/v1")
    rehearsal.last_use[name] = time.monotonic()
    procs = _server_processes(name, rehearsal.base)
    rehearsal.memory[name] = _memory_mb(procs)
    kernels = _kernels_of(name, rehearsal.base)
    rehearsal.memory[name + ":server"] = _memory_mb(
        [p for p in procs if p.pid not in {k.pid for k in kernels}]
    )
    rehearsal.memory[name + ":metrics"] = metrics
    rehearsal.memory[name + ":kernels"] = len(_kernels_of(name, rehearsal.base))
    rehearsal.times[name] = time.monotonic() - t0
    print(f"  {name}: session done at {time.monotonic() - rehearsal.t0:.0f} s", flush=True)


def _edit_and_update(rehearsal, user, remote, instructor):
    """The student edits lesson 1; the instructor changes it too and adds a file; pull again."""
    lesson = "geolab/notebooks/01_basis_functions.ipynb"
    nb = user.read_notebook(lesson)
    note = "My note: N_i,0 is 1 on one interval only."
    nb["cells"].insert(
        1, {"cell_type": "markdown", "id": "student-note", "metadata": {}, "source": note}
    )
    user.write_notebook(lesson, nb)
    # the instructor's update: a new file, and a change to the end of the same lesson
    (instructor / "notebooks" / "ANNOUNCEMENT.md").write_text("Lesson 2 is out.\n")
    path = instructor / "notebooks" / "01_basis_functions.ipynb"
    upstream = nbformat.read(path, 4)
    upstream.cells.append(nbformat.v4.new_markdown_cell("Instructor's addendum."))
    nbformat.write(upstream, path)
    _git("add", "-A", cwd=instructor)
    _git("commit", "-q", "-m", "update", cwd=instructor)
    _git("push", "-q", "origin", "main", cwd=instructor)
    _pull(user, remote)
    after = user.read_notebook(lesson)
    rehearsal.edit = {
        "kept": any(
            c.get("id") == "student-note" and "".join(c["source"]) == note for c in after["cells"]
        ),
        "new_file": (
            rehearsal.base / "home" / EDITOR / "geolab" / "notebooks" / "ANNOUNCEMENT.md"
        ).exists(),
        "sources": ["".join(c["source"])[:60] for c in after["cells"][:3]],
    }


def _collect_and_grade(rehearsal):
    """The instructor collects exercise 1 from each home folder and starts geolab-grade."""
    collected = rehearsal.base / "collected"
    for name in STUDENTS:
        target = collected / name
        target.mkdir(parents=True)
        shutil.copy(rehearsal.base / "home" / name / "geolab" / EXERCISE, target)
    out = rehearsal.base / "marks.json"
    grader = Path(sys.executable).parent / "geolab-grade"
    rehearsal.grading = subprocess.Popen(
        [str(grader), str(collected), "--json", str(out), "--jobs", "2", "--timeout", "60"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env=dict(os.environ, PYTHONPATH=str(ROOT)),
    )
    return out


def _wait_for_culling(rehearsal):
    """Poll (without touching the students' servers) until kernels, then servers, are gone."""
    deadline = time.monotonic() + 200
    pending_k, pending_s = set(STUDENTS), set(STUDENTS)
    while (pending_k or pending_s) and time.monotonic() < deadline:
        now = time.monotonic()
        for name in sorted(pending_k):
            if not _kernels_of(name, rehearsal.base):
                rehearsal.kernel_culled[name] = now - rehearsal.last_use[name]
                pending_k.discard(name)
        users = {u["name"]: u for u in rehearsal.hub("users")}
        for name in sorted(pending_s):
            if not users[name]["servers"]:
                rehearsal.server_culled[name] = now - rehearsal.last_use[name]
                pending_s.discard(name)
        time.sleep(2)


@pytest.fixture(scope="module")
def rehearsal(tmp_path_factory):
    base = tmp_path_factory.mktemp("hub")
    proxy = _proxy_command()
    remote, instructor = _course_remote(base)
    rehearsal = Rehearsal(base)
    timer = threading.Timer(DEADLINE, lambda: _stop_hub(rehearsal))
    timer.start()
    t0 = rehearsal.t0 = time.monotonic()
    try:
        _start_hub(rehearsal, proxy)
        rehearsal.times["hub start"] = time.monotonic() - t0
        for name in STUDENTS:
            rehearsal.hub("users/" + name, "POST")
        print("\n  hub up in {:.0f} s".format(rehearsal.times["hub start"]), flush=True)
        with ThreadPoolExecutor(len(STUDENTS)) as pool:
            for future in [
                pool.submit(_student, rehearsal, remote, instructor, name) for name in STUDENTS
            ]:
                future.result()
        hub_procs = [
            psutil.Process(rehearsal.proc.pid),
            *[
                p
                for p in psutil.Process(rehearsal.proc.pid).children(recursive=True)
                if "JUPYTERHUB_USER" not in _environ(p)
            ],
        ]
        rehearsal.memory["hub"] = _memory_mb(hub_procs)
        marks_file = _collect_and_grade(rehearsal)
        _wait_for_culling(rehearsal)
        out, _ = rehearsal.grading.communicate(timeout=240)
        rehearsal.grading_output = out
        assert rehearsal.grading.returncode == 0, out
        records = json.loads(marks_file.read_text())
        for name in STUDENTS:
            mine = [r for r in records if Path(r["notebook"]).parent.name == name]
            (base / "marks").mkdir(exist_ok=True)
            (base / "marks" / (name + ".json")).write_text(json.dumps(mine, indent=1))
            rehearsal.marks[name] = (
                sum(r["score"] for r in mine),
                sum(r["max_score"] for r in mine),
            )
        rehearsal.times["total"] = time.monotonic() - t0
        _report(rehearsal)
        yield rehearsal
    finally:
        timer.cancel()
        _stop_hub(rehearsal)


def _environ(proc):
    try:
        return proc.environ()
    except (psutil.Error, OSError):
        return {}


def _report(r):
    lines = [
        "",
        "hub rehearsal ({} students, lessons {}):".format(
            len(STUDENTS), ", ".join(Path(p).stem for p in LESSONS)
        ),
    ]
    total_rss = total_uss = 0.0
    for name in STUDENTS:
        rss, uss = r.memory[name]
        total_rss, total_uss = total_rss + rss, total_uss + uss
        metrics = r.memory[name + ":metrics"]
        lines.append(
            "  {:7s} server + {} kernels: RSS {:6.0f} MB, USS {:6.0f} MB (the server alone "
            "{:.0f} MB RSS; resource-usage: "
            "{:.0f} MB of {:.0f} MB); session {:5.1f} s; kernels culled {:5.1f} s, server "
            "culled {:5.1f} s after last use; exercise 1: {:g}/{:g}".format(
                name,
                r.memory[name + ":kernels"],
                rss,
                uss,
                r.memory[name + ":server"][0],
                metrics["rss"] / 2**20,
                metrics["limits"]["memory"]["rss"] / 2**20,
                r.times[name],
                r.kernel_culled.get(name, float("nan")),
                r.server_culled.get(name, float("nan")),
                *r.marks[name],
            )
        )
    hub_rss = r.memory["hub"][0]
    lines.append(
        f"  students together: RSS {total_rss:.0f} MB, USS {total_uss:.0f} MB; hub, "
        f"proxy and culler: RSS {hub_rss:.0f} MB"
    )
    lines.append(
        "  times: hub start {:.1f} s, servers started in {:.0f}-{:.0f} s (five at "
        "once), whole rehearsal {:.1f} s".format(
            r.times["hub start"],
            min(r.times[n + ":spawn"] for n in STUDENTS),
            max(r.times[n + ":spawn"] for n in STUDENTS),
            r.times["total"],
        )
    )
    print("\n".join(lines))
    (r.base / "report.txt").write_text("\n".join(lines) + "\n")
    artifacts = ROOT / "artifacts" / "hub"
    artifacts.mkdir(parents=True, exist_ok=True)
    (artifacts / "report.txt").write_text("\n".join(lines) + "\n")


# -- the checks ------------------------------------------------------------------------------
def test_every_student_ran_two_lessons_and_sees_memory(rehearsal):
    for name in STUDENTS:
        assert rehearsal.memory[name + ":kernels"] == len(LESSONS), name
        rss, uss = rehearsal.memory[name]
        assert 0 < uss <= rss
        metrics = rehearsal.memory[name + ":metrics"]
        # jupyter-resource-usage shows the configuration's limit (hub/jupyterhub_config.py)
        assert metrics["limits"]["memory"]["rss"] == 3 * 2**30
        assert metrics["rss"] > 0


def test_an_edited_lesson_is_kept_through_an_update(rehearsal):
    assert rehearsal.edit["kept"], rehearsal.edit
    assert rehearsal.edit["new_file"], rehearsal.edit


def test_kernels_then_servers_are_culled_as_configured(rehearsal):
    """Each kernel goes after its idle time (and a check interval), each server after its own,
    and the students' servers say so in the hub's log: "Culling 'idle' kernel ..." for every
    kernel, which a server stopped with its kernels still running would not write."""
    kernel_timeout = KERNEL_CULL["GEOLAB_KERNEL_CULL_IDLE_TIMEOUT"]
    kernel_every = KERNEL_CULL["GEOLAB_KERNEL_CULL_INTERVAL"]
    server_timeout = SERVER_CULL["GEOLAB_SERVER_CULL_TIMEOUT"]
    server_every = SERVER_CULL["GEOLAB_SERVER_CULL_EVERY"]
    slack = 15  # a loaded machine: polling every 2 s, activity reported every 5 s
    assert sorted(rehearsal.kernel_culled) == sorted(STUDENTS), rehearsal.kernel_culled
    assert sorted(rehearsal.server_culled) == sorted(STUDENTS), rehearsal.server_culled
    for name in STUDENTS:
        # the last use is read a moment after the kernel's last reply, so a kernel may go a
        # few seconds "early" by this clock
        kernel, server = rehearsal.kernel_culled[name], rehearsal.server_culled[name]
        assert kernel_timeout - 5 <= kernel <= kernel_timeout + kernel_every + slack, name
        assert server_timeout - 5 <= server <= server_timeout + server_every + slack, name
        assert server > kernel, name
    culled = rehearsal.log.read_text().count("Culling 'idle' kernel")
    assert culled == len(STUDENTS) * len(LESSONS), culled


def test_every_exercise_is_collected_and_graded(rehearsal):
    for name in STUDENTS:
        score, total = rehearsal.marks[name]
        assert total > 0 and (rehearsal.base / "marks" / (name + ".json")).exists()
        if name in SOLVERS:
            assert score == total, (name, rehearsal.grading_output)
        else:
            assert score < total, name


def _configuration():
    """hub/jupyterhub_config.py's module-level names, read with a stand-in config object."""
    from traitlets.config import Config

    config = Config()
    names = {"get_config": lambda: config, "__file__": str(HUB_DIR / "jupyterhub_config.py")}
    clean = {k: v for k, v in os.environ.items() if not k.startswith("GEOLAB_")}
    saved = dict(os.environ)
    try:
        os.environ.clear()
        os.environ.update(clean)
        exec(
            compile((HUB_DIR / "jupyterhub_config.py").read_text(), "jupyterhub_config.py", "exec"),
            names,
        )
    finally:
        os.environ.clear()
        os.environ.update(saved)
    return names, config


def test_the_readme_quotes_the_hub_configuration():
    """The README's memory and culling figures are the configuration's (no drift)."""
    import re

    names, config = _configuration()
    readme = (ROOT / "README.md").read_text()
    memory = re.search(r"memory: \{guarantee: (\w+), limit: (\w+)\}", readme).groups()
    assert memory == (names["MEM_GUARANTEE"], names["MEM_LIMIT"])
    assert config.Spawner.mem_limit == names["MEM_LIMIT"]
    cull = re.search(r"cull: \{enabled: true, timeout: (\d+), every: (\d+)\}", readme).groups()
    assert tuple(map(int, cull)) == (names["SERVER_CULL_TIMEOUT"], names["SERVER_CULL_EVERY"])
    command = " ".join(config.JupyterHub.services[0]["command"])
    assert "--timeout={}".format(names["SERVER_CULL_TIMEOUT"]) in command
    minutes = names["KERNEL_CULL_IDLE_TIMEOUT"] // 60
    assert f"idle for\n   {minutes} minutes" in readme or f"idle for {minutes} minutes" in readme
    env = config.Spawner.environment
    assert env["GEOLAB_KERNEL_CULL_IDLE_TIMEOUT"] == str(names["KERNEL_CULL_IDLE_TIMEOUT"])


def test_the_students_servers_run_the_student_lab(rehearsal):
    """Each student's server loads hub/student (as `course.py lab` does): nbgrader's server
    extensions and jupyter_lsp are off, kernels get Curve keys, so none of their start-up
    lines is in the hub's log (which collects the servers' logs)."""
    log = rehearsal.log.read_text()
    assert log.count("Culling kernels with idle durations > 20 seconds") >= len(STUDENTS)
    for noise in (
        "Skipped non-installed server",
        "without encryption",
        "No nbgrader_config.py file found",
        "nbgrader.server_extensions",
    ):
        assert noise not in log, noise
