"""Run one submission: its cells in a sandboxed kernel, its tests in the grader's process.

:func:`run_plan` takes the cells that :mod:`geolab.grading.grade` assembled. Set-up, answer
and added cells run in the student's kernel (:class:`~.kernel.Kernel`). Each test cell runs
here, in the grader, on trusted numpy and geolab: its free names (the student's functions)
are :class:`Proxy` objects that send each call to the kernel as plain data and rebuild the
result or the exception (see :mod:`.wire`). A patched numpy or geolab in the kernel therefore
decides nothing, and an object with a rigged ``==`` never leaves it.

A cell or call past the timeout is interrupted; the kernel keeps what it had defined. If it
does not come back within the grace period, it is restarted and the cells that had run are
replayed (a cell that breaks the kernel again on replay is left out).

With a ``guard`` (the rule of :func:`geolab.grading.guard.spec_of`), the run-time guard is
installed in the kernel before any cell runs, and again after each restart: a test whose calls
reached a forbidden function while the student's answer ran fails, whatever the values.

What a test reports never shows the hidden tests' inputs or values: a failure in the hidden
part of a test cell (after ``### BEGIN HIDDEN TESTS``) is reported by its exception name
only, and a call made from there is described without its arguments or result. The full
text stays in :attr:`Outcome.detail`, where the hints are matched.
"""

from __future__ import annotations

import builtins
import importlib
import io
import time
import traceback
from dataclasses import dataclass

from .guard import kernel_cell
from .kernel import Interrupted, Kernel, KernelLost
from .markers import HIDDEN_BEGIN, HIDDEN_END, regions
from .scan import free_names
from .wire import decode

#: Longest reason text kept per question.
MAX_REASON = 400


def short(text, limit=MAX_REASON):
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


#: Packages whose modules a test may take from the set-up cell (``np``): the grader imports
#: its own copy; any other module name the kernel reports is left undefined.
TRUSTED_PACKAGES = frozenset(
    {
        "numpy",
        "math",
        "cmath",
        "geolab",
        "scipy",
        "fractions",
        "re",
        "itertools",
        "functools",
        "collections",
        "statistics",
        "sympy",
    }
)


def _trusted_module(name):
    return (
        isinstance(name, str)
        and name.split(".")[0] in TRUSTED_PACKAGES
        and ("geolab.grading" not in name)
    )


class GradingTimeout(BaseException):
    """Raised inside a test when its call timed out (not an Exception: tests cannot catch it)."""


class GradingKernelLost(BaseException):
    """Raised inside a test when the kernel was lost during a call."""


@dataclass
class Outcome:
    """What one test cell gave: passed, the reason, the last call of the student's code.

    ``reason`` and ``last_call`` are what the student may see (nothing of the hidden tests'
    inputs or values); ``detail`` is the full reason, for choosing the hint.
    """

    passed: bool
    reason: str
    last_call: str = ""
    output: str = ""
    detail: str = ""
    forbidden: bool = False  # the run-time guard saw a forbidden function

    def __post_init__(self):
        self.detail = self.detail or self.reason


def hidden_lines(source):
    """The line numbers (1-based) of a test cell that lie in its hidden part."""
    return {number for number, _ in regions(source, HIDDEN_BEGIN, HIDDEN_END)[0]}


def _forbidden_reason(found):
    names = ", ".join(sorted(found))
    return (
        f"your answer used {names} while the test ran it: this exercise asks you to write "
        "that yourself (the rule is in the exercise's text)"
    )


def _brief(value, limit=160):
    try:
        import numpy as np

        if isinstance(value, np.ndarray):
            text = np.array2string(
                value, threshold=12, edgeitems=3, precision=6, max_line_width=10_000
            )
            text = f"array({text}, shape={value.shape})" if value.ndim else text
        else:
            text = repr(value)
    except Exception:
        text = object.__repr__(value)
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _exception(error):
    """The exception to raise in the test for an error of the student's code."""
    cls = None
    for name in error.get("bases") or []:
        candidate = getattr(builtins, name, None)
        if isinstance(candidate, type) and issubclass(candidate, Exception):
            cls = candidate
            break
    message = error.get("message", "")
    try:
        exc = (cls or RuntimeError)(message)
    except Exception:
        exc = RuntimeError(message)
    if cls is None or error.get("type") != cls.__name__:
        exc = _named(exc, error.get("type") or "Exception")
    exc.raised_in = error.get("origin")
    return exc


def _named(exc, name):
    """The same exception, under the student's class name (for the reason column)."""
    base = type(exc)
    try:
        cls = type(name, (base,), {"__module__": "student"})
        new = cls(*exc.args)
    except Exception:
        return exc
    return new


