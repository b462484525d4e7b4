"""Start a command under resource limits: the launcher of every grading kernel.

    python sandbox.py --cpu SECONDS --memory MB --files MB --processes N -- COMMAND ...

The grader runs this file by its path (not as ``geolab.grading.sandbox``), so it imports
nothing but the standard library. It lowers the limits of its own process with
``resource.setrlimit`` and then replaces itself by the command (``os.execvp``), which inherits
them:

* ``RLIMIT_CPU`` -- CPU seconds of the kernel process (it is killed past them);
* ``RLIMIT_AS`` -- address space, so memory (enforced on Linux; macOS accepts it but does not
  enforce it, so there only the timeouts hold a runaway allocation);
* ``RLIMIT_FSIZE`` -- the largest file it may write; ``RLIMIT_CORE`` 0, no core dumps;
* ``RLIMIT_NPROC`` -- processes and threads of the user. The limit counts all of the user's
  processes, so it is set to those running now plus ``--processes`` (on Linux, counted in
  ``/proc``); where they cannot be counted (macOS) it is left alone.

A limit that the system refuses to lower is left as it is (and said on stderr, which the
grader discards), so grading still works where a limit is not supported.
"""

import argparse
import os
import sys
from types import ModuleType

resource: ModuleType | None  # the module, or None where the system has none
try:
    import resource
except ImportError:  # Windows: no resource limits (the grader needs a POSIX system anyway)
    resource = None

MB = 1024 * 1024


def _lower(which, soft, hard=None):
    if resource is None or not hasattr(resource, which):
        return
    key = getattr(resource, which)
    old_soft, old_hard = resource.getrlimit(key)
    hard = soft if hard is None else hard
    if old_hard != resource.RLIM_INFINITY:
        hard = min(hard, old_hard)
        soft = min(soft, hard)
    try:
        resource.setrlimit(key, (soft, hard))
    except (ValueError, OSError) as error:
        print(f"sandbox: {which} left at {old_soft}, {old_hard}: {error}", file=sys.stderr)


def user_tasks():
    """How many processes and threads the current user runs (Linux), else None."""
    uid, count = os.getuid(), 0
    try:
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            try:
                if os.stat(f"/proc/{pid}").st_uid == uid:
                    count += len(os.listdir(f"/proc/{pid}/task"))
            except OSError:
                continue
    except OSError:
        return None
    return count


def apply_limits(cpu, memory, files, processes):
    """Lower this process's limits (see the module's docstring); each argument 0 = no limit."""
    if cpu:
        _lower("RLIMIT_CPU", int(cpu), int(cpu) + 5)
    if memory:
        _lower("RLIMIT_AS", int(memory * MB))
    if files:
        _lower("RLIMIT_FSIZE", int(files * MB))
    _lower("RLIMIT_CORE", 0)
    if processes:
        running = user_tasks()
        if running is not None:
            _lower("RLIMIT_NPROC", running + int(processes))


def main(argv=None):
    parser = argparse.ArgumentParser(prog="sandbox.py")
    parser.add_argument("--cpu", type=float, default=0)
    parser.add_argument("--memory", type=float, default=0)
    parser.add_argument("--files", type=float, default=0)
    parser.add_argument("--processes", type=int, default=0)
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command given")
    apply_limits(args.cpu, args.memory, args.files, args.processes)
    os.execvp(command[0], command)


if __name__ == "__main__":
    main()
