#!/usr/bin/env python3
"""Set up the geolab course from nothing but Python, then open it or test it.

    python3 course.py lab      # install everything, open the lessons in JupyterLab
    python3 course.py lab --instructor   # the same with nbgrader's instructor tools
    python3 course.py test     # install everything, run every test (unit, property,
                               # cross-check, browser, and every notebook under strict nbval)
    python3 course.py test --quick   # the quick tier: no browser, no nbval, no kernels (< 1 min)
    python3 course.py lint     # ruff (lint and format check) and mypy, as CI runs them
    python3 course.py freeze   # developers: rewrite constraints.txt from the .venv's versions
    python3 course.py execute [NOTEBOOK...]   # developers: re-run lessons (all by default) and
                               # save them as committed (pictures for 3D views, no timing)
    python3 course.py site     # build the course website into build/site (offline, no kernel)
    python3 course.py links    # print the Binder and nbgitpuller links of the published course

Everything is installed into ``.venv`` beside this file (or ``$GEOLAB_VENV``), at the exact
versions of ``constraints.txt`` (those the committed notebook outputs were made with); the
install is redone only when ``pyproject.toml`` or ``constraints.txt`` changes. Extra arguments
go to JupyterLab or pytest, e.g. ``python3 course.py lab --no-browser --port 8888`` on a machine
without a browser, or ``python3 course.py test -k basis``.

This script uses the standard library only, so it runs before anything is installed, and it
keeps to syntax old Pythons can read, so that they reach the version check and its message.
"""

import ctypes.util
import hashlib
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import venv
from pathlib import Path

#: The oldest Python geolab supports (pyproject.toml's requires-python says the same).
MIN_PYTHON = (3, 10)

ROOT = Path(__file__).resolve().parent
VENV = Path(os.environ.get("GEOLAB_VENV", ROOT / ".venv"))
CONSTRAINTS = ROOT / "constraints.txt"


class SetupError(Exception):
    """A problem the person running the script must fix; the message says how."""


def say(message):
    print("[geolab] {}".format(message), flush=True)


def run(cmd, **kwargs):
    say(" ".join(str(c) for c in cmd))
    subprocess.run([str(c) for c in cmd], check=True, **kwargs)


# -- the Python running this script ----------------------------------------------------------
def check_python(version_info=None):
    """Stop with a clear message unless this is Python MIN_PYTHON or newer."""
    version = tuple(sys.version_info if version_info is None else version_info)
    if version[:2] < MIN_PYTHON:
        raise SetupError(
            "geolab needs Python {}.{} or newer; this is Python {}.{}.{} ({}). Install a newer "
            "Python (python.org, or your system's package manager, e.g. "
            "'sudo apt-get install python3.11 python3.11-venv') and run this script with it, "
            "e.g. 'python3.11 course.py lab'.".format(*MIN_PYTHON, *version[:3], sys.executable)
        )


