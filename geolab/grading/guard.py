"""The forbidden-names rule enforced at run time, inside the student's kernel.

The grader (:func:`geolab.grading.runner.run_plan`) sends this file's *source* to each kernel
and calls :func:`install` with the exercise's rule before any cell of the submission runs, as
:func:`kernel_cell` writes it. The rule's format is in ``solutions/README.md`` ("The forbidden
names"); :func:`classify` reads one entry of it (the scan uses it too).

What :func:`install` does in the kernel:

* **geolab** -- when geolab is imported (at once if it already is), every covered function is
  replaced, in every geolab module that holds it, by a guard that calls it; every method of a
  covered class, and every covered method, is replaced in its class. A covered geolab name
  covers every function and class defined in its module, except ``answers_may_use``.
* **peer libraries** -- an import hook (``sys.meta_path``) watches the modules of each peer
  path (``scipy.interpolate`` for ``scipy.interpolate.BSpline``); when one is loaded, the path
  is resolved and replaced the same way (a class's methods in place, a function in every
  module of its package that holds it, a method in its class).

A guard is *armed* only while the grader's call of a student function runs, that is while
``kernel_call`` of :mod:`.wire` (the kernel side of a test's call) is on the stack: then a call
that does not come from geolab's own code raises :class:`ForbiddenError` and is written into
that frame's ``_geolab_guard_log`` list (so catching the error does not hide it), which the
grader reads with the call's reply. "From geolab's own code" is decided on the stack: walking
out from the caller, the first frame that is either geolab's (its code object is one of the
functions geolab's modules define) or the student's (code not from the standard library or an
installed package) decides; library frames between (numpy, trimesh calling its own Loop) are
passed over, and a chain with no decisive frame is the student's. Unarmed (the student's own
cells, exploring) a guard just calls the function.

What it does not hold: a method of a compiled class (an extension type, whose attributes
cannot be set) is left as it is, though a compiled *function* of a module (``igl.loop``) is
replaced; and code in the same process can always reach the original functions by
introspection (frames, closures, the import system), which the syntax scan
(:func:`geolab.grading.scan.tampering`) refuses to grade instead.

This module uses only the standard library: it runs in the kernel from its source.
"""

import sys
import types

#: The local variable of the kernel-side call (wire.kernel_call) that collects uses.
LOG = "_geolab_guard_log"
CALL = "kernel_call"
#: Class attributes never replaced (display, comparison, attribute machinery).
_KEEP = frozenset(
    {
        "__repr__",
        "__str__",
        "__format__",
        "__hash__",
        "__eq__",
        "__ne__",
        "__init_subclass__",
        "__subclasshook__",
        "__getattr__",
        "__getattribute__",
        "__setattr__",
        "__delattr__",
        "__dir__",
        "__sizeof__",
        "__reduce__",
        "__reduce_ex__",
        "__getstate__",
        "__setstate__",
        "__del__",
        "__class_getitem__",
        "__new__",
        "__copy__",
        "__deepcopy__",
    }
)


class ForbiddenError(RuntimeError):
    """An answer reached a function that the exercise forbids."""


def classify(entry, geolab_classes=None):
    """One ``answers_must_not_use`` entry as ``("geolab", name)``, ``("method", Class or
    None, name)`` or ``("peer", dotted path)`` (see solutions/README.md).

    A dotted entry whose first part starts with a capital letter (or is in
    ``geolab_classes``) is a geolab ``Class.method``; any other dotted entry that does not
    start with ``geolab.`` is a peer-library path.
    """
    text = str(entry).strip().rstrip("(").strip()
    if text.startswith("geolab."):
        text = text[len("geolab.") :]
        if "." not in text:
            return ("geolab", text)
        head, _, rest = text.partition(".")
        return ("method", head or None, rest.rsplit(".", 1)[-1])
    if text.startswith("."):
        return ("method", None, text[1:])
    if "." not in text:
        return ("geolab", text)
    head, _, rest = text.partition(".")
    if head[:1].isupper() or (geolab_classes is not None and head in geolab_classes):
        return ("method", head, rest.rsplit(".", 1)[-1])
    return ("peer", text)


