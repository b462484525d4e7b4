"""The student's side of grading: one sandboxed kernel per submission.

A :class:`Kernel` is one IPython kernel process, started through ``sandbox.py`` (CPU,
memory, file-size and process limits) in an empty temporary folder that is also its home, so
that nothing it writes by a relative path lands beside the submissions, in the repository or
in the marks. It runs the student's cells (:meth:`Kernel.run`) and serves the calls of a test
cell that runs in the grader (:meth:`Kernel.serve`): the kernel connects back to a Unix
socket of the grader and answers each call with plain data (see :mod:`.wire`).

A cell or call that runs past the timeout is interrupted, as Jupyter's stop button does, and
keeps what it had defined; only a kernel that does not come back within the grace period is
restarted (by :func:`geolab.grading.runner.run_plan`, which replays the cells before).
"""

from __future__ import annotations

import json
import os
import queue
import secrets
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .exercises import HEADLESS
from .wire import dumps

#: Where the kernel-side code comes from (its source is sent to the kernel, never imported).
WIRE_SOURCE = (Path(__file__).with_name("wire.py")).read_text(encoding="utf-8")
SANDBOX = str(Path(__file__).with_name("sandbox.py"))

#: Largest reply of one call that the grader reads, in bytes.
MAX_REPLY = 256 * 1024 * 1024



class KernelLost(Exception):
    """The kernel died, or did not come back from an interrupt: it must be restarted."""


class Interrupted(Exception):
    """A cell or call ran past the timeout and was interrupted; the kernel is still alive."""


def _tmp_root():
    # AF_UNIX paths are short on macOS (104 bytes): prefer /tmp to a long $TMPDIR.
    return "/tmp" if os.path.isdir("/tmp") and os.access("/tmp", os.W_OK) else None


class Limits:
    """Resource limits of one kernel process (0 = no limit)."""

    def __init__(self, cpu=0.0, memory=4096.0, files=64.0, processes=64):
        self.cpu, self.memory, self.files, self.processes = cpu, memory, files, processes

    def argv(self):
        return ["--cpu", str(self.cpu), "--memory", str(self.memory), "--files",
                str(self.files), "--processes", str(self.processes)]


def _manager_class():
    from jupyter_client import KernelManager

    class SandboxedKernelManager(KernelManager):
        """A kernel manager whose kernel command starts under ``sandbox.py``."""

        def format_kernel_cmd(self, extra_arguments=None):
            cmd = super().format_kernel_cmd(extra_arguments)
            return [sys.executable, SANDBOX, *self.geolab_limits.argv(), "--", *cmd]

    return SandboxedKernelManager


