"""The student's side of grading: one sandboxed kernel per submission.

A :class:`Kernel` is one IPython kernel process in a sandbox of its own (:mod:`.sandbox`: on
Linux, bubblewrap with no network, a read-only view of Python and geolab without the course
repository, an allow-listed environment, empty home and /tmp, a cgroup and a user id of its
own; elsewhere, the ``resource`` limits and an empty working folder). It runs the student's
cells (:meth:`Kernel.run`) and serves the calls of a test cell that runs in the grader
(:meth:`Kernel.serve`): the kernel connects back to a Unix socket of the grader and answers
each call with plain data (see :mod:`.wire`).

What comes back from the kernel is untrusted, so it is capped *before* it is read:

* Jupyter messages travel over ZeroMQ sockets made with ``ZMQ_MAXMSGSIZE`` (:data:`MAX_MESSAGE`)
  and a small receive queue: a larger message is dropped by ZeroMQ, which closes that
  connection (seen at once through a socket monitor: the kernel is treated as lost). The
  kernel's output channel (IOPub) is never connected: prints and floods go nowhere;
* a reply on the grader's own socket announces its length first; one over
  :data:`MAX_REPLY` is refused unread, and a reply that stalls is cut at the deadline;
* the texts kept from a reply (exception names and messages, reprs) are cut to
  :data:`MAX_TEXT` characters.

A cell or call that runs past the timeout is interrupted, as Jupyter's stop button does, and
keeps what it had defined; only a kernel that does not come back within the grace period is
restarted (by :func:`geolab.grading.runner.run_plan`, which replays the cells before).

Kernels are started ahead of need by a :class:`Pool` (``with kernel_pool(...)``, used by
:func:`geolab.grading.grade.grade_paths`): each is a fresh process in a fresh sandbox, used
for one submission (or one restart) and then killed with everything it started; the pool
only hides the start-up time (Python, ipykernel, numpy and geolab imported) behind the
grading of the previous submissions.
"""

from __future__ import annotations

import hmac
import json
import os
import queue
import secrets
import socket
import struct
import threading
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from . import sandbox as _sandbox
from .exercises import HEADLESS
from .wire import dumps

#: Where the kernel-side code comes from (its source is sent to the kernel, never imported).
WIRE_SOURCE = (Path(__file__).with_name("wire.py")).read_text(encoding="utf-8")

#: Largest reply of one call that the grader reads, in bytes (refused unread above).
MAX_REPLY = 32 * 1024 * 1024
#: Largest Jupyter message the grader's ZeroMQ sockets accept, in bytes.
MAX_MESSAGE = 4 * 1024 * 1024
#: Longest text (exception name, message, repr) kept from a reply, in characters.
MAX_TEXT = 500

#: Modules imported in a pooled kernel before the student's cells (as the set-up cells do).
WARM_IMPORTS = "import numpy, geolab"


class KernelLost(Exception):
    """The kernel died, or did not come back from an interrupt: it must be restarted."""


class Interrupted(Exception):
    """A cell or call ran past the timeout and was interrupted; the kernel is still alive."""


def cap(text, limit=MAX_TEXT):
    """Text from the kernel, cut to ``limit`` characters."""
    text = text if isinstance(text, str) else str(text)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _tmp_root():
    # AF_UNIX paths are short on macOS (104 bytes): prefer /tmp to a long $TMPDIR.
    return "/tmp" if os.path.isdir("/tmp") and os.access("/tmp", os.W_OK) else None


class Limits:
    """Resource limits of one kernel (0 = no limit): CPU seconds, memory and file size in MB,
    processes. With a cgroup, memory and processes cover the kernel and all its children."""

    def __init__(self, cpu=0.0, memory=4096.0, files=64.0, processes=64):
        self.cpu, self.memory, self.files, self.processes = cpu, memory, files, processes

    def argv(self):
        return [
            "--cpu",
            str(self.cpu),
            "--memory",
            str(self.memory),
            "--files",
            str(self.files),
            "--processes",
            str(self.processes),
        ]

    def key(self):
        return (float(self.memory), float(self.files), int(self.processes))


_ZMQ: dict[str, Any] = {}


