"""course.py, the script of the README's two commands, on the machines that go wrong.

Its functions run here with stand-ins for the slow parts (creating a virtual environment with
pip takes seconds, installing takes minutes): an old Python, a Python without ``ensurepip``
(Debian without ``python3-venv``), a half-made ``.venv``, a folder that is no ``.venv``, the
install command and its stamp, and the writing of constraints.txt.
"""

import importlib.util
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import pytest
from _launch import lab_command

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def course():
    spec = importlib.util.spec_from_file_location("_geolab_course_script", ROOT / "course.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def fast_venv(path):
    """A working stand-in for a new .venv in a tenth of a second: the base Python's pip shows
    through (system site packages) instead of a fresh copy installed by ensurepip."""
    venv.EnvBuilder(with_pip=False, system_site_packages=True).create(str(path))


pip_in_base = pytest.mark.skipif(
    subprocess.run(
        [getattr(sys, "_base_executable", sys.executable), "-c", "import pip"], capture_output=True
    ).returncode
    != 0,
    reason="the base Python has no pip for the stand-in environment",
)


def test_old_python_is_refused_with_what_to_do(course):
    with pytest.raises(
        course.SetupError, match=r"needs Python 3\.10 or newer; this is Python 3\.9"
    ):
        course.check_python((3, 9, 18))
    course.check_python((3, 10, 0))
    course.check_python(sys.version_info)


def test_main_reports_an_old_python_without_a_traceback(course, monkeypatch, capsys):
    monkeypatch.setattr(course, "MIN_PYTHON", (99, 0))
    assert course.main(["lab"]) == 1
    assert "needs Python 99.0 or newer" in capsys.readouterr().out


def test_missing_ensurepip_says_what_to_install(course, monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "ensurepip", None)  # as on Debian without python3-venv
    target = tmp_path / ".venv"
    with pytest.raises(course.SetupError) as info:
        course.ensure_venv(target)
    message = str(info.value)
    assert "sudo apt-get install python3-venv" in message
    assert f"python3.{sys.version_info[1]}-venv" in message
    assert not target.exists()  # nothing half-made is left behind


def test_a_failed_creation_leaves_nothing(course, monkeypatch, tmp_path):
    def failing(path):  # what venv does where ensurepip exists but cannot run
        venv.EnvBuilder(with_pip=False).create(str(path))
        raise subprocess.CalledProcessError(1, ["python", "-m", "ensurepip"])

    monkeypatch.setattr(course, "_create_venv", failing)
    target = tmp_path / ".venv"
    with pytest.raises(course.SetupError, match="python3-venv"):
        course.ensure_venv(target)
    assert not target.exists()


@pip_in_base
def test_a_half_made_venv_is_made_again(course, monkeypatch, tmp_path):
    target = tmp_path / ".venv"
    venv.EnvBuilder(with_pip=False).create(str(target))  # a Python without pip
    (target / "left-over").write_text("from the failed attempt")
    assert not course.venv_is_healthy(target)
    made = []
    monkeypatch.setattr(course, "_create_venv", lambda path: (made.append(path), fast_venv(path)))
    course.ensure_venv(target)
    assert made == [target]
    assert course.venv_is_healthy(target)
    assert not (target / "left-over").exists()
    # a healthy one is kept as it is
    course.ensure_venv(target)
    assert made == [target]


def test_a_venv_whose_python_is_gone_is_not_healthy(course, tmp_path):
    target = tmp_path / ".venv"
    venv.EnvBuilder(with_pip=False).create(str(target))
    course.venv_python(target).unlink()
    assert not course.venv_is_healthy(target)


def test_a_folder_that_is_no_venv_is_never_deleted(course, tmp_path):
    target = tmp_path / "work"
    target.mkdir()
    (target / "thesis.tex").write_text("precious")
    with pytest.raises(course.SetupError, match="not a virtual environment"):
        course.ensure_venv(target)
    assert (target / "thesis.tex").read_text() == "precious"


def test_install_uses_the_constraints_and_stamps(course, monkeypatch, tmp_path):
    commands = []
    monkeypatch.setattr(course, "run", lambda cmd, **kw: commands.append([str(c) for c in cmd]))
    monkeypatch.delenv("GEOLAB_NO_INSTALL", raising=False)
    course.ensure_installed("test", path=tmp_path)
    install = commands[-1]
    assert install[install.index("-c") + 1] == str(ROOT / "constraints.txt")
    assert install[-2:] == ["-e", f"{ROOT}[test]"]
    assert (tmp_path / ".geolab-test.stamp").read_text() == course.install_digest()
    # done once: neither the test nor the course extra installs again
    commands.clear()
    course.ensure_installed("test", path=tmp_path)
    course.ensure_installed("course", path=tmp_path)
    assert commands == []


def test_the_stamp_changes_with_the_constraints(course, tmp_path):
    (tmp_path / "pyproject.toml").write_text("[project]\nname = 'x'\n")
    (tmp_path / "constraints.txt").write_text("numpy==2.0.0\n")
    before = course.install_digest(tmp_path)
    (tmp_path / "constraints.txt").write_text("numpy==2.0.1\n")
    after = course.install_digest(tmp_path)
    (tmp_path / "pyproject.toml").write_text("[project]\nname = 'y'\n")
    assert len({before, after, course.install_digest(tmp_path)}) == 3


def test_constraints_from_pip_freeze(course, capsys):
    text = course.format_constraints(
        ["numpy==2.4.6", "geolab==0.1.0", "Jinja2==3.1.6", "thing @ file:///tmp/thing", ""], "3.11"
    )
    pins = [line for line in text.splitlines() if line and not line.startswith("#")]
    assert pins == [
        'numpy==2.4.6 ; python_version == "3.11"',
        'Jinja2==3.1.6 ; python_version == "3.11"',
    ]
    assert course.constraints_python(text) == "3.11"
    assert "thing @ file" in capsys.readouterr().out  # said, not silently dropped


def test_the_committed_constraints_were_made_for_binders_python(course):
    runtime = (ROOT / "binder" / "runtime.txt").read_text().strip()
    assert runtime == f"python-{course.constraints_python()}"


def test_headless_settings_come_from_the_one_file(course):
    settings = course._headless_settings()
    env = settings.headless_environ({"PYVISTA_JUPYTER_BACKEND": "client"})
    assert env["PYVISTA_JUPYTER_BACKEND"] == "static"  # the tests always render static images
    assert set(settings.HEADLESS_3D) == {
        "PYVISTA_OFF_SCREEN",
        "PYVISTA_JUPYTER_BACKEND",
        "VTK_DEFAULT_OPENGL_WINDOW",
        "MPLBACKEND",
    }


def test_the_full_and_the_quick_tier(course):
    full = [str(c) for c in course.pytest_command(["-k", "basis"])]
    assert full[1:3] == ["-m", "pytest"] and "--nbval" in full and full[-2:] == ["-k", "basis"]
    quick = [str(c) for c in course.pytest_command(["--quick", "-x"])]
    assert "--nbval" not in quick and "--quick" not in quick and quick[-1] == "-x"
    marker = quick[quick.index("-m", 3) + 1]
    assert marker == "not browser and not kernel and not slow and not hub"


def test_every_marker_the_quick_tier_leaves_out_is_declared(course):
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11 reads TOML
    declared = {
        m.split(":")[0]
        for m in tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["pytest"][
            "ini_options"
        ]["markers"]
    }
    marker = course.QUICK_TIER[course.QUICK_TIER.index("-m") + 1]
    used = {word for word in marker.split() if word not in ("not", "and", "or")}
    assert used <= declared, used - declared


def test_lint_runs_ruff_and_mypy_and_reports_failures(course, monkeypatch):
    ran = []

    class Done:
        def __init__(self, code):
            self.returncode = code

    monkeypatch.setattr(course, "ensure_venv", lambda *a: None)
    monkeypatch.setattr(course, "ensure_installed", lambda *a: None)
    monkeypatch.setattr(
        course.subprocess, "run", lambda cmd, **kw: ran.append(cmd[2:]) or Done("format" in cmd)
    )
    with pytest.raises(course.SetupError, match="ruff format"):
        course.lint([])
    assert ran == [["ruff", "check"], ["ruff", "format", "--check"], ["mypy"]]


# -- course.py links: the public links from the git remote, else from pyproject.toml ----------
def test_links_from_an_https_remote(course):
    found = course.course_links("https://github.com/someone/geolab.git", None)
    assert found["source"] == "git remote origin" and found["published"]
    assert found["repository"] == "https://github.com/someone/geolab"
    assert found["binder"] == (
        "https://mybinder.org/v2/gh/someone/geolab/HEAD?urlpath=lab/tree/notebooks"
    )
    assert found["nbgitpuller"] == (
        "https://HUB/hub/user-redirect/git-pull?repo=https%3A%2F%2Fgithub.com%2Fsomeone%2Fgeolab"
        "&branch=main&urlpath=lab%2Ftree%2Fgeolab%2Fnotebooks"
    )


@pytest.mark.parametrize(
    "remote",
    [
        "git@github.com:someone/geolab.git",
        "ssh://git@github.com/someone/geolab.git",
        "https://github.com/someone/geolab/",
    ],
)
def test_links_from_ssh_remotes_are_the_same_https_links(course, remote):
    found = course.course_links(
        remote, "https://github.com/other/ignored", hub="https://hub.example.org/"
    )
    assert found["repository"] == "https://github.com/someone/geolab"
    assert found["binder"].startswith("https://mybinder.org/v2/gh/someone/geolab/HEAD?")
    assert found["nbgitpuller"].startswith("https://hub.example.org/hub/user-redirect/git-pull?")


def test_links_without_a_remote_come_from_the_setting_or_say_unpublished(course):
    found = course.course_links(None, "https://gitlab.com/someone/geolab", branch="spring")
    assert found["source"].startswith("pyproject.toml") and found["published"]
    assert found["binder"] == (
        "https://mybinder.org/v2/gl/someone%2Fgeolab/HEAD?urlpath=lab/tree/notebooks"
    )
    assert "&branch=spring&" in found["nbgitpuller"]
    for configured in (None, "", "not a url"):
        unpublished = course.course_links(None, configured)
        assert unpublished["source"] == "placeholder" and not unpublished["published"]


def test_the_setting_is_read_from_its_own_table(course):
    text = (
        '[project]\nrepository = "https://github.com/wrong/one"\n\n'
        '[tool.geolab]\n# the one setting\nrepository = "https://github.com/someone/geolab"\n'
        '\n[tool.other]\nbranch = "x"\n'
    )
    assert course.setting("repository", text) == "https://github.com/someone/geolab"
    assert course.setting("branch", text) is None
    assert course.setting("repository", "[project]\n") is None
    # the committed pyproject.toml has the setting, empty until the course is published
    assert course.setting("repository") is not None


def test_git_remote_of_a_repository_without_origin_is_none(course, tmp_path):
    if shutil.which("git") is None:
        pytest.skip("no git")
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True)
    assert course.git_remote(tmp_path) is None
    subprocess.run(
        [
            "git",
            "-C",
            str(tmp_path),
            "remote",
            "add",
            "origin",
            "git@github.com:someone/geolab.git",
        ],
        check=True,
    )
    assert course.git_remote(tmp_path) == "git@github.com:someone/geolab.git"