def spec_of(must_not_use, may_use=()):
    """The JSON-ready rule that :func:`install` takes, from the notebook's metadata lists."""
    spec = {
        "geolab": [],
        "methods": [],
        "peers": [],
        "may": sorted({str(n).strip().rsplit(".", 1)[-1] for n in may_use or []}),
    }
    for entry in must_not_use or []:
        kind = classify(entry)
        if kind[0] == "geolab":
            spec["geolab"].append(kind[1])
        elif kind[0] == "method":
            spec["methods"].append([kind[1], kind[2]])
        else:
            spec["peers"].append(kind[1])
    return spec


def kernel_cell(spec, source=None):
    """The code of the cell that installs the guard in a kernel (run before any other)."""
    import json
    from pathlib import Path

    source = source if source is not None else Path(__file__).read_text(encoding="utf-8")
    return (
        f"def _geolab_guard_setup(source={source!r}, spec={json.dumps(spec)!r}):\n"
        "    import json\n"
        "    space = {'__name__': 'geolab_grading_guard'}\n"
        "    exec(compile(source, '<geolab grading guard>', 'exec'), space)\n"
        "    space['install'](json.loads(spec))\n"
        "_geolab_guard_setup()\n"
        "del _geolab_guard_setup\n"
    )


def _trusted_roots():
    import sysconfig

    roots = set()
    for key in ("stdlib", "platstdlib", "purelib", "platlib"):
        path = sysconfig.get_paths().get(key)
        if path:
            roots.add(path.rstrip("/") + "/")
    try:
        import site

        roots.update(p.rstrip("/") + "/" for p in site.getsitepackages())
    except Exception:
        pass
    return tuple(sorted(roots))


def _codes(obj, out):
    """Add the code objects of a function (and the functions nested in it) to out; a
    decorated function (``functools.lru_cache``) is followed to the function it wraps."""
    for _ in range(10):
        if getattr(obj, "__code__", None) is not None or getattr(obj, "__wrapped__", None) is None:
            break
        obj = obj.__wrapped__
    code = getattr(obj, "__code__", None)
    stack = [code] if isinstance(code, types.CodeType) else []
    while stack:
        c = stack.pop()
        if c in out:
            continue
        out.add(c)
        stack.extend(k for k in c.co_consts if isinstance(k, types.CodeType))