def _context():
    """The ZeroMQ context of every grading socket: capped message size, short queues."""
    if "context" not in _ZMQ:
        import zmq

        context = zmq.Context()
        context.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE)
        context.setsockopt(zmq.RCVHWM, 16)
        context.setsockopt(zmq.LINGER, 0)
        _ZMQ["context"] = context
    return _ZMQ["context"]


def sandboxed():
    """True if kernels run in bubblewrap here (else :func:`sandbox_problems` says why not)."""
    return _sandbox.probe(HEADLESS) is None


def sandbox_problems():
    """What the sandbox does not guarantee on this machine, as sentences."""
    reason = _sandbox.probe(HEADLESS)
    out = [f"{reason}."] if reason else []
    return out + _sandbox.problems(
        reason is None, _sandbox.cgroup_kind() is not None and reason is None
    )


def _manager_class():
    from jupyter_client import KernelManager

    class SandboxedKernelManager(KernelManager):
        """A kernel manager whose kernel command starts in a :class:`~.sandbox.Box`."""

        def format_kernel_cmd(self, extra_arguments=None):
            cmd = super().format_kernel_cmd(extra_arguments)
            self.geolab_box.give(self.connection_file)
            return self.geolab_box.command(cmd)

    return SandboxedKernelManager


class _Instance:
    """One started kernel process in its box: the manager, the client, the socket monitor."""

    def __init__(self, limits, use_bwrap):
        self.box = _sandbox.Box(limits, use_bwrap, HEADLESS)
        self.km = self.kc = self.monitor = None
        self.connected = False
        self.names = {"serve": "_geolab_serve_" + secrets.token_hex(6)}

    def start(self, preamble):

        box = self.box
        km = _manager_class()(
            kernel_name="python3",
            context=_context(),
            transport="ipc",
            ip=os.path.join(box.ipc, "k"),
        )
        km.geolab_box = box
        km.connection_file = os.path.join(box.ipc, "kernel.json")
        if box.bwrap:
            # Interrupt through the control channel: a signal to the process group would
            # stop bwrap itself (and, with it, the kernel).
            km.kernel_spec.interrupt_mode = "message"
        self.km = km
        km.start_kernel(
            cwd=box.root if box.bwrap else box.cwd,
            env=box.env(),
            stdout=subprocess_devnull(),
            stderr=subprocess_devnull(),
        )
        self.kc = km.client(context=_context())
        self._connect(preamble, control=False)

    def _connect(self, preamble, control):
        """Open the client's channels to the started kernel (the shell, and the control
        channel if ``control``), watch the shell connection, wait until the kernel answers
        and run ``preamble`` in it."""
        import zmq

        self.kc.start_channels(shell=True, iopub=False, stdin=False, hb=False, control=control)
        self.monitor = self.kc.shell_channel.socket.get_monitor_socket(
            zmq.EVENT_CONNECTED | zmq.EVENT_DISCONNECTED
        )
        self._wait_ready(60)
        reply = self.request(preamble, 60)
        if reply is None or reply.get("status") != "ok":
            raise KernelLost(
                "the grader could not prepare the kernel: "
                f"{cap((reply or {}).get('evalue', 'no reply'))}"
            )

    def _wait_ready(self, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            msg_id = self.kc.kernel_info()
            try:
                while True:
                    msg = self.kc.get_shell_msg(timeout=1.0)
                    if msg.get("parent_header", {}).get("msg_id") == msg_id:
                        return
            except queue.Empty:
                if not self.is_alive():
                    raise KernelLost("the kernel did not start (is --memory too low?)") from None
        raise KernelLost(f"the kernel did not start within {seconds:g} s")

    def cut_off(self):
        """True if ZeroMQ closed the kernel's shell connection after it was made (a message
        over the cap, or the kernel gone)."""
        if self.monitor is None:
            return False
        import zmq
        from zmq.utils.monitor import parse_monitor_message

        try:
            while self.monitor.poll(0):
                event = parse_monitor_message(self.monitor.recv_multipart(zmq.NOBLOCK))
                if event["event"] == zmq.EVENT_CONNECTED:
                    self.connected = True
                elif event["event"] == zmq.EVENT_DISCONNECTED and self.connected:
                    return True
        except (zmq.ZMQError, KeyError, ValueError):
            return False
        return False

    def wait(self, msg_id, seconds):
        """The shell reply to msg_id, or None after `seconds`; KernelLost if it died."""
        deadline = time.monotonic() + seconds
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return None
            try:
                msg = self.kc.get_shell_msg(timeout=min(remaining, 0.2))
            except queue.Empty:
                if self.cut_off():
                    # The connection was closed: the kernel ended, or ZeroMQ refused a
                    # message over the cap (then the kernel lives on, and is killed).
                    end = time.monotonic() + 1.0
                    while self.is_alive() and time.monotonic() < end:
                        time.sleep(0.05)
                    if not self.is_alive():
                        raise KernelLost("the kernel died") from None
                    raise KernelLost(
                        f"the kernel sent a message over the grader's cap of "
                        f"{MAX_MESSAGE // 2**20} MB (refused unread)"
                    ) from None
                if not self.is_alive():
                    raise KernelLost("the kernel died") from None
                continue
            if msg.get("parent_header", {}).get("msg_id") == msg_id:
                return msg["content"]

    def is_alive(self):
        return self.km is not None and self.km.is_alive()

    def interrupt(self):
        self.km.interrupt_kernel()

    def send(self, code, **extra):
        return self.kc.execute(
            code, silent=False, store_history=False, allow_stdin=False, stop_on_error=False, **extra
        )

    def request(self, code, timeout):
        return self.wait(self.send(code), timeout)

    def close(self):
        """Stop the kernel; return only when every process it started is gone."""
        kc, monitor, self.kc, self.monitor = self.kc, self.monitor, None, None
        try:
            _stop_channels(kc, monitor)
        finally:
            try:
                self._stop_kernel()
            finally:
                if not self.box.close():
                    raise RuntimeError("a process of a grading kernel could not be killed")

    def _stop_kernel(self):
        """End the kernel's process (its channels are closed already), once."""
        km, self.km = self.km, None
        if km is not None and km.has_kernel:
            km.shutdown_kernel(now=True)
            try:
                km.cleanup_resources()
            except Exception:
                pass


class _Zygote:
    """The grader's fork server (:func:`.sandbox.zygote`), started once per process."""

    def __init__(self):
        import subprocess

        view = _sandbox.geolab_view()
        self.proc = subprocess.Popen(
            [sys_executable(), "-s", os.path.join(view, "launcher", "sandbox.py"), "--zygote"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            env=_sandbox.sandbox_env(HEADLESS),
            cwd="/",
            text=True,
            start_new_session=True,
        )
        self.lock = threading.Lock()

    def spawn(self, request, timeout=60):
        import select

        with self.lock:
            if self.proc.poll() is not None:
                raise KernelLost("the grader's fork server has stopped")
            self.proc.stdin.write(json.dumps(request) + "\n")
            self.proc.stdin.flush()
            if not select.select([self.proc.stdout], [], [], timeout)[0]:
                raise KernelLost("the grader's fork server did not answer")
            answer = json.loads(self.proc.stdout.readline() or "{}")
        if "pid" not in answer:
            raise KernelLost(f"the kernel could not be forked: {answer.get('error', '?')}")
        return int(answer["pid"])

    def close(self):
        try:
            self.proc.stdin.close()
        except OSError:
            pass
        try:
            self.proc.wait(timeout=5)
        except Exception:
            self.proc.kill()
            self.proc.wait()


_ZYGOTE: dict[str, _Zygote] = {}
_ZYGOTE_LOCK = threading.Lock()


def _zygote():
    with _ZYGOTE_LOCK:
        zygote = _ZYGOTE.get("z")
        if zygote is None or zygote.proc.poll() is not None:
            import atexit

            zygote = _ZYGOTE["z"] = _Zygote()
            atexit.register(zygote.close)
        return zygote


def forking():
    """True if kernels are forked from the warm fork server here (bwrap, as root)."""
    return (
        sandboxed()
        and os.geteuid() == 0
        and _sandbox.cgroup_kind() is not None
        and (os.environ.get("GEOLAB_GRADE_NO_FORK") != "1")
    )


def sys_executable():
    import sys

    return sys.executable


class _ForkedInstance(_Instance):
    """A kernel forked from the warm fork server into a fresh sandbox.

    The sandbox is a ``bwrap`` whose only process (besides bwrap's own) waits; once its
    mounts are made, the fork server's child joins its namespaces and cgroup, and the kernel
    is forked inside, under its own uid. Killing that ``bwrap`` ends the sandbox and
    everything in it (its pid namespace); :meth:`.sandbox.Box.close` checks that nothing is
    left.
    """

    def __init__(self, limits):
        super().__init__(limits, True)
        self.proc = None
        self.pid = None

    def start(self, preamble):
        import select
        import subprocess

        from jupyter_client import BlockingKernelClient
        from jupyter_client.connect import write_connection_file

        box = self.box
        connection_file = os.path.join(box.ipc, "kernel.json")
        write_connection_file(
            connection_file,
            ip=os.path.join(box.ipc, "k"),
            transport="ipc",
            key=secrets.token_hex(16).encode(),
            kernel_name="python3",
        )
        box.give(connection_file)
        r, w = os.pipe()
        try:
            cmd = box.command(["/bin/sh", "-c", "echo ready && exec sleep 2147483647"])
            at = cmd.index(box.bwrap) + 1
            cmd[at:at] = ["--info-fd", str(w)]
            self.proc = subprocess.Popen(
                cmd,
                env=box.env(),
                stdin=subprocess.DEVNULL,
                stdout=subprocess.PIPE,
                stderr=subprocess.DEVNULL,
                pass_fds=[w],
                cwd=box.root,
                start_new_session=True,
            )
            os.close(w)
            w = None
            info, deadline = b"", time.monotonic() + 60
            while b"}" not in info and time.monotonic() < deadline:
                if not select.select([r], [], [], 1.0)[0]:
                    if self.proc.poll() is not None:
                        break
                    continue
                chunk = os.read(r, 4096)
                if not chunk:
                    break
                info += chunk
            ns = json.loads(info.decode() or "{}").get("child-pid")
            if (
                not ns
                or not select.select([self.proc.stdout], [], [], 60)[0]
                or (self.proc.stdout.readline() != b"ready\n")
            ):
                raise KernelLost("the sandbox did not start")
        finally:
            os.close(r)
            if w is not None:
                os.close(w)
        self.pid = _zygote().spawn(
            {
                "ns": ns,
                "uid": box.uid,
                "cgroup": box.cgroup.procs_files if box.cgroup is not None else [],
                "limits": [
                    box.limits.cpu,
                    box.limits.memory,
                    box.limits.files,
                    box.limits.processes,
                ],
                "env": _sandbox.sandbox_env(HEADLESS),
                "connection_file": connection_file,
            }
        )
        self.kc = BlockingKernelClient(connection_file=connection_file, context=_context())
        self.kc.load_connection_file()
        self._connect(preamble, control=True)

    def is_alive(self):
        if self.pid is None or self.proc is None or self.proc.poll() is not None:
            return False
        try:
            with open(f"/proc/{self.pid}/status", encoding="ascii", errors="replace") as fh:
                fields = dict(line.split(":", 1) for line in fh if ":" in line)
        except OSError:
            return False
        return not fields.get("State", "").strip().startswith(("Z", "X")) and fields.get(
            "Uid", ""
        ).split()[:1] == [str(self.box.uid)]

    def interrupt(self):
        msg = self.kc.session.msg("interrupt_request", content={})
        self.kc.control_channel.send(msg)

    def _stop_kernel(self):
        proc, self.proc = self.proc, None
        if proc is not None:
            proc.kill()  # bwrap: its pid namespace, and the kernel in it, end
            proc.wait()


def _stop_channels(kc, monitor):
    """Close a kernel client's channels and the monitor of its shell socket (either may be
    None: a kernel that never started)."""
    if monitor is not None:
        try:
            kc.shell_channel.socket.disable_monitor()
        except Exception:
            pass
        monitor.close(linger=0)
    if kc is not None:
        kc.stop_channels()


def _new_instance(limits):
    """A kernel not yet started: forked from the warm server where possible."""
    if forking():
        return _ForkedInstance(limits)
    return _Instance(limits, sandboxed())


def subprocess_devnull():
    import subprocess

    return subprocess.DEVNULL


def _preamble(names, warm):
    """Kernel-side code: the call server, exit() switched off, and the warm imports."""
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
        import socket, struct
        conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        conn.connect(address)
        def send(data):
            conn.sendall(struct.pack(">Q", len(data)) + data)
        def recv():
            data = b""
            while len(data) < 8:
                chunk = conn.recv(8 - len(data))
                if not chunk:
                    raise EOFError
                data += chunk
            (size,) = struct.unpack(">Q", data)
            parts, got = [], 0
            while got < size:
                chunk = conn.recv(min(1 << 20, size - got))
                if not chunk:
                    raise EOFError
                parts.append(chunk)
                got += len(chunk)
            return b"".join(parts)
        try:
            send(bytes.fromhex(key))
            while True:
                request = wire["json"].loads(recv())
                if request["op"] == "done":
                    return
                if request["op"] == "describe":
                    send(wire["kernel_describe"](user_ns, request["names"]).encode())
                else:
                    send(wire["kernel_call"](user_ns, request["name"],
                                             request["payload"]).encode())
        finally:
            conn.close()
    return serve
{names["serve"]} = _geolab_setup()
del _geolab_setup
{warm}
"""


class Pool:
    """Kernels started ahead of need, each in a fresh sandbox, each used once."""

    def __init__(self, limits, use_bwrap, size):
        self.limits, self.use_bwrap, self.size = limits, use_bwrap, max(1, int(size))
        self.ready = queue.Queue()
        self.wanted = threading.Semaphore(self.size)
        self.closing = threading.Event()
        self.live = set()
        self.lock = threading.Lock()
        self.threads = [threading.Thread(target=self._fill, daemon=True) for _ in range(self.size)]
        for thread in self.threads:
            thread.start()

    def _fill(self):
        while True:
            self.wanted.acquire()
            if self.closing.is_set():
                return
            instance = _new_instance(self.limits)
            with self.lock:
                self.live.add(instance)
            try:
                instance.start(_preamble(instance.names, WARM_IMPORTS))
            except Exception as error:  # handed out as it is: take() raises for it
                self._drop(instance)
                self.ready.put(error)
                continue
            self.ready.put(instance)

    def _drop(self, instance):
        with self.lock:
            self.live.discard(instance)
        instance.close()

    def take(self, timeout=120):
        """A started kernel (the pool starts another in its place)."""
        try:
            item = self.ready.get(timeout=timeout)
        except queue.Empty:
            raise KernelLost(f"no kernel could be started within {timeout:g} s") from None
        self.wanted.release()
        if isinstance(item, Exception):
            raise KernelLost(f"the kernel did not start: {item}")
        with self.lock:
            self.live.discard(item)
        return item

    def close(self):
        """Stop the starters and kill every kernel not handed out."""
        self.closing.set()
        for _ in self.threads:
            self.wanted.release()
        for thread in self.threads:
            thread.join(timeout=180)
        with self.lock:
            left, self.live = list(self.live), set()
        for instance in left:
            instance.close()


_POOLS: dict[Any, Pool] = {}


@contextmanager
def kernel_pool(limits, size):
    """Within the block, :class:`Kernel` objects with these limits take pooled kernels."""
    pool = Pool(limits, sandboxed(), size)
    key = limits.key()
    _POOLS[key] = pool
    try:
        yield pool
    finally:
        _POOLS.pop(key, None)
        pool.close()


class Kernel:
    """One kernel process for one submission, in a sandbox of its own (see the module)."""

    def __init__(self, timeout, grace=5.0, limits=None):
        self.timeout, self.grace = float(timeout), float(grace)
        self.limits = limits or Limits()
        self.instance = None
        self.restarts = 0

    @property
    def names(self):
        return self.instance.names

    @property
    def private(self):
        return self.instance.box.ipc

    @property
    def kc(self):
        return self.instance.kc

    @property
    def km(self):
        return self.instance.km

    # -- life cycle --------------------------------------------------------------------------
    def start(self):
        pool = _POOLS.get(self.limits.key())
        if pool is not None:
            self.instance = pool.take()
            return
        instance = _new_instance(self.limits)
        self.instance = instance
        try:
            instance.start(_preamble(instance.names, ""))
        except Exception:
            self.stop()
            raise

    def stop(self):
        instance, self.instance = self.instance, None
        if instance is not None:
            instance.close()

    def close(self):
        self.stop()

    def restart(self):
        self.stop()
        self.restarts += 1
        self.start()

    # -- messages ----------------------------------------------------------------------------
    def _wait(self, msg_id, seconds):
        return self.instance.wait(msg_id, seconds)

    def _send(self, code):
        return self.instance.send(code)

    def _request(self, code, timeout):
        """Run code; the reply's content. Interrupted / KernelLost past the timeout."""
        msg_id = self._send(code)
        reply = self._wait(msg_id, timeout)
        if reply is None:
            self._interrupt(msg_id, timeout)
        return reply

    def _interrupt(self, msg_id, timeout):
        try:
            self.instance.interrupt()
        except Exception as error:
            raise KernelLost(
                f"timed out after {timeout:g} s and could not be interrupted ({cap(error, 200)})"
            ) from None
        if self._wait(msg_id, self.grace) is None:
            raise KernelLost(
                f"timed out after {timeout:g} s and ignored the interrupt for {self.grace:g} s"
            )
        raise Interrupted(f"timed out after {timeout:g} s and was interrupted")

    def run(self, code):
        """Run a student or set-up cell: ("ok", "") or ("error", "Name: message").

        Raises Interrupted (the kernel survived a timeout) or KernelLost.
        """
        reply = self._request(code, self.timeout)
        if reply.get("status") == "error":
            ename = cap(reply.get("ename", "Error"), 100)
            evalue = cap(reply.get("evalue", ""))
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
    back within the grace period, KernelLost if not. The connection is a Unix socket in the
    kernel's own folder; the kernel proves who it is with a key sent to it, and every reply
    announces its length, which is checked against :data:`MAX_REPLY` before it is read.
    """

    def __init__(self, kernel, deadline):
        self.kernel, self.deadline = kernel, deadline
        self.conn = None
        self.finished = True
        key = secrets.token_bytes(32)
        self.address = os.path.join(kernel.private, f"s-{secrets.token_hex(4)}")
        self.listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.listener.bind(self.address)
        os.chmod(self.address, 0o777)  # for the kernel's own user id (the folder is its own)
        self.listener.listen(1)
        self.listener.settimeout(min(60.0, max(1.0, deadline - time.monotonic())))
        # Through user_expressions, which no input transformer of the student rewrites.
        self.msg_id = kernel.kc.execute(
            "",
            silent=True,
            store_history=False,
            allow_stdin=False,
            user_expressions={"serve": f"{kernel.names['serve']}({self.address!r}, {key.hex()!r})"},
        )
        try:
            self.conn, _ = self.listener.accept()
            self.conn.settimeout(max(1.0, deadline - time.monotonic()))
            if not hmac.compare_digest(self._recv(64), key):
                raise OSError("wrong key")
        except OSError:
            self.close()
            reply = self.kernel._wait(self.msg_id, self.kernel.grace)
            if reply is None:
                raise KernelLost("the kernel did not answer the grader") from None
            raise KernelLost(f"the kernel refused the grader's calls ({_why(reply)})") from None
        self.finished = False

    # -- framing -----------------------------------------------------------------------------
    def _send(self, data):
        self.conn.sendall(struct.pack(">Q", len(data)) + data)

    def _read(self, size):
        parts, got = [], 0
        while got < size:
            chunk = self.conn.recv(min(1 << 20, size - got))
            if not chunk:
                raise EOFError("the kernel closed the connection")
            parts.append(chunk)
            got += len(chunk)
        return b"".join(parts)

    def _recv(self, limit):
        (size,) = struct.unpack(">Q", self._read(8))
        if size > limit:
            raise ReplyTooLarge(
                f"the kernel sent a reply of {size / 2**20:.0f} MB, over the "
                f"grader's cap of {limit / 2**20:.0f} MB (refused unread)"
            )
        return self._read(size)

    def _exchange(self, request):
        try:
            return self._exchange_once(request)
        except (Interrupted, KernelLost):
            self.finished = True  # the serving cell has ended (or the kernel is gone)
            raise

    def _exchange_once(self, request):
        if self.finished:
            raise KernelLost("the grader's calls were cut off")
        import select

        self._send(json.dumps(request).encode())
        while True:
            wait = min(0.2, max(0.0, self.deadline - time.monotonic()))
            if select.select([self.conn], [], [], wait)[0]:
                break
            if time.monotonic() >= self.deadline:
                self.kernel._interrupt(self.msg_id, self.kernel.timeout)
            if not self.kernel.instance.is_alive():
                raise KernelLost("the kernel died")
        try:
            # The reply has started: the rest must come by the deadline (plus the grace).
            self.conn.settimeout(max(0.5, self.deadline - time.monotonic()) + self.kernel.grace)
            return json.loads(self._recv(MAX_REPLY))
        except ReplyTooLarge as error:
            raise KernelLost(str(error)) from None
        except TimeoutError:
            raise KernelLost("the kernel's reply stalled past the deadline") from None
        except (EOFError, OSError, ValueError) as error:
            reply = self.kernel._wait(self.msg_id, self.kernel.grace)
            if reply is None:
                raise KernelLost("the kernel died") from None
            raise KernelLost(f"the kernel broke off the grader's calls ({_why(reply)})") from error

    def describe(self, names):
        out = self._exchange({"op": "describe", "names": sorted(names)})
        if not isinstance(out, dict):
            raise KernelLost("the kernel's reply is not wire data")
        return out

    def call(self, name, args, kwargs):
        """The decoded outcome: {"value": v} or {"error": {...}} (texts capped)."""
        out = self._exchange({"op": "call", "name": name, "payload": dumps([list(args), kwargs])})
        if not isinstance(out, dict) or not ("value" in out or "error" in out):
            raise KernelLost("the kernel's reply is not wire data")
        if "value" in out:
            from .wire import decode

            try:
                out["value"] = _capped(decode(out["value"]))
            except (ValueError, TypeError, KeyError, IndexError, RecursionError) as error:
                raise KernelLost(
                    f"the kernel's reply is not wire data ({cap(error, 100)})"
                ) from None
        else:
            error = out["error"] if isinstance(out["error"], dict) else {}
            out["error"] = {
                "type": cap(error.get("type") or "Exception", 100),
                "bases": [
                    cap(b, 100) for b in (error.get("bases") or [])[:20] if isinstance(b, str)
                ],
                "message": cap(error.get("message") or ""),
                "origin": cap(error["origin"], 200)
                if isinstance(error.get("origin"), str)
                else None,
            }
        return out

    def close(self):
        """End the serving loop (the kernel's shell is free again)."""
        conn = self.conn
        if conn is not None and not self.finished:
            try:
                self._send(b'{"op": "done"}')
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
        self.listener.close()
        try:
            os.unlink(self.address)
        except OSError:
            pass


class ReplyTooLarge(OSError):
    """A reply announced a size over the cap (it is not read)."""


def _capped(value):
    """A decoded value with the texts of its opaque parts cut to :data:`MAX_TEXT`."""
    from .wire import Opaque

    if isinstance(value, Opaque):
        value.type_name, value.text = cap(value.type_name, 100), cap(value.text, 200)
    elif isinstance(value, (list, tuple)):
        for item in value:
            _capped(item)
    elif isinstance(value, dict):
        for item in value.values():
            _capped(item)
    return value


__all__ = [
    "Kernel",
    "Limits",
    "Session",
    "KernelLost",
    "Interrupted",
    "Pool",
    "kernel_pool",
    "sandboxed",
    "sandbox_problems",
    "cap",
    "MAX_REPLY",
    "MAX_MESSAGE",
    "MAX_TEXT",
]