# -- the students' JupyterLab (`course.py lab`, issue 19) --------------------------------------
def test_the_lab_command_for_students_and_for_instructors(course, monkeypatch):
    monkeypatch.setattr(course.os, "geteuid", lambda: 0)
    cmd, env = course.lab_command(
        ["--no-browser", "--port", "8888"], environ={"JUPYTER_CONFIG_PATH": "/elsewhere"}
    )
    words = [str(c) for c in cmd]
    assert words[0].endswith("jupyter") and words[1] == "lab"
    assert "--allow-root" in words and words[-3:] == ["--no-browser", "--port", "8888"]
    assert "--LabApp.default_url=/lab/tree/notebooks" in words
    student = str(ROOT / "hub" / "student")
    assert env["JUPYTER_CONFIG_PATH"].split(course.os.pathsep) == [student, "/elsewhere"]
    assert env["PYVISTA_TRAME_SERVER_PROXY_PREFIX"] == "/proxy/"
    # the instructor's lab: no student configuration, and the flag is not passed on
    monkeypatch.setattr(course.os, "geteuid", lambda: 1000)
    cmd, env = course.lab_command(["--instructor"], environ={})
    words = [str(c) for c in cmd]
    assert "--instructor" not in words and "--allow-root" not in words
    assert "JUPYTER_CONFIG_PATH" not in env
    assert "--LabApp.app_settings_dir={}".format(ROOT / "hub" / "settings") in words