class Proxy:
    """Stands in the test for one of the student's functions: each call goes to the kernel."""

    def __init__(self, name, runner):
        self.__name__ = self._name = name
        self._runner = runner

    def __call__(self, *args, **kwargs):
        return self._runner.call(self._name, args, kwargs)

    def __repr__(self):
        return f"<the student's {self._name}>"


class _Printer:
    def __init__(self):
        self.buffer = io.StringIO()

    def __call__(self, *args, sep=" ", end="\n", file=None, flush=False):
        self.buffer.write(sep.join(str(a) for a in args) + end)


class TestRun:
    """One test cell run in the grader against the student's kernel."""

    def __init__(self, kernel, name, source):
        self.kernel, self.name, self.source = kernel, name, source
        self.session = None
        self.last_call = ""
        self.failure = None  # "interrupted" or "lost", with its text
        self.filename = f"<test {name}>"
        self.hidden = hidden_lines(source)
        self.forbidden = set()

    def _line(self, tb=None):
        """The line of the test cell's own top-level code running now (or, with a traceback,
        where it failed). A helper function of the test (``_refused``, defined in the visible
        part) called from the hidden part counts as the hidden part: the outermost frame of the
        cell decides."""
        line = None
        if tb is not None:
            for frame in traceback.extract_tb(tb):  # outermost first
                if frame.filename == self.filename:
                    return frame.lineno
            return None
        import sys

        frame = sys._getframe(1)
        while frame is not None:
            if frame.f_code.co_filename == self.filename:
                line = frame.f_lineno
            frame = frame.f_back
        return line

    def call(self, name, args, kwargs):
        # a call from the hidden tests is described without its inputs or its result
        hidden = self._line() in self.hidden
        if hidden:
            described = f"{name}(...) on a hidden input"
        else:
            shown = ", ".join(
                [_brief(a, 60) for a in args] + [f"{k}={_brief(v, 60)}" for k, v in kwargs.items()]
            )
            described = f"{name}({shown})"
        out = self._send(name, args, kwargs, described)
        if "error" in out:
            exc = _exception(out["error"])
            message = "" if hidden else f": {_brief(str(exc), 120)}"
            self.last_call = f"{described} raised {type(exc).__name__}{message}"
            raise exc
        result = "a value" if hidden else _brief(out["value"])
        self.last_call = f"{described} returned {result}"
        return out["value"]

    def _send(self, name, args, kwargs, described):
        """One call of the student's function in the kernel; ``described`` names it in the
        reason when it does not return."""
        try:
            out = self.session.call(name, args, kwargs)
        except Interrupted as error:
            self.failure = ("interrupted", str(error))
            self.last_call = f"{described} did not return"
            raise GradingTimeout(str(error)) from None
        except KernelLost as error:
            self.failure = ("lost", str(error))
            self.last_call = f"{described} did not return"
            raise GradingKernelLost(str(error)) from None
        except (TypeError, ValueError) as error:  # an argument that is not plain data
            raise RuntimeError(f"the grader cannot send this argument to {name}: {error}") from None
        self._after(out, args, kwargs)
        return out

    def _after(self, out, args, kwargs):
        """Record forbidden uses; copy arguments the answer changed in place into the test's."""
        self.forbidden.update(str(x) for x in out.get("forbidden") or [])
        for key, data in out.get("changed") or []:
            try:
                target = args[key] if isinstance(key, int) else kwargs[key]
                _copy_into(target, decode(data))
            except (IndexError, KeyError, TypeError, ValueError):
                continue

    def run(self, deadline):
        """Run the test; an :class:`Outcome`. Raises KernelLost if the kernel must restart."""
        printer = _Printer()
        namespace = {"__name__": "__main__", "__builtins__": builtins, "print": printer}
        try:
            code = compile(self.source, self.filename, "exec")
        except SyntaxError as error:
            return Outcome(False, f"the test itself does not compile: {error}")
        try:
            self.session = self.kernel.serve(deadline)
        except Interrupted as error:
            return Outcome(False, str(error))
        try:
            wanted = free_names(self.source)
            described = self.session.describe(wanted) if wanted else {}
            for name, kind in described.items():
                if kind == "callable":
                    namespace[name] = Proxy(name, self)
                elif isinstance(kind, dict) and "value" in kind:
                    namespace[name] = decode(kind["value"])
                elif isinstance(kind, dict) and _trusted_module(kind.get("module")):
                    # A module the set-up cell imported (`np`): the grader's own copy.
                    namespace[name] = importlib.import_module(kind["module"])
            exec(code, namespace)
        except GradingTimeout as error:
            return Outcome(
                False,
                f"{error} (kernel interrupted: what the cells defined is kept)",
                self.last_call,
                printer.buffer.getvalue(),
            )
        except GradingKernelLost:
            raise KernelLost(self.failure[1]) from None
        except Interrupted as error:
            return Outcome(False, str(error), self.last_call, printer.buffer.getvalue())
        except Exception as error:
            return self._failed(error, printer)
        finally:
            try:
                if self.failure is None or self.failure[0] != "lost":
                    self.session.close()
            except KernelLost:
                if self.failure is None:
                    raise
            finally:
                self.session.listener.close()
        if self.forbidden:
            return self._forbidden_outcome(printer)
        return Outcome(True, "passed", self.last_call, printer.buffer.getvalue())

    def _forbidden_outcome(self, printer, detail=""):
        """A failed part: the run-time guard saw a forbidden function, whatever the test did
        (``detail``, if given, is what the test's own failure said)."""
        return Outcome(
            False,
            _forbidden_reason(self.forbidden),
            self.last_call,
            printer.buffer.getvalue(),
            detail=detail,
            forbidden=True,
        )

    def _failed(self, error, printer):
        full = _reason(error)
        if self.forbidden:
            return self._forbidden_outcome(printer, detail=full)
        if self._line(error.__traceback__) in self.hidden:
            shown = (
                f"{type(error).__name__} in the hidden tests (they use other inputs than "
                "the visible ones; their inputs, values and message are not shown)"
            )
            return Outcome(False, shown, self.last_call, printer.buffer.getvalue(), detail=full)
        return Outcome(False, full, self.last_call, printer.buffer.getvalue())


