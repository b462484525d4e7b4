"""The sandbox of a grading kernel: bubblewrap, a cgroup, a user id of its own, limits.

Two roles in one file (standard library only):

* **importable** (``from geolab.grading.sandbox import Box``): the grader's side. A :class:`Box`
  is one kernel's sandbox; :meth:`Box.command` wraps the kernel's command line, and
  :meth:`Box.close` ends every process the kernel started and returns only when none is left;
* **a script**, ``python sandbox.py --cpu S --memory MB --files MB --processes N [--uid U] --
  COMMAND``: the last step before the kernel, run inside the sandbox. It lowers the
  ``resource`` limits of its process (CPU seconds, address space, file size, no core dumps,
  processes), drops to the user id ``U`` if given, and replaces itself by the command.

On Linux with bubblewrap (``bwrap``, Debian's package ``bubblewrap``) the kernel runs in
``bwrap --unshare-pid --unshare-net --unshare-ipc --unshare-uts --die-with-parent
--new-session --clearenv`` with a root of its own: read-only binds of ``/usr`` (and the
``/lib*``, ``/bin`` links), of the few ``/etc`` files the dynamic linker reads, of Python's
prefixes (the virtual environment and the Python it was made from) and of a *copy* of the
``geolab`` package (without ``geolab.grading``) at ``/opt/geolab``; an empty ``tmpfs`` for
``/tmp`` and for its home, which is also its working folder; a fresh ``/proc`` and a minimal
``/dev``; and, writable, only the folder of its Jupyter sockets. So it sees no network (only
its own loopback), no course repository (no ``solutions/``, no other submission, no marks)
and none of the grader's environment variables (:data:`ALLOWED_ENV` only).

Limits that cover the kernel *and its children*:

* a **cgroup** per kernel when the grader may make one (root, or a delegated hierarchy):
  cgroup v2 (``memory.max``, ``memory.swap.max`` 0, ``pids.max``, ``cgroup.kill``) or the v1
  ``memory`` and ``pids`` controllers; the kernel's launcher joins it before ``bwrap`` starts,
  so every process it forks is counted and killed with it;
* a **user id of its own** when the grader runs as root: the kernel is started as root inside
  the sandbox, and the launcher above drops to a random unprivileged uid before the kernel
  starts, so ``RLIMIT_NPROC`` (which root ignores) counts this kernel's processes alone, and
  every process left with that uid can be found and killed;
* the **pid namespace**: when the kernel's sandbox ends (its ``bwrap`` killed, or the grader
  gone: ``--die-with-parent``), the kernel of Linux kills every process in it.

Without a cgroup the memory limit is ``RLIMIT_AS`` per process (a kernel and its forks may
together use more); without bwrap (macOS, or Linux without the package) only the ``resource``
limits and the empty working folder hold: :func:`problems` lists what does not.
"""

from __future__ import annotations

import argparse
import os
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from types import ModuleType

resource: ModuleType | None  # the module, or None where the system has none
try:
    import resource
except ImportError:  # Windows: no resource limits (the grader needs a POSIX system anyway)
    resource = None

MB = 1024 * 1024

#: Where things are inside the sandbox (the copy of geolab is at the same path as outside,
#: a folder of /tmp that holds nothing else: see :func:`geolab_view`).
HOME = "/home/student"
LAUNCHER = "/opt/geolab-sandbox/sandbox.py"

#: The environment of a sandboxed kernel is these variables only (set by the grader).
ALLOWED_ENV = (
    "PATH",
    "PWD",
    "HOME",
    "USER",
    "LOGNAME",
    "LANG",
    "LC_ALL",
    "TMPDIR",
    "PYTHONPATH",
    "PYTHONDONTWRITEBYTECODE",
    "PYTHONNOUSERSITE",
    "PYTHONHASHSEED",
    "IPYTHONDIR",
    "MPLCONFIGDIR",
    "MPLBACKEND",
    "XDG_CACHE_HOME",
    "OPENBLAS_NUM_THREADS",
    "OMP_NUM_THREADS",
    "MKL_NUM_THREADS",
    "PYVISTA_OFF_SCREEN",
    "PYVISTA_JUPYTER_BACKEND",
    "VTK_DEFAULT_OPENGL_WINDOW",
)