def test_the_student_configuration_hides_the_instructor_tools():
    """page_config disables nbgrader's whole JupyterLab extension (its menu, its sidebars and
    "Create Assignment": the plugin ids are read from the installed extension, so a renamed
    plugin is noticed), and the settings turn off the news prompt and the update check."""
    import json

    settings = ROOT / "hub" / "settings"
    page = json.loads((ROOT / "hub" / "student" / "labconfig" / "page_config.json").read_text())
    assert page["disabledExtensions"] == {"@jupyter/nbgrader": True}
    overrides = json.loads((settings / "overrides.json").read_text())
    notification = overrides["@jupyterlab/apputils-extension:notification"]
    assert notification == {"fetchNews": "false", "checkForUpdates": False}
    browser = overrides["@jupyterlab/filebrowser-extension:browser"]
    assert browser["showLastModifiedColumn"] is False and browser["showFileSizeColumn"] is False
    # every key is one the installed JupyterLab declares (a misspelt key is silently ignored)
    schemas = Path(sys.prefix) / "share" / "jupyter" / "lab" / "schemas"
    if not schemas.exists():
        pytest.skip("JupyterLab is not installed here")
    for plugin, values in overrides.items():
        package, name = plugin.split(":")
        schema = json.loads((schemas / package / (name + ".json")).read_text())
        assert set(values) <= set(schema["properties"]), plugin
    ext = Path(sys.prefix) / "share" / "jupyter" / "labextensions" / "@jupyter" / "nbgrader"
    if ext.exists():
        plugins = set()
        for js in (ext / "static").glob("*.js"):
            plugins |= set(
                __import__("re").findall(
                    r'id:"(@jupyter/nbgrader:[\w-]+)"', js.read_text(errors="replace")
                )
            )
        assert {"@jupyter/nbgrader:menu", "@jupyter/nbgrader:create-assignment"} <= plugins