class _Guard:
    def __init__(self, spec):
        self.geolab_names = list(spec.get("geolab", []))
        self.methods = [tuple(m) for m in spec.get("methods", [])]
        self.peers = list(spec.get("peers", []))
        self.may = set(spec.get("may", []))
        self.roots = _trusted_roots()
        self.geolab_code = set()
        self.scanned = set()  # geolab modules whose code is registered
        self.geolab_dir = None
        self.wrapped = set()  # ids of the guards made
        self.done = set()  # peer paths replaced
        self.geolab_done = False
        self.watched = {}
        for path in self.peers:
            parts = path.split(".")
            for i in range(1, len(parts)):
                self.watched.setdefault(".".join(parts[:i]), []).append(path)
        if self.geolab_names or self.methods:
            self.watched.setdefault("geolab", [])

    # -- deciding ----------------------------------------------------------------------------
    def _register_geolab(self):
        for name, module in list(sys.modules.items()):
            if (
                module is None
                or name in self.scanned
                or not (name == "geolab" or name.startswith("geolab."))
            ):
                continue
            self.scanned.add(name)
            if name == "geolab" and getattr(module, "__file__", None):
                self.geolab_dir = module.__file__.rsplit("/", 1)[0] + "/"
            for value in list(vars(module).values()):
                if id(value) in self.wrapped:
                    continue
                if (
                    callable(value)
                    and not isinstance(value, type)
                    and getattr(value, "__module__", None) == name
                ):
                    _codes(value, self.geolab_code)
                elif isinstance(value, type) and value.__module__ == name:
                    for attr in list(vars(value).values()):
                        for f in (
                            attr,
                            getattr(attr, "__func__", None),
                            getattr(attr, "fget", None),
                            getattr(attr, "fset", None),
                        ):
                            if isinstance(f, types.FunctionType) and id(f) not in self.wrapped:
                                _codes(f, self.geolab_code)

    def _is_geolab(self, code):
        if code in self.geolab_code:
            return True
        if self.geolab_dir and code.co_filename.startswith(self.geolab_dir):
            self._register_geolab()  # a geolab module imported since
            return code in self.geolab_code
        return False

    def _is_library(self, code):
        name = code.co_filename
        return name.startswith(self.roots) or name.startswith("<frozen ")

    def check(self, label, frame):
        """Raise ForbiddenError (and log it) if armed and the caller is the student's."""
        # the first frame that is neither a library's nor geolab's decides: any such frame (the
        # student's code, or an alias of the function as the answer itself) is a use
        deciding, outer = True, None
        f = frame
        while f is not None:
            code = f.f_code
            if code.co_name == CALL and LOG in code.co_varnames:
                outer, deciding = f, False
            elif deciding:
                if self._is_geolab(code):
                    return  # geolab's own code uses its helpers
                if not self._is_library(code):
                    deciding = False
            f = f.f_back
        if outer is None:
            return  # not armed: the student's own cells, exploring
        log = outer.f_locals.get(LOG)
        if isinstance(log, list):
            log.append(label)
        raise ForbiddenError(
            f"{label} is forbidden in this exercise's answers (the rule is in the exercise's "
            "text): write that part yourself"
        )

    # -- replacing ---------------------------------------------------------------------------
    def wrap(self, func, label):
        check = self.check
        getframe = sys._getframe

        def guarded(*args, **kwargs):
            check(label, getframe(1))
            return func(*args, **kwargs)

        for attr in ("__name__", "__qualname__", "__doc__", "__module__"):
            try:
                setattr(guarded, attr, getattr(func, attr))
            except (AttributeError, TypeError):
                pass
        self.wrapped.add(id(guarded))
        return guarded

    def wrap_attribute(self, value, label):
        """A guarded version of a class attribute, or None if it is not a callable kind."""
        if id(value) in self.wrapped:
            return None
        if isinstance(value, classmethod):
            return classmethod(self.wrap(value.__func__, label))
        if isinstance(value, staticmethod):
            return staticmethod(self.wrap(value.__func__, label))
        if isinstance(value, property):
            if value.fget is None:
                return None
            return property(self.wrap(value.fget, label), value.fset, value.fdel, value.__doc__)
        if isinstance(value, types.FunctionType) or (
            callable(value)
            and type(value).__name__
            in (
                "method_descriptor",
                "builtin_function_or_method",
                "wrapper_descriptor",
                "cython_function_or_method",
            )
        ):
            return self.wrap(value, label)
        return None

    def wrap_class(self, klass, label):
        for attr, value in list(vars(klass).items()):
            if attr in _KEEP:
                continue
            new = self.wrap_attribute(value, label)
            if new is not None:
                try:
                    setattr(klass, attr, new)
                except (AttributeError, TypeError):
                    pass

    def wrap_method(self, klass, name, label):
        for owner in getattr(klass, "__mro__", (klass,)):
            if name in vars(owner):
                new = self.wrap_attribute(vars(owner)[name], label)
                if new is not None:
                    try:
                        setattr(owner, name, new)
                    except (AttributeError, TypeError):
                        pass
                return

    def replace_everywhere(self, obj, new, prefixes):
        for mname, module in list(sys.modules.items()):
            if module is None or not (
                mname in prefixes or mname.startswith(tuple(p + "." for p in prefixes))
            ):
                continue
            try:
                items = list(vars(module).items())
            except TypeError:
                continue
            for key, value in items:
                if value is obj:
                    try:
                        setattr(module, key, new)
                    except (AttributeError, TypeError):
                        pass

    def patch_geolab(self):
        if self.geolab_done or "geolab" not in sys.modules:
            return
        self.geolab_done = True
        geolab = sys.modules["geolab"]
        self._register_geolab()
        targets = {}
        for name in self.geolab_names:  # the listed names first: they keep their own label
            obj = getattr(geolab, name, None)
            if obj is not None:
                targets.setdefault(id(obj), (obj, f"geolab.{name}"))
        for name in self.geolab_names:
            obj = getattr(geolab, name, None)
            if obj is None:
                continue
            home = getattr(obj, "__module__", None)
            module = sys.modules.get(home) if isinstance(home, str) else None
            if module is None or not home.startswith("geolab"):
                continue
            for attr, value in list(vars(module).items()):
                if attr in self.may or getattr(value, "__module__", None) != home:
                    continue
                if callable(value) and not isinstance(value, types.ModuleType):
                    targets.setdefault(
                        id(value), (value, f"{home}.{attr} (in the module of geolab.{name})")
                    )
        for obj, label in targets.values():
            if isinstance(obj, type):
                self.wrap_class(obj, label)
            elif callable(obj):
                self.replace_everywhere(obj, self.wrap(obj, label), ("geolab",))
        classes = [
            v
            for n, m in list(sys.modules.items())
            if m is not None and (n == "geolab" or n.startswith("geolab."))
            for v in list(vars(m).values())
            if isinstance(v, type) and str(getattr(v, "__module__", "")).startswith("geolab")
        ]
        for owner, name in self.methods:
            if owner is not None:
                klass = getattr(geolab, owner, None)
                if isinstance(klass, type):
                    self.wrap_method(klass, name, f"geolab.{owner}.{name}")
            else:
                for klass in {id(c): c for c in classes}.values():
                    if name in vars(klass):
                        self.wrap_method(
                            klass, name, f"the .{name} method of geolab's {klass.__name__}"
                        )

    def patch_peer(self, path):
        if path in self.done:
            return
        parts = path.split(".")
        for i in range(len(parts) - 1, 0, -1):
            module = sys.modules.get(".".join(parts[:i]))
            if module is None:
                continue
            parent, obj = None, module
            for attr in parts[i:]:
                parent = obj
                if isinstance(obj, types.ModuleType):
                    obj = vars(obj).get(attr)
                else:
                    obj = getattr(obj, attr, None)
                if obj is None:
                    break
            if obj is None:
                return  # not defined (yet): try again when a longer prefix is imported
            self.done.add(path)
            if isinstance(obj, type):
                self.wrap_class(obj, path)
            elif isinstance(parent, type):
                self.wrap_method(parent, parts[-1], path)
            elif callable(obj):
                home = getattr(obj, "__module__", None)
                prefixes = (parts[0],) + ((home,) if isinstance(home, str) else ())
                self.replace_everywhere(obj, self.wrap(obj, path), prefixes)
            return

    def loaded(self, name):
        if name == "geolab":
            self.patch_geolab()
        for path in self.watched.get(name, []):
            self.patch_peer(path)

    def start(self):
        sys.meta_path.insert(0, _Finder(self))
        if self.geolab_names or self.methods:
            try:  # now, so that no later change to the import system can skip geolab
                import geolab  # noqa: F401
            except Exception:
                pass
        self.patch_geolab()
        for path in self.peers:
            self.patch_peer(path)


class _Loader:
    """A module's own loader, which tells the guard when the module has run."""

    def __init__(self, loader, guard):
        self._loader, self._guard = loader, guard

    def create_module(self, spec):
        return self._loader.create_module(spec)

    def exec_module(self, module):
        self._loader.exec_module(module)
        self._guard.loaded(module.__name__)

    def __getattr__(self, name):
        return getattr(self._loader, name)


class _Finder:
    """On sys.meta_path: finds nothing itself, but wraps the loader of a watched module."""

    def __init__(self, guard):
        self._guard = guard

    def find_spec(self, name, path=None, target=None):
        if name not in self._guard.watched:
            return None
        for finder in sys.meta_path:
            if finder is self or not hasattr(finder, "find_spec"):
                continue
            spec = finder.find_spec(name, path, target)
            if spec is not None:
                break
        else:
            return None
        if spec.loader is not None and hasattr(spec.loader, "exec_module"):
            spec.loader = _Loader(spec.loader, self._guard)
        return spec

    def invalidate_caches(self):
        pass


def install(spec):
    """Install the guard of a rule (:func:`spec_of`) in this process; return it."""
    guard = _Guard(spec)
    guard.start()
    return guard