#: The /etc files the dynamic linker and Python read (bound read-only when they exist).
ETC_FILES = (
    "/etc/ld.so.cache",
    "/etc/ld.so.conf",
    "/etc/ld.so.conf.d",
    "/etc/alternatives",
    "/etc/localtime",
    "/etc/nsswitch.conf",
)

#: Unprivileged user ids for the kernels of a grader that runs as root (one per kernel).
UID_RANGE = (1_500_000_000, 1_900_000_000)
#: The user ids given to the kernels of this process so far.
USED_UIDS: set[int] = set()


# == the launcher (the script's side) ========================================================
def _lower(which, soft, hard=None):
    if resource is None or not hasattr(resource, which):
        return
    key = getattr(resource, which)
    old_soft, old_hard = resource.getrlimit(key)
    hard = soft if hard is None else hard
    if old_hard != resource.RLIM_INFINITY and os.geteuid() != 0:
        hard = min(hard, old_hard)
        soft = min(soft, hard)
    try:
        resource.setrlimit(key, (soft, hard))
    except (ValueError, OSError) as error:
        print(f"sandbox: {which} left at {old_soft}, {old_hard}: {error}", file=sys.stderr)


def user_tasks(uid=None):
    """How many processes and threads a user runs (Linux, from /proc), else None."""
    uid, count = os.getuid() if uid is None else uid, 0
    try:
        names = os.listdir("/proc")
    except OSError:
        return None
    for pid in names:
        if pid.isdigit() and _uid_of(pid) == uid:
            try:
                count += len(os.listdir(f"/proc/{pid}/task"))
            except OSError:
                continue
    return count


def _uid_of(pid, living=False):
    """The real uid of a process (from /proc/PID/status), or None.

    ``living``: None for a zombie too (it has ended; only its exit status waits to be read).
    """
    try:
        with open(f"/proc/{pid}/status", encoding="ascii", errors="replace") as fh:
            uid = None
            for line in fh:
                if line.startswith("State:") and living and line.split()[1] in "ZX":
                    return None
                if line.startswith("Uid:"):
                    uid = int(line.split()[1])
                    break
            return uid
    except (OSError, ValueError, IndexError):
        return None


def apply_limits(cpu, memory, files, processes, own_uid=False):
    """Lower this process's limits (see the module's docstring); each argument 0 = no limit.

    ``own_uid``: the process is about to become a user of its own, so the process limit is
    ``processes`` itself rather than the user's processes plus ``processes``.
    """
    if cpu:
        _lower("RLIMIT_CPU", int(cpu), int(cpu) + 5)
    if memory:
        _lower("RLIMIT_AS", int(memory * MB))
    if files:
        _lower("RLIMIT_FSIZE", int(files * MB))
    _lower("RLIMIT_CORE", 0)
    if processes:
        running = 0 if own_uid else user_tasks()
        if running is not None:
            _lower("RLIMIT_NPROC", running + int(processes))


def main(argv=None):
    parser = argparse.ArgumentParser(prog="sandbox.py")
    parser.add_argument("--cpu", type=float, default=0)
    parser.add_argument("--memory", type=float, default=0)
    parser.add_argument("--files", type=float, default=0)
    parser.add_argument("--processes", type=int, default=0)
    parser.add_argument("--uid", type=int, default=None)
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command given")
    apply_limits(args.cpu, args.memory, args.files, args.processes, args.uid is not None)
    if args.uid is not None:
        os.setgroups([])
        os.setgid(args.uid)
        os.setuid(args.uid)  # from root: every capability goes too
        if os.getuid() != args.uid or os.geteuid() != args.uid:
            sys.exit("sandbox: could not drop to the kernel's own user id")
    os.execvp(command[0], command)


# == the fork server (the grader's warm parent of kernels) ===================================
def _setns(pid, names=("ipc", "uts", "net", "pid", "mnt")):
    """Join the namespaces of process ``pid`` (Linux, root): its children are in its pid ns."""
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    fds = [os.open(f"/proc/{pid}/ns/{name}", os.O_RDONLY) for name in names]
    try:
        for name, fd in zip(names, fds):
            if libc.setns(fd, 0) != 0:
                raise OSError(
                    ctypes.get_errno(), f"setns {name}: {os.strerror(ctypes.get_errno())}"
                )
    finally:
        for fd in fds:
            os.close(fd)