def _copy_into(target, new):
    """Change the test's argument in place as the answer changed the kernel's copy."""
    import numpy as np

    if isinstance(target, np.ndarray) and isinstance(new, np.ndarray):
        if target.flags.writeable and target.shape == new.shape:
            np.copyto(target, new, casting="unsafe")
    elif type(target) is list and isinstance(new, list):
        target[:] = new
    elif type(target) is dict and isinstance(new, dict):
        target.clear()
        target.update(new)


def _reason(error):
    name = type(error).__name__
    text = str(error).strip()
    if isinstance(error, AssertionError) and not text:
        # a bare assert: show its line of the test
        frames = [
            f for f in traceback.extract_tb(error.__traceback__) if f.filename.startswith("<test ")
        ]
        text = frames[-1].line if frames and frames[-1].line else "assertion failed"
    return f"{name}: {text}" if text else name


def run_plan(plan, timeout, grace=5.0, limits=None, guard=None):
    """Run the plan in one kernel; return ``{test grade_id: Outcome}``.

    ``plan`` lists ``(role, cell, name)`` steps (see :mod:`.grade`); a test's
    :class:`Outcome` reason also says, after "before it:", which earlier cells failed, timed
    out or broke the kernel. ``guard``: the rule to enforce at run time
    (:func:`geolab.grading.guard.spec_of`), installed before any cell and after each restart.
    """
    results, done, failures = {}, [], []
    kernel = Kernel(timeout, grace, limits)
    broken = [False]
    guard_cell = (
        kernel_cell(guard)
        if guard and any(guard.get(k) for k in ("geolab", "methods", "peers"))
        else None
    )

    def arm():
        if guard_cell is None:
            return
        status, reason = kernel.run(guard_cell)
        if status != "ok":
            raise RuntimeError(f"the grader could not install its guard: {reason}")

    def restart():
        """A fresh kernel with the cells that had run replayed, so later questions see them."""
        while True:
            kernel.restart()
            arm()
            for i, code in enumerate(done):
                try:
                    _status, _ = kernel.run(code)
                except (Interrupted, KernelLost):
                    del done[i]  # it behaves differently the second time: leave it out
                    break
            else:
                return

    try:
        kernel.start()
        arm()
        for role, cell, name in plan:
            if role == "answer" and cell is None:
                failures.append(f"answer cell {name} missing from the submission")
                continue
            if broken[0]:
                restart()
                broken[0] = False
            if role == "test":
                deadline = time.monotonic() + timeout
                try:
                    outcome = TestRun(kernel, name, cell.source).run(deadline)
                except KernelLost as error:
                    broken[0] = True
                    outcome = Outcome(
                        False, f"{error} (kernel restarted, the cells before replayed)"
                    )
                if not outcome.passed and failures:
                    outcome.reason = f"{outcome.reason}; before it: {'; '.join(failures)}"
                results[name] = outcome  # the full reason: the grader shortens it for the marks
                continue
            label = "answer cell " if role == "answer" else ""
            try:
                status, reason = kernel.run(cell.source)
            except Interrupted as error:
                failures.append(
                    f"{label}{name} {error} (kernel interrupted: what it had defined is kept)"
                )
                continue
            except KernelLost as error:
                failures.append(
                    f"{label}{name}: {error} (kernel restarted, the cells before replayed)"
                )
                broken[0] = True
                continue
            if status == "ok":
                done.append(cell.source)
            else:
                failures.append(f"{label}{name} failed with {reason}")
    finally:
        kernel.close()
    return results