def _start_lab(tmp_path, args, port):
    """`course.py lab` itself, in this test's environment (no install), on 127.0.0.1."""
    import os

    env = dict(
        os.environ,
        GEOLAB_VENV=sys.prefix,
        GEOLAB_NO_INSTALL="1",
        JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"),
        JUPYTER_DATA_DIR=str(tmp_path / "data"),
    )  # the notebooks' signatures
    log = open(tmp_path / "lab.log", "w")
    proc = subprocess.Popen(
        lab_command(port, *args),
        stdout=log,
        stderr=subprocess.STDOUT,
        env=env,
        start_new_session=True,
    )
    return proc, log


def _stop_lab(proc, log):
    import os
    import signal

    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(proc.pid, sig)
            proc.wait(20)
            break
        except (ProcessLookupError, subprocess.TimeoutExpired):
            continue
    log.close()


@pytest.mark.slow
@pytest.mark.kernel
@pytest.mark.parametrize("mode", ["student", "instructor"])
def test_a_lesson_run_leaves_a_clean_log(course, tmp_path, mode):
    """Start `course.py lab` on 127.0.0.1, open lesson 1 and run its first cells through the
    kernel API, stop, and read the log: the address printed is the README's, and nothing is
    a warning or an error (students' mode); the instructor's lab has nbgrader."""
    import json
    import re
    import socket
    import time
    import urllib.request

    from tests._jupyter_api import Server, code_cells

    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    args = ["--instructor"] if mode == "instructor" else []
    proc, log = _start_lab(tmp_path, args, port)
    try:
        deadline = time.monotonic() + 120
        address = None
        while address is None and time.monotonic() < deadline:
            assert proc.poll() is None, (tmp_path / "lab.log").read_text()
            found = re.findall(
                r"http://127\.0\.0\.1:\d+/lab/tree/notebooks\?token=(\w+)",
                (tmp_path / "lab.log").read_text(),
            )
            address = found[0] if found else None
            time.sleep(1)
        assert address, (tmp_path / "lab.log").read_text()
        server = Server(f"http://127.0.0.1:{port}/", address)
        page = urllib.request.urlopen(server.url + "lab?token=" + address, timeout=60).read()
        config = json.loads(
            re.search(rb'id="jupyter-config-data"[^>]*>(.*?)</script>', page, re.S).group(1)
        )
        disabled = config.get("disabledExtensions", [])
        if mode == "student":
            lesson = "notebooks/01_basis_functions.ipynb"
            kernel = server.start_kernel(lesson)
            replies = server.run(kernel, code_cells(server.read_notebook(lesson), 3))
            assert [r[0] for r in replies] == ["ok"] * 3
            assert "@jupyter/nbgrader" in disabled
            server.request("DELETE", "api/kernels/" + kernel)
        else:
            assert "@jupyter/nbgrader" not in disabled
        # both labs: no news prompt, no update check
        news = server.request("GET", "lab/api/settings/@jupyterlab/apputils-extension:notification")
        defaults = {k: v.get("default") for k, v in news["schema"]["properties"].items()}
        assert defaults["fetchNews"] == "false" and defaults["checkForUpdates"] is False
    finally:
        _stop_lab(proc, log)
    text = (tmp_path / "lab.log").read_text()
    if mode == "student":
        noisy = [
            line
            for line in text.splitlines()
            if re.match(r"\[[WEC] ", line)
            or "WARNING" in line
            or "Skipped non-installed" in line
            or "without encryption" in line
        ]
        # the one [C] block is the server's "To access the server, open ..." banner (and its
        # "received signal 15, stopping" at the end). Left: tornado 6.6 warns once that
        # jupyter_server 2.21's websocket ping timeout (90 s, in ms) is longer than its ping
        # interval (30 s): the two disagree on units, and no setting of jupyter_server's
        # makes the timeout shorter than the interval without dropping live connections on
        # a slow machine; the warning is the libraries', named here so that any other fails.
        upstream = "The websocket_ping_timeout (90000) cannot be longer than the"
        noisy = [line for line in noisy if not line.startswith("[C ") and upstream not in line]
        assert not noisy, text
    else:
        assert "nbgrader" in text


def test_the_lab_signs_every_lesson_and_exercise(course):
    words = [str(c) for c in course.trust_command()]
    assert words[0].endswith("jupyter") and words[1] == "trust"
    signed = {Path(w).relative_to(ROOT).as_posix() for w in words[2:]}
    assert "notebooks/01_basis_functions.ipynb" in signed
    assert "exercises/lesson01/01_cox_de_boor.ipynb" in signed
    assert len(signed) == len(list(ROOT.glob("notebooks/*.ipynb"))) + len(
        list(ROOT.glob("exercises/*/*.ipynb"))
    )