def _forked_kernel(request):
    """In the kernel process (already in the sandbox's namespaces): limits, uid, the kernel."""
    os.setsid()
    devnull = os.open("/dev/null", os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(devnull, fd)
    os.closerange(3, 1 << 16)
    cpu, memory, files, processes = request["limits"]
    apply_limits(cpu, memory, files, processes, own_uid=True)
    uid = int(request["uid"])
    os.setgroups([])
    os.setgid(uid)
    os.setuid(uid)
    if os.getuid() != uid or os.geteuid() != uid:
        os._exit(70)
    import ctypes

    # A process that changed its uid without exec is not "dumpable": its /proc files would
    # stay root's. It is the kernel's own process now: let it read them (PR_SET_DUMPABLE).
    ctypes.CDLL(None, use_errno=True).prctl(4, 1, 0, 0, 0)
    os.environ.clear()
    os.environ.update(request["env"])
    os.chdir(HOME)
    sys.argv = ["ipykernel_launcher", "-f", request["connection_file"]]
    from ipykernel import kernelapp

    kernelapp.IPKernelApp.launch_instance()
    os._exit(0)


def zygote():
    """The fork server: import the kernel's modules once, then fork one kernel per request.

    Reads one JSON request per line on stdin (``ns``: a process of the fresh sandbox, ``uid``,
    ``cgroup``: files to join, ``limits``, ``env``, ``connection_file``) and answers one
    JSON line, ``{"pid": host pid of the kernel}`` or ``{"error": text}``. Each kernel is
    forked while this process has one thread and has run no student code; the child joins
    the cgroup and the namespaces of the sandbox (so it sees only the sandbox's files,
    network and processes), drops to the kernel's own uid under the limits, and starts
    ipykernel on the connection file. Ends at the end of stdin (the grader gone).
    """
    import json
    import threading

    import ipykernel.kernelapp  # noqa: F401  (the warm part: imported once, here)
    import IPython  # noqa: F401
    import numpy  # noqa: F401

    import geolab  # noqa: F401  (the copy of geolab_view: PYTHONPATH)

    out = sys.stdout
    for line in sys.stdin:
        try:
            request = json.loads(line)
        except ValueError:
            continue
        if threading.active_count() != 1:
            out.write(json.dumps({"error": "the fork server has threads"}) + "\n")
            out.flush()
            continue
        r, w = os.pipe()
        first = os.fork()
        if first == 0:  # joins the sandbox, forks the kernel into its pid namespace, exits
            try:
                os.close(r)
                for path in request["cgroup"]:
                    _write(path, os.getpid())
                _setns(int(request["ns"]))
                os.chdir("/")
                kernel = os.fork()
                if kernel == 0:
                    os.close(w)
                    try:
                        _forked_kernel(request)
                    finally:
                        os._exit(71)
                os.write(w, json.dumps({"pid": kernel}).encode())
            except BaseException as error:
                os.write(w, json.dumps({"error": repr(error)[:300]}).encode())
            os._exit(0)
        os.close(w)
        data = b""
        while True:
            chunk = os.read(r, 4096)
            if not chunk:
                break
            data += chunk
        os.close(r)
        os.waitpid(first, 0)
        out.write((data.decode() or json.dumps({"error": "no answer"})) + "\n")
        out.flush()


# == the grader's side =======================================================================
def bwrap_path():
    return shutil.which("bwrap")


def _oom_kill_count(path):
    """The ``oom_kill`` count of a cgroup's memory file (v1 ``memory.oom_control``, v2
    ``memory.events``), 0 if it cannot be read."""
    try:
        with open(path, encoding="ascii") as fh:
            for line in fh:
                if line.startswith("oom_kill "):
                    return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        pass
    return 0


class _CGroupV1:
    """A cgroup in the v1 ``memory`` and ``pids`` hierarchies."""

    def __init__(self, name, memory_mb, processes):
        self.dirs = []
        try:
            for controller in ("memory", "pids"):
                path = os.path.join("/sys/fs/cgroup", controller, name)
                os.mkdir(path)
                self.dirs.append(path)
            mem = self.dirs[0]
            if memory_mb:
                _write(os.path.join(mem, "memory.limit_in_bytes"), int(memory_mb * MB))
                swap = os.path.join(mem, "memory.memsw.limit_in_bytes")
                if os.path.exists(swap):
                    _write(swap, int(memory_mb * MB))
            if processes:
                _write(os.path.join(self.dirs[1], "pids.max"), int(processes))
        except OSError:
            self.remove()
            raise

    @property
    def procs_files(self):
        return [os.path.join(d, "cgroup.procs") for d in self.dirs]

    def pids(self):
        out = set()
        for path in self.procs_files:
            try:
                with open(path, encoding="ascii") as fh:
                    out.update(int(x) for x in fh.read().split())
            except OSError:
                pass
        return out

    def kill(self):
        for pid in self.pids():
            _kill(pid)

    def oom_kills(self):
        return _oom_kill_count(os.path.join(self.dirs[0], "memory.oom_control"))

    def remove(self):
        for path in reversed(self.dirs):
            try:
                os.rmdir(path)
            except OSError:
                pass


class _CGroupV2:
    """A cgroup in the unified (v2) hierarchy, under the grader's own or the root."""

    def __init__(self, name, memory_mb, processes, parent):
        self.path = os.path.join(parent, name)
        os.mkdir(self.path)
        self.dirs = [self.path]
        try:
            if memory_mb:
                _write(os.path.join(self.path, "memory.max"), int(memory_mb * MB))
                if os.path.exists(os.path.join(self.path, "memory.swap.max")):
                    _write(os.path.join(self.path, "memory.swap.max"), 0)
            if processes:
                _write(os.path.join(self.path, "pids.max"), int(processes))
        except OSError:
            self.remove()
            raise

    @property
    def procs_files(self):
        return [os.path.join(self.path, "cgroup.procs")]

    def pids(self):
        try:
            with open(self.procs_files[0], encoding="ascii") as fh:
                return {int(x) for x in fh.read().split()}
        except OSError:
            return set()

    def kill(self):
        try:
            _write(os.path.join(self.path, "cgroup.kill"), 1)
        except OSError:
            for pid in self.pids():
                _kill(pid)

    def oom_kills(self):
        return _oom_kill_count(os.path.join(self.path, "memory.events"))

    def remove(self):
        try:
            os.rmdir(self.path)
        except OSError:
            pass


def _write(path, value):
    with open(path, "w", encoding="ascii") as fh:
        fh.write(str(value))


def _kill(pid):
    try:
        os.kill(pid, signal.SIGKILL)
    except OSError:
        pass


def _v2_parent():
    """A writable cgroup v2 folder whose children get the memory and pids controllers."""
    root = "/sys/fs/cgroup"
    try:
        with open(os.path.join(root, "cgroup.subtree_control"), encoding="ascii") as fh:
            enabled = fh.read().split()
    except OSError:
        return None
    if {"memory", "pids"} <= set(enabled) and os.access(root, os.W_OK):
        return root
    return None


_CGROUP_KIND: list[str | None] = []


def cgroup_kind():
    """ "v2", "v1" or None: the kind of per-kernel cgroup this process can make (cached)."""
    if not _CGROUP_KIND:
        kind = None
        name = f"geolab-probe-{os.getpid()}-{secrets.token_hex(3)}"
        if sys.platform.startswith("linux"):
            if _v2_parent():
                try:
                    _CGroupV2(name, 0, 0, _v2_parent()).remove()
                    kind = "v2"
                except OSError:
                    pass
            if (
                kind is None
                and os.path.isdir("/sys/fs/cgroup/memory")
                and os.path.isdir("/sys/fs/cgroup/pids")
            ):
                try:
                    _CGroupV1(name, 0, 0).remove()
                    kind = "v1"
                except OSError:
                    pass
        _CGROUP_KIND.append(kind)
    return _CGROUP_KIND[0]


def make_cgroup(memory_mb, processes):
    """A fresh cgroup for one kernel, or None if none can be made here."""
    kind = cgroup_kind()
    name = f"geolab-grade-{os.getpid()}-{secrets.token_hex(6)}"
    try:
        if kind == "v2":
            return _CGroupV2(name, memory_mb, processes, _v2_parent())
        if kind == "v1":
            return _CGroupV1(name, memory_mb, processes)
    except OSError:
        return None
    return None


_VIEW: dict[str, str] = {}


def geolab_view():
    """A read-only copy of the geolab package (without geolab.grading), made once."""
    if "path" not in _VIEW:
        import atexit

        import geolab

        package = os.path.dirname(os.path.abspath(geolab.__file__))
        folder = tempfile.mkdtemp(prefix="geolab-view-")
        shutil.copytree(
            package, os.path.join(folder, "geolab"), ignore=shutil.ignore_patterns("grading")
        )
        # The launcher, so that the sandbox needs nothing of the repository at all.
        os.mkdir(os.path.join(folder, "launcher"))
        shutil.copy(os.path.abspath(__file__), os.path.join(folder, "launcher", "sandbox.py"))
        import compileall

        # Byte-compiled here (the kernels may not write), reusing the up-to-date caches of the
        # package (copied with their sources' times): each kernel imports it faster.
        compileall.compile_dir(os.path.join(folder, "geolab"), quiet=2)
        for base, _dirs, files in os.walk(folder):
            os.chmod(base, 0o755)
            for name in files:
                os.chmod(os.path.join(base, name), 0o644)
        _VIEW["path"] = folder
        atexit.register(shutil.rmtree, folder, True)
    return _VIEW["path"]


def _prefixes():
    """The folders Python needs: its prefixes and those of the interpreter it runs."""
    out = []
    for path in (
        sys.prefix,
        sys.exec_prefix,
        sys.base_prefix,
        sys.base_exec_prefix,
        os.path.dirname(os.path.dirname(os.path.realpath(sys.executable))),
    ):
        path = os.path.realpath(path)
        if path in ("/", "/usr") or path.startswith("/usr/"):
            continue
        if not any(path == p or path.startswith(p + os.sep) for p in out):
            out = [p for p in out if not p.startswith(path + os.sep)] + [path]
    return out


def _system_mounts():
    args = ["--ro-bind", "/usr", "/usr"]
    for top in ("/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
        if os.path.islink(top):
            args += ["--symlink", os.readlink(top), top]
        elif os.path.isdir(top):
            args += ["--ro-bind", top, top]
    for path in ETC_FILES:
        if os.path.exists(path):
            args += ["--ro-bind", path, path]
    return args


def _parents(path):
    """The folders above an absolute path, from the top down (not / itself)."""
    parts = os.path.normpath(path).split(os.sep)[1:-1]
    return ["/" + "/".join(parts[: i + 1]) for i in range(len(parts))]


def sandbox_env(headless=()):
    """The whole environment of a sandboxed kernel (nothing of the grader's)."""
    env = {
        "PATH": os.pathsep.join(
            [os.path.join(sys.prefix, "bin"), "/usr/local/bin", "/usr/bin", "/bin"]
        ),
        "HOME": HOME,
        "USER": "student",
        "LOGNAME": "student",
        "LANG": "C.UTF-8",
        "TMPDIR": "/tmp",
        "PYTHONPATH": geolab_view(),
        "PYTHONDONTWRITEBYTECODE": "1",
        "PYTHONNOUSERSITE": "1",
        "IPYTHONDIR": HOME + "/.ipython",
        "MPLCONFIGDIR": HOME + "/.matplotlib",
        "XDG_CACHE_HOME": HOME + "/.cache",
        "OPENBLAS_NUM_THREADS": "1",
        "OMP_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
        "MPLBACKEND": "Agg",
    }
    env.update({k: v for k, v in dict(headless).items() if k in ALLOWED_ENV})
    assert set(env) <= set(ALLOWED_ENV)
    return env


class Box:
    """One kernel's sandbox: its folders, its user id, its cgroup, its bwrap command line.

    ``bwrap=False`` (or no bwrap on the machine) gives the weaker fallback: an empty working
    folder and the ``resource`` limits only.
    """

    def __init__(self, limits, bwrap=True, headless=()):
        self.limits = limits
        self.bwrap = bwrap_path() if bwrap else None
        self.root = tempfile.mkdtemp(prefix="geolab-box-", dir=_tmp_root())
        os.chmod(self.root, 0o711)
        self.ipc = os.path.join(self.root, "ipc")  # the Jupyter sockets: the one writable bind
        os.mkdir(self.ipc, 0o700)
        self.uid = None
        if self.bwrap and os.geteuid() == 0:
            self.uid = secrets.randbelow(UID_RANGE[1] - UID_RANGE[0]) + UID_RANGE[0]
            USED_UIDS.add(self.uid)
            os.chown(self.ipc, self.uid, self.uid)
        self.cgroup = make_cgroup(limits.memory, limits.processes) if self.bwrap else None
        self.headless = dict(headless)
        # Without bwrap the kernel works in a folder of the host: an empty one of its own.
        self.cwd = HOME if self.bwrap else os.path.join(self.root, "work")
        if not self.bwrap:
            os.mkdir(self.cwd)
        self.closed = False

    # -- the command line --------------------------------------------------------------------
    def give(self, path):
        """Let the kernel's user read a file the grader wrote (its connection file)."""
        if self.uid is not None:
            os.chown(path, self.uid, self.uid)

    def env(self):
        """The environment of the command that :meth:`command` returns."""
        if self.bwrap:
            return {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "LANG": "C.UTF-8"}
        env = dict(os.environ)
        env.update({k: v for k, v in self.headless.items() if k not in env})
        env.update(
            {
                "HOME": self.cwd,
                "TMPDIR": self.cwd,
                "TEMP": self.cwd,
                "TMP": self.cwd,
                "IPYTHONDIR": os.path.join(self.cwd, ".ipython"),
                "MPLCONFIGDIR": os.path.join(self.cwd, ".matplotlib"),
                "XDG_CACHE_HOME": os.path.join(self.cwd, ".cache"),
                "PYTHONDONTWRITEBYTECODE": "1",
                "OPENBLAS_NUM_THREADS": "1",
                "OMP_NUM_THREADS": "1",
                "MKL_NUM_THREADS": "1",
            }
        )
        return env

    def command(self, cmd):
        """The kernel's command line ``cmd`` wrapped in this sandbox."""
        limits = self.limits
        argv = [
            "--cpu",
            str(limits.cpu),
            "--memory",
            str(limits.memory),
            "--files",
            str(limits.files),
            "--processes",
            str(limits.processes),
        ]
        if not self.bwrap:
            return [sys.executable, "-I", "-S", os.path.abspath(__file__), *argv, "--", *cmd]
        view = geolab_view()
        if self.uid is not None:
            argv += ["--uid", str(self.uid)]
        inner = [sys.executable, "-I", "-S", LAUNCHER, *argv, "--", *cmd]
        box = [
            self.bwrap,
            "--unshare-pid",
            "--unshare-net",
            "--unshare-ipc",
            "--unshare-uts",
            "--unshare-cgroup-try",
            "--die-with-parent",
            "--new-session",
        ]
        if os.geteuid() != 0:
            box.append("--unshare-user")
        # The folders above each bind: readable by all (bwrap would make them 0700 as root).
        parents = set()
        for dest in [*_prefixes(), LAUNCHER, "/etc/x"]:
            for parent in _parents(dest):
                if parent not in parents:
                    parents.add(parent)
                    box += ["--perms", "0755", "--dir", parent]
        box += _system_mounts()
        for prefix in _prefixes():
            box += ["--ro-bind", prefix, prefix]
        # Empty tmpfs folders for /tmp and the home (also the working folder). Under a user
        # id of its own the kernel is not their owner (bwrap makes them as root): they are
        # open to all, which inside this mount namespace means to this kernel alone.
        open_to = "1777" if self.uid is not None else "0700"
        box += [
            "--ro-bind",
            os.path.join(view, "launcher", "sandbox.py"),
            LAUNCHER,
            "--proc",
            "/proc",
            "--dev",
            "/dev",
            "--perms",
            "1777" if self.uid is not None else "0700",
            "--tmpfs",
            "/tmp",
            "--perms",
            open_to,
            "--tmpfs",
            HOME,
        ]
        for parent in _parents(self.ipc) + _parents(os.path.join(view, "geolab", "x")):
            if not (parent in parents or parent == "/tmp"):
                parents.add(parent)
                box += ["--perms", "0755", "--dir", parent]
        box += [
            "--ro-bind",
            os.path.join(view, "geolab"),
            os.path.join(view, "geolab"),
            "--bind",
            self.ipc,
            self.ipc,
            "--chdir",
            HOME,
            "--clearenv",
        ]
        for key, value in sandbox_env(self.headless).items():
            box += ["--setenv", key, value]
        box += ["--", *inner]
        if self.cgroup is None:
            return box
        join = " && ".join(f'echo $$ > "{p}"' for p in self.cgroup.procs_files)
        return ["/bin/sh", "-c", f'{join} && exec "$@"', "geolab-sandbox", *box]

    # -- the end -----------------------------------------------------------------------------
    def processes(self):
        """The pids of every process of this kernel still running (that can be seen)."""
        pids = set(self.cgroup.pids()) if self.cgroup is not None else set()
        if self.uid is not None:
            try:
                names = os.listdir("/proc")
            except OSError:
                names = []
            pids |= {int(p) for p in names if p.isdigit() and _uid_of(p) == self.uid}
        # A zombie has ended (nothing runs, nothing is held but its exit status).
        return {p for p in pids if _uid_of(p, living=True) is not None}

    def kill(self, wait=10.0):
        """Kill every process of this kernel; True once none is left (within ``wait`` s)."""
        deadline = time.monotonic() + wait
        while True:
            pids = self.processes()
            if self.cgroup is not None:
                self.cgroup.kill()
            for pid in pids:
                _kill(pid)
            if not pids:
                return True
            if time.monotonic() > deadline:
                return False
            time.sleep(0.02)

    def close(self):
        """End every process of the kernel, then remove its cgroup and folders."""
        if self.closed:
            return True
        gone = self.kill()
        if self.cgroup is not None:
            self.cgroup.remove()
        shutil.rmtree(self.root, ignore_errors=True)
        self.closed = True
        return gone


def _tmp_root():
    # AF_UNIX paths are short (108 bytes on Linux, 104 on macOS): prefer /tmp to a long $TMPDIR.
    return "/tmp" if os.path.isdir("/tmp") and os.access("/tmp", os.W_OK) else None


_PROBE: dict[str, str | None] = {}


def probe(headless=()):
    """None if a sandboxed command runs here, else why not (cached per process)."""
    if "result" not in _PROBE:
        if not bwrap_path():
            _PROBE["result"] = "bubblewrap (bwrap) is not installed"
        else:
            from types import SimpleNamespace

            box = Box(SimpleNamespace(cpu=0, memory=0, files=0, processes=0), True, headless)
            try:
                cmd = box.command([sys.executable, "-I", "-S", "-c", "pass"])
                proc = subprocess.run(
                    cmd, env=box.env(), capture_output=True, text=True, timeout=60
                )
                _PROBE["result"] = (
                    None
                    if proc.returncode == 0
                    else (f"bwrap failed here: {' '.join(proc.stderr.split())[:300]}")
                )
            except (OSError, subprocess.SubprocessError) as error:
                _PROBE["result"] = f"bwrap failed here: {error}"
            finally:
                box.close()
    return _PROBE["result"]


def problems(sandboxed, cgroup):
    """What does not hold on this machine, as sentences (empty: everything holds)."""
    out = []
    if not sandboxed:
        out += [
            "the kernels are NOT sandboxed: they can reach the network, read every file "
            "this user can (solutions/, other submissions, the marks) and see this "
            "environment's variables; only the empty working folder and the resource "
            "limits hold"
        ]
        if sys.platform == "darwin":
            out += [
                "on macOS the memory limit (RLIMIT_AS) is not enforced and the process "
                "limit is not set"
            ]
    if not cgroup:
        out += [
            "no cgroup can be made here: the memory limit is per process (a kernel and "
            "its forks together may use more than --memory)"
        ]
        if os.geteuid() == 0 and not sandboxed:
            out += ["the process limit does nothing: the kernels run as root"]
    return out


if __name__ == "__main__":
    if sys.argv[1:] == ["--zygote"]:
        zygote()
    else:
        main()