def _headless_settings():
    """The headless 3D settings, read from ``geolab/_headless.py`` (stdlib only) by its path.

    ``import geolab`` would need numpy, which this script installs, so the file is loaded on
    its own: it is the one place where these variables are written down.
    """
    spec = importlib.util.spec_from_file_location(
        "_geolab_headless", ROOT / "geolab" / "_headless.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# -- the virtual environment -----------------------------------------------------------------
def bin_dir(path=None):
    path = Path(VENV if path is None else path)
    return path / ("Scripts" if os.name == "nt" else "bin")


def venv_python(path=None):
    return bin_dir(path) / ("python.exe" if os.name == "nt" else "python")


def venv_is_healthy(path=None):
    """True when the environment's Python starts and can import pip."""
    python = venv_python(path)
    if not python.exists():
        return False
    try:
        result = subprocess.run([str(python), "-c", "import pip"], capture_output=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return result.returncode == 0


def ensurepip_available():
    """Can this Python put pip into a new virtual environment (the ``ensurepip`` module)?"""
    try:
        import ensurepip  # noqa: F401
    except ImportError:
        return False
    return True


def venv_advice():
    minor = "python3.{}-venv".format(sys.version_info[1])
    return (
        "This Python cannot create a virtual environment with pip in it: its 'venv' or "
        "'ensurepip' module is missing. On Debian or Ubuntu install it with "
        "'sudo apt-get install python3-venv' (or '{}' for this Python 3.{}), then run "
        "this script again. Elsewhere, install Python from python.org, whose installers "
        "include both.".format(minor, sys.version_info[1])
    )


def _create_venv(path):
    venv.EnvBuilder(with_pip=True, clear=False).create(str(path))


def ensure_venv(path=None):
    """A working virtual environment at ``path`` (default ``VENV``), made if need be.

    A half-made environment (no Python, or no pip: what ``venv`` leaves behind where
    ``ensurepip`` is missing) is removed and made again; a folder that is no virtual
    environment at all is never deleted.
    """
    path = Path(VENV if path is None else path)
    if path.exists():
        if venv_is_healthy(path):
            return
        if not (path / "pyvenv.cfg").exists() and any(path.iterdir()):
            raise SetupError(
                "{} exists but is not a virtual environment; move it away, or set "
                "GEOLAB_VENV to another folder".format(path)
            )
        say(
            "{} is incomplete (no working Python or pip in it): removing it and making it "
            "again".format(path)
        )
        shutil.rmtree(str(path))
    if not ensurepip_available():
        raise SetupError(venv_advice())
    say("creating the virtual environment {}".format(path))
    try:
        _create_venv(path)
    except (subprocess.CalledProcessError, OSError) as exc:
        shutil.rmtree(str(path), ignore_errors=True)
        raise SetupError("creating {} failed ({}). {}".format(path, exc, venv_advice())) from exc
    if not venv_is_healthy(path):
        shutil.rmtree(str(path), ignore_errors=True)
        raise SetupError("{} was created without a working pip. {}".format(path, venv_advice()))


# -- installing geolab -----------------------------------------------------------------------
def install_digest(root=None):
    """What the install depends on: pyproject.toml and constraints.txt, hashed together."""
    root = Path(ROOT if root is None else root)
    digest = hashlib.sha256()
    for name in ("pyproject.toml", "constraints.txt"):
        file = root / name
        digest.update(name.encode() + b"\0")
        digest.update(file.read_bytes() if file.exists() else b"(missing)")
        digest.update(b"\0")
    return digest.hexdigest()


def install_command(extra, path=None, root=None):
    """The pip command that installs geolab (editable) with ``extra`` at the pinned versions."""
    root = Path(ROOT if root is None else root)
    cmd = [venv_python(path), "-m", "pip", "install", "--quiet"]
    if (root / "constraints.txt").exists():
        cmd += ["-c", root / "constraints.txt"]
    return cmd + ["-e", "{}[{}]".format(root, extra)]


def ensure_installed(extra, path=None):
    """pip-install geolab with an extra, unless this very pyproject and constraints are."""
    if os.environ.get("GEOLAB_NO_INSTALL"):
        return  # the caller runs inside a ready environment (the browser test does)
    path = Path(VENV if path is None else path)
    digest = install_digest()
    # the test extra contains the course extra, so after `course.py test` the lab starts at once
    covering = (extra, "test") if extra == "course" else (extra,)
    for name in covering:
        done = path / ".geolab-{}.stamp".format(name)
        if done.exists() and done.read_text() == digest:
            return
    note = constraints_note()
    if note:
        say(note)
    run([venv_python(path), "-m", "pip", "install", "--quiet", "--upgrade", "pip"])
    run(install_command(extra, path))
    (path / ".geolab-{}.stamp".format(extra)).write_text(digest)


def check_system_libraries():
    """VTK's off-screen rendering needs the system's EGL and Mesa; install them where we can."""
    if ctypes.util.find_library("EGL"):
        return
    if sys.platform.startswith("linux") and shutil.which("apt-get") and os.geteuid() == 0:
        run(["apt-get", "update", "-qq"])
        run(["apt-get", "install", "-y", "-qq", "libegl1", "libgl1-mesa-dri"])
    else:
        say(
            "warning: no libEGL found; 3D views need it (Debian/Ubuntu: "
            "sudo apt-get install libegl1 libgl1-mesa-dri)"
        )


# -- constraints.txt -------------------------------------------------------------------------
CONSTRAINTS_HEADER = """\
# The exact version of every package in the environment the committed notebook outputs were
# made with: `python3 course.py lab` and `test` and binder/requirements.txt install with
# `-c constraints.txt`, so every student, CI run and Binder image gets these versions.
# Generated by `python3 course.py freeze` (from .venv, or $GEOLAB_VENV); do not edit by hand.
# Each pin holds only for the Python it was made with (the marker): on another Python pip
# picks versions within pyproject.toml's bounds instead.
# python: {python}
"""


def _normalize(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def format_constraints(freeze_lines, python):
    """constraints.txt's text from ``pip freeze`` lines, pinned for Python ``python`` ("3.11").

    geolab itself is left out, and so is any line that is not ``name==version`` (a package
    installed from a path or a URL cannot be pinned by version).
    """
    marker = ' ; python_version == "{}"'.format(python)
    pins, skipped = [], []
    for line in freeze_lines:
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        name, sep, version = line.partition("==")
        if not sep or not version or " " in line:
            skipped.append(line)
            continue
        if _normalize(name) == "geolab":
            continue
        pins.append(name + "==" + version + marker)
    for line in skipped:
        say("not pinned (not name==version): {}".format(line))
    return CONSTRAINTS_HEADER.format(python=python) + "\n".join(pins) + "\n"


def constraints_python(text=None):
    """The Python version constraints.txt was made with ("3.11"), or None."""
    if text is None:
        if not CONSTRAINTS.exists():
            return None
        text = CONSTRAINTS.read_text()
    for line in text.splitlines():
        if line.startswith("# python:"):
            return line.split(":", 1)[1].strip()
    return None


def constraints_note():
    made_with = constraints_python()
    here = "{}.{}".format(*sys.version_info[:2])
    if made_with and made_with != here:
        return (
            "note: constraints.txt pins the versions of Python {}; this is Python {}, so "
            "pip chooses versions within pyproject.toml's bounds (the notebooks' saved "
            "outputs were made with Python {})".format(made_with, here, made_with)
        )
    return None


def freeze(args):
    """Rewrite constraints.txt from the packages installed in the virtual environment."""
    python = venv_python()
    if not python.exists():
        raise SetupError(
            "no virtual environment at {}: run 'python3 course.py test' first, or "
            "set GEOLAB_VENV to the environment to freeze".format(VENV)
        )
    listing = subprocess.run(
        [str(python), "-m", "pip", "freeze", "--exclude-editable"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    version = subprocess.run(
        [str(python), "-c", "import sys; print('%d.%d' % sys.version_info[:2])"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    output = Path(args[0]) if args else CONSTRAINTS
    output.write_text(format_constraints(listing.splitlines(), version))
    count = sum(1 for line in output.read_text().splitlines() if line and line[0] != "#")
    say("wrote {} ({} packages pinned, Python {}, from {})".format(output, count, version, VENV))


# -- the commands ----------------------------------------------------------------------------
#: The students' Jupyter configuration (nbgrader's instructor tools off, no news prompt or
#: update check, a file browser that shows the lesson names in full, a quiet server log):
#: put first on JUPYTER_CONFIG_PATH by `course.py lab`, and by the hub for every student.
STUDENT_CONFIG = ROOT / "hub" / "student"
#: The course's server extensions, for students and instructors alike (TCP_NODELAY, saved
#: notebooks that keep the static pictures of live views): a jupyter_server_config.d folder,
#: whose extension table jupyter_server merges into the others' (hub/server/README.md).
SERVER_CONFIG = ROOT / "hub" / "server"


def lab_command(args, environ=None, root=None):
    """The command and environment of `course.py lab [--instructor] [JupyterLab arguments]`.

    Students (the default) get the configuration of ``STUDENT_CONFIG``; ``--instructor``
    leaves it out, so nbgrader's menu, sidebar and "Create Assignment" are there. Both get
    ``SERVER_CONFIG`` (geolab's server extensions) on ``JUPYTER_CONFIG_PATH``.
    """
    args = list(args)
    instructor = "--instructor" in args
    if instructor:
        args.remove("--instructor")
    root = Path(ROOT if root is None else root)
    cmd = [
        bin_dir() / "jupyter",
        "lab",
        "--ServerApp.root_dir={}".format(root),
        "--LabApp.default_url=/lab/tree/notebooks",
    ]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--allow-root")  # JupyterLab refuses root otherwise
    # 3D views reach the browser through JupyterLab's own address (jupyter-server-proxy), so
    # they work wherever the page does: through an ssh tunnel, in a container, on a hub
    env = dict(os.environ if environ is None else environ)
    env.setdefault("PYVISTA_TRAME_SERVER_PROXY_PREFIX", "/proxy/")
    ours = [str(root / SERVER_CONFIG.relative_to(ROOT))]
    if instructor:
        # the default settings without the student configuration: no news prompt either
        cmd.append("--LabApp.app_settings_dir={}".format(root / "hub" / "settings"))
    else:
        ours.insert(0, str(root / STUDENT_CONFIG.relative_to(ROOT)))
    paths = [p for p in env.get("JUPYTER_CONFIG_PATH", "").split(os.pathsep) if p]
    env["JUPYTER_CONFIG_PATH"] = os.pathsep.join(ours + [p for p in paths if p not in ours])
    return cmd + args, env


def trust_command(root=None):
    """`jupyter trust` on the course's notebooks (lessons and exercises).

    The notebooks are committed with their outputs, which Jupyter shows only from notebooks
    it has signed itself; unsigned, each one logs "Notebook ... is not trusted" when it is
    opened. Signing them (in the student's own signature database) says: these outputs are
    the course's, the same code ``course.py`` has just installed and runs.
    """
    root = Path(ROOT if root is None else root)
    notebooks = sorted(root.glob("notebooks/*.ipynb")) + sorted(root.glob("exercises/*/*.ipynb"))
    return [bin_dir() / "jupyter", "trust"] + notebooks


def lab(args):
    ensure_venv()
    ensure_installed("course")
    cmd, env = lab_command(args)
    # not fatal: unsigned notebooks open all the same, with a warning each in the log
    subprocess.run([str(c) for c in trust_command()], cwd=ROOT, env=env, stdout=subprocess.DEVNULL)
    mode = "instructor" if "--instructor" in args else "student"
    say(
        "JupyterLab ({} mode) prints the address with its token below "
        "(for example http://localhost:8888/lab/tree/notebooks?token=...); open it in a "
        "browser".format(mode)
    )
    run(cmd, cwd=ROOT, env=env)


#: What `course.py test` gives pytest: the whole suite, two workers, strict nbval.
FULL_TIER = [
    "-n",
    "2",
    "--dist",
    "loadscope",
    "--nbval",
    "--nbval-sanitize-with",
    "tests/nbval_sanitize.cfg",
]
#: What `course.py test --quick` gives pytest: no browser, no notebooks, no kernels, no hub,
#: nothing slow.
QUICK_TIER = ["tests", "-n", "2", "-m", "not browser and not kernel and not slow and not hub"]


def pytest_command(args):
    """The pytest command line of `course.py test [--quick] [pytest arguments]`."""
    args = list(args)
    tier = FULL_TIER
    if "--quick" in args:
        args.remove("--quick")
        tier = QUICK_TIER
    return [venv_python(), "-m", "pytest"] + tier + args


def test(args):
    ensure_venv()
    ensure_installed("test")
    check_system_libraries()
    env = _headless_settings().headless_environ(override=True)
    if shutil.which("npm") and "--quick" not in args:
        # three.js and esbuild at the lock's versions, so that the full suite rebuilds the 3D
        # view's bundle and checks it is the committed one (tests/test_view3d.py)
        ensure_npm_packages(ROOT / "js", "the 3D view's bundle is built")
    cmd = pytest_command(args)
    say(" ".join(str(c) for c in cmd))
    sys.exit(subprocess.run([str(c) for c in cmd], cwd=ROOT, env=env).returncode)


#: What `course.py lint` runs, in this order: ruff's linter, ruff's formatter (check only) and
#: mypy, all configured in pyproject.toml.
LINTERS = (["ruff", "check"], ["ruff", "format", "--check"], ["mypy"])


def lint(args):
    """Lint, format-check and type-check the package, the tests and the benchmarks."""
    ensure_venv()
    ensure_installed("test")
    failed = []
    for tool in LINTERS:
        cmd = [venv_python(), "-m"] + tool + list(args)
        say(" ".join(str(c) for c in cmd))
        if subprocess.run([str(c) for c in cmd], cwd=ROOT).returncode:
            failed.append(" ".join(tool))
    if failed:
        raise SetupError("these checks failed: {}".format(", ".join(failed)))
    say("lint, format and type checks passed")


def execute(args):
    """Developers: run lessons top to bottom, headless, and save them as the course commits them."""
    ensure_venv()
    ensure_installed("test")
    names = list(args) or sorted(str(p) for p in (ROOT / "notebooks").glob("[01][0-9]_*.ipynb"))
    run([venv_python(), "-m", "geolab.viz.view3d.saving"] + names, cwd=ROOT)


# -- the website and the public links --------------------------------------------------------
SITE_DIR = ROOT / "site"
SITE_OUT = ROOT / "build" / "site"
#: Printed in place of the repository while neither a git remote nor the setting gives one.
PLACEHOLDER = "https://github.com/OWNER/REPO"


def setting(name, text=None):
    """A string setting of ``[tool.geolab]`` in pyproject.toml, or None (no tomllib needed)."""
    if text is None:
        text = (ROOT / "pyproject.toml").read_text()
    table = re.search(r"^\[tool\.geolab\]\s*$(.*?)(?=^\[|\Z)", text, re.M | re.S)
    if not table:
        return None
    value = re.search(r'^{}\s*=\s*"([^"]*)"'.format(re.escape(name)), table.group(1), re.M)
    return value.group(1) if value else None


def git_remote(root=None):
    """The URL of the ``origin`` remote of the repository, or None."""
    try:
        result = subprocess.run(
            ["git", "-C", str(ROOT if root is None else root), "remote", "get-url", "origin"],
            capture_output=True,
            text=True,
            timeout=30,
        )
    except (OSError, subprocess.TimeoutExpired):
        return None
    url = result.stdout.strip()
    return url if result.returncode == 0 and url else None


def parse_repository(url):
    """(host, owner, name) of a GitHub-style https or ssh URL, or None."""
    url = url.strip()
    match = re.match(
        r"^(?:https?|git|ssh)://(?:[^@/]+@)?([^/:]+)(?::\d+)?/([^/]+)/([^/]+?)"
        r"(?:\.git)?/?$",
        url,
    ) or re.match(r"^[^@/]+@([^:/]+):([^/]+)/([^/]+?)(?:\.git)?/?$", url)
    if not match:
        return None
    return match.group(1).lower(), match.group(2), match.group(3)


def course_links(remote=None, configured=None, branch="main", hub="https://HUB"):
    """The course's public links, from the git remote, else from ``[tool.geolab] repository``.

    Returns a dict: ``repository`` (https), where it came from (``source``), ``binder``,
    ``nbgitpuller`` (for a JupyterHub at ``hub``) and ``published`` (False while the
    repository is the placeholder).
    """
    try:
        from urllib.parse import quote
    except ImportError:  # pragma: no cover - Python 2 reaches the version check first
        quote = None
    source, parsed = "placeholder", parse_repository(PLACEHOLDER)
    for where, url in (("git remote origin", remote), ("pyproject.toml [tool.geolab]", configured)):
        found = parse_repository(url) if url else None
        if found:
            source, parsed = where, found
            break
    host, owner, name = parsed
    repository = "https://{}/{}/{}".format(host, owner, name)
    if host == "github.com":
        binder = "https://mybinder.org/v2/gh/{}/{}/HEAD?urlpath=lab/tree/notebooks".format(
            owner, name
        )
    elif host.startswith("gitlab"):
        binder = "https://mybinder.org/v2/gl/{}/HEAD?urlpath=lab/tree/notebooks".format(
            quote(owner + "/" + name, safe="")
        )
    else:
        binder = "https://mybinder.org/v2/git/{}/HEAD?urlpath=lab/tree/notebooks".format(
            quote(repository + ".git", safe="")
        )
    puller = "{}/hub/user-redirect/git-pull?repo={}&branch={}&urlpath={}".format(
        hub.rstrip("/"),
        quote(repository, safe=""),
        quote(branch, safe=""),
        quote("lab/tree/{}/notebooks".format(name), safe=""),
    )
    return {
        "repository": repository,
        "source": source,
        "binder": binder,
        "nbgitpuller": puller,
        "published": source != "placeholder" and repository != PLACEHOLDER,
    }


def current_links(hub="https://HUB"):
    return course_links(git_remote(), setting("repository"), setting("branch") or "main", hub)


def links(args):
    """Print the Binder and nbgitpuller links of the course (``--hub URL`` for the hub's)."""
    hub = "https://HUB"
    if "--hub" in args and args.index("--hub") + 1 < len(args):
        hub = args[args.index("--hub") + 1]
    found = current_links(hub)
    print("repository:  {}   (from the {})".format(found["repository"], found["source"]))
    print("Binder:      {}".format(found["binder"]))
    print("nbgitpuller: {}".format(found["nbgitpuller"]))
    if not found["published"]:
        say(
            "no git remote 'origin' and no repository in pyproject.toml's [tool.geolab]: set "
            "'repository = \"https://github.com/you/geolab\"' there (or add the remote) once "
            "the course is published"
        )
    if hub == "https://HUB":
        say(
            "HUB is your JupyterHub's address: python3 course.py links --hub https://hub.example.org"
        )


def ensure_npm_packages(folder, purpose):
    """``npm ci`` in ``folder`` (the versions of its package-lock.json), unless done already.

    ``purpose`` says what needs them, for the message when npm is missing."""
    npm = shutil.which("npm")
    if not npm:
        raise SetupError(
            "{} from npm, and npm is missing: install Node.js with npm "
            "(Debian/Ubuntu: sudo apt-get install npm)".format(purpose)
        )
    lock = Path(folder) / "package-lock.json"
    stamp = Path(folder) / "node_modules" / ".geolab-lock.sha256"
    digest = hashlib.sha256(lock.read_bytes()).hexdigest()
    if not (stamp.exists() and stamp.read_text() == digest):
        run([npm, "ci", "--no-audit", "--no-fund", "--loglevel=error"], cwd=folder)
        stamp.write_text(digest)


def ensure_mathjax():
    """``npm ci`` in site/ (MathJax, at the version of package-lock.json), unless done already."""
    ensure_npm_packages(SITE_DIR, "the website bundles MathJax")


def site(args):
    """Build the course website from the committed notebooks into build/site (or ARGS[0])."""
    import json
    import time

    start = time.time()
    ensure_venv()
    ensure_installed("site")
    ensure_mathjax()
    out = Path(args[0]).resolve() if args else SITE_OUT
    found = current_links()
    env = _headless_settings().headless_environ(override=True)
    run(
        [
            venv_python(),
            SITE_DIR / "build.py",
            out,
            "--links-json",
            json.dumps(found if found["published"] else {}),
        ],
        cwd=ROOT,
        env=env,
    )
    say(
        "site built in {:.0f} s (with npm); open {}".format(time.time() - start, out / "index.html")
    )


def main(argv):
    commands = {
        "lab": lab,
        "test": test,
        "lint": lint,
        "freeze": freeze,
        "execute": execute,
        "site": site,
        "links": links,
    }
    try:
        check_python()
        if not argv or argv[0] not in commands:
            print(__doc__)
            return 2
        commands[argv[0]](argv[1:])
    except SetupError as exc:
        say("error: {}".format(exc))
        return 1
    except subprocess.CalledProcessError as exc:
        say("failed: {}".format(exc))
        return exc.returncode or 1
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