class Kernel:
    """One kernel process for one submission, in its own empty folder, under limits."""

    def __init__(self, timeout, grace=5.0, limits=None):
        self.timeout, self.grace = float(timeout), float(grace)
        self.limits = limits or Limits()
        self.private = tempfile.mkdtemp(prefix="geolab-grade-", dir=_tmp_root())
        self.cwd = os.path.join(self.private, "work")
        os.mkdir(self.cwd)
        self.names = {k: "_geolab_" + k + "_" + secrets.token_hex(6) for k in ("serve",)}
        self.km = self.kc = None
        self.restarts = 0

    # -- life cycle --------------------------------------------------------------------------
    def _env(self):
        env = dict(os.environ)
        env.update({k: v for k, v in HEADLESS.items() if k not in env})
        home = self.cwd
        env.update({
            "HOME": home, "TMPDIR": home, "TEMP": home, "TMP": home,
            "IPYTHONDIR": os.path.join(home, ".ipython"),
            "MPLCONFIGDIR": os.path.join(home, ".matplotlib"),
            "XDG_CACHE_HOME": os.path.join(home, ".cache"),
            "PYTHONDONTWRITEBYTECODE": "1",  # no __pycache__ written into the repository
            "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
        })
        return env

    def start(self):
        km = _manager_class()(kernel_name="python3")
        km.geolab_limits = self.limits
        km.connection_file = os.path.join(self.private, f"kernel-{secrets.token_hex(6)}.json")
        km.start_kernel(cwd=self.cwd, env=self._env(), stdout=subprocess.DEVNULL,
                        stderr=subprocess.DEVNULL)
        self.km = km
        self.kc = km.client()
        self.kc.start_channels()
        try:
            self.kc.wait_for_ready(timeout=60)
        except RuntimeError as error:
            raise KernelLost(f"the kernel did not start: {error} (is --memory too low?)") from error
        reply = self._request(self._preamble(), timeout=60)
        if reply.get("status") != "ok":
            raise KernelLost(f"the grader could not prepare the kernel: {reply.get('evalue')}")

    def _preamble(self):
        """Kernel-side code: the call server, and exit() switched off."""
        return f"""
def _geolab_setup(source={WIRE_SOURCE!r}):
    wire = {{"__name__": "geolab_grading_wire"}}
    exec(compile(source, "<geolab grading wire>", "exec"), wire)
    ip = get_ipython()
    def no_exit(*args, **kwargs):  # exit() would stop the kernel in the middle of grading
        raise SystemExit("exit() and quit() are switched off while grading")
    ip.ask_exit = no_exit
    user_ns = ip.user_ns
    def serve(address, key):
        from multiprocessing.connection import Client
        conn = Client(address, family="AF_UNIX", authkey=bytes.fromhex(key))
        try:
            while True:
                request = wire["json"].loads(conn.recv_bytes())
                if request["op"] == "done":
                    return
                if request["op"] == "describe":
                    conn.send_bytes(wire["kernel_describe"](user_ns, request["names"]).encode())
                else:
                    conn.send_bytes(wire["kernel_call"](user_ns, request["name"],
                                                        request["payload"]).encode())
        finally:
            conn.close()
    return serve
{self.names['serve']} = _geolab_setup()
del _geolab_setup
"""

    def stop(self):
        kc, km, self.kc, self.km = self.kc, self.km, None, None
        try:
            if kc is not None:
                kc.stop_channels()
        finally:
            if km is not None and km.has_kernel:
                km.shutdown_kernel(now=True)
                try:
                    km.cleanup_resources()
                except Exception:
                    pass

    def close(self):
        self.stop()
        shutil.rmtree(self.private, ignore_errors=True)

    def restart(self):
        self.stop()
        shutil.rmtree(self.cwd, ignore_errors=True)
        os.mkdir(self.cwd)
        self.restarts += 1
        self.start()

    # -- messages ----------------------------------------------------------------------------
    def _wait(self, msg_id, seconds):
        """The shell reply to msg_id, or None after `seconds`; KernelLost if it died."""
        deadline = time.monotonic() + seconds
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return None
            try:
                msg = self.kc.get_shell_msg(timeout=min(remaining, 0.5))
            except queue.Empty:
                self._drain()
                if not self.km.is_alive():
                    raise KernelLost("the kernel died") from None
                continue
            if msg.get("parent_header", {}).get("msg_id") == msg_id:
                self._drain()
                return msg["content"]

    def _drain(self, most=10_000):
        """Drop the kernel's output messages (at most `most`: a flood cannot hold us here)."""
        try:
            for _ in range(most):
                self.kc.get_iopub_msg(timeout=0)
        except queue.Empty:
            pass

    def _send(self, code):
        return self.kc.execute(code, silent=False, store_history=False, allow_stdin=False,
                               stop_on_error=False)

    def _request(self, code, timeout):
        """Run code; the reply's content. Interrupted / KernelLost past the timeout."""
        msg_id = self._send(code)
        reply = self._wait(msg_id, timeout)
        if reply is None:
            self._interrupt(msg_id, timeout)
        return reply

    def _interrupt(self, msg_id, timeout):
        try:
            self.km.interrupt_kernel()
        except Exception as error:
            raise KernelLost(f"timed out after {timeout:g} s and could not be interrupted "
                             f"({error})") from None
        if self._wait(msg_id, self.grace) is None:
            raise KernelLost(f"timed out after {timeout:g} s and ignored the interrupt for "
                             f"{self.grace:g} s")
        raise Interrupted(f"timed out after {timeout:g} s and was interrupted")

    def run(self, code):
        """Run a student or set-up cell: ("ok", "") or ("error", "Name: message").

        Raises Interrupted (the kernel survived a timeout) or KernelLost.
        """
        reply = self._request(code, self.timeout)
        if reply.get("status") == "error":
            ename, evalue = reply.get("ename", "Error"), reply.get("evalue", "")
            return "error", f"{ename}: {evalue}" if evalue else ename
        # exit() switched back on by the student, os._exit from a thread...: the kernel may
        # stop a moment after its cell. Find out now, not in the middle of the next one.
        probe = self._wait(self._send("pass"), self.grace)
        if probe is None:
            raise KernelLost("the kernel stopped answering after this cell")
        return "ok", ""

    def serve(self, deadline):
        """A :class:`Session` through which a test in the grader calls the student's code."""
        return Session(self, deadline)


def _why(reply):
    """The error of a reply to the serving request, as text."""
    result = (reply.get("user_expressions") or {}).get("serve") or reply
    if result.get("status") == "error":
        return f"{result.get('ename')}: {result.get('evalue')}"
    return "it stopped answering"


class Session:
    """One test cell's connection to the kernel: describe names, call functions.

    The kernel runs a serving loop as one cell (its shell is busy meanwhile); each call has
    until the test's deadline. On a timeout the kernel is interrupted: Interrupted if it comes
    back within the grace period, KernelLost if not.
    """

    def __init__(self, kernel, deadline):
        from multiprocessing.connection import Listener

        self.kernel, self.deadline = kernel, deadline
        key = secrets.token_bytes(32)
        self.address = os.path.join(kernel.private, f"s-{secrets.token_hex(4)}")
        self.listener = Listener(self.address, family="AF_UNIX", authkey=key)
        self.listener._listener._socket.settimeout(min(60.0, max(1.0, deadline - time.monotonic())))
        # Through user_expressions, which no input transformer of the student rewrites.
        self.msg_id = kernel.kc.execute(
            "", silent=True, store_history=False, allow_stdin=False,
            user_expressions={"serve": f"{kernel.names['serve']}({self.address!r}, "
                                       f"{key.hex()!r})"})
        try:
            self.conn = self.listener.accept()
        except OSError:
            self.close()
            reply = self.kernel._wait(self.msg_id, self.kernel.grace)
            if reply is None:
                raise KernelLost("the kernel did not answer the grader") from None
            raise KernelLost(f"the kernel refused the grader's calls ({_why(reply)})") from None
        self.finished = False

    def _exchange(self, request):
        try:
            return self._exchange_once(request)
        except (Interrupted, KernelLost):
            self.finished = True  # the serving cell has ended (or the kernel is gone)
            raise

    def _exchange_once(self, request):
        if self.finished:
            raise KernelLost("the grader's calls were cut off")
        self.conn.send_bytes(json.dumps(request).encode())
        while not self.conn.poll(min(0.5, max(0.0, self.deadline - time.monotonic()))):
            if time.monotonic() >= self.deadline:
                self.kernel._interrupt(self.msg_id, self.kernel.timeout)
            if not self.kernel.km.is_alive():
                raise KernelLost("the kernel died")
        try:
            return json.loads(self.conn.recv_bytes(MAX_REPLY))
        except (EOFError, OSError) as error:
            reply = self.kernel._wait(self.msg_id, self.kernel.grace)
            if reply is None:
                raise KernelLost("the kernel died") from None
            raise KernelLost(f"the kernel broke off the grader's calls ({_why(reply)})") from error

    def describe(self, names):
        return self._exchange({"op": "describe", "names": sorted(names)})

    def call(self, name, args, kwargs):
        """The decoded outcome: {"value": v} or {"error": {...}}."""
        out = self._exchange({"op": "call", "name": name, "payload": dumps([list(args), kwargs])})
        if "value" in out:
            from .wire import decode

            out["value"] = decode(out["value"])
        return out

    def close(self):
        """End the serving loop (the kernel's shell is free again)."""
        conn = getattr(self, "conn", None)
        if conn is not None and not getattr(self, "finished", True):
            try:
                conn.send_bytes(b'{"op": "done"}')
            except OSError:
                pass
            conn.close()
            self.conn = None
            self.finished = True
            if self.kernel._wait(self.msg_id, self.kernel.grace) is None:
                raise KernelLost("the kernel did not finish serving the grader's calls")
        elif conn is not None:
            conn.close()
            self.conn = None
        self.listener.close()  # (which removes the socket file)


__all__ = ["Kernel", "Limits", "Session", "KernelLost", "Interrupted"]
