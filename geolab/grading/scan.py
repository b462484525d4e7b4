"""The forbidden-names rule, checked on the syntax tree of the student's cells.

Each exercise lists, in its notebook metadata ``geolab.answers_must_not_use``, what its answers
must not use, and in ``geolab.answers_may_use`` what the text allows from the same modules (the
format is in ``solutions/README.md``): geolab names, which cover their whole module
(``"basis_function"`` covers ``geolab.splines.basis.basis_matrix``), geolab methods
(``".segment"``, ``"NurbsSurface.tessellate"``) and peer-library paths
(``"scipy.interpolate.BSpline"``, ``"igl.loop"``). :func:`forbidden_uses` finds, in the source
of the student's cells, every use of such a name: an attribute of geolab or of one of its
submodules under any alias (``import geolab as g; g.insert_knot``,
``g = importlib.import_module("geolab")``, ``sys.modules["geolab"]``), a ``from geolab import``
(also ``*`` and ``as``), ``getattr``/``vars``/``__dict__`` with the name as a literal, a
``getattr`` of geolab with a computed name, for a method the attribute on any object, and a
peer path through its imports (``from scipy.interpolate import BSpline``,
``import igl as i; i.loop``). Cells are read as IPython runs them (magics transformed, and the
code given to ``%time``, ``%timeit``, ``%prun``, ``%%time`` read too).

:func:`question_uses` is what the grader applies: it follows, from the names a test cell calls,
the definitions those names have in the student's cells and the names those read, and scans
those definitions only; a statement that binds nothing (a scratch ``print``) is never followed.
The run-time guard (:mod:`.guard`) catches what a syntax tree cannot see (names built at run
time, ``eval``, ``exec``).
"""

from __future__ import annotations

import ast
import builtins
import functools
import threading
from dataclasses import dataclass, field

from .guard import classify

__all__ = [
    "Rule",
    "parse_rule",
    "forbidden_uses",
    "defined_names",
    "loaded_names",
    "free_names",
    "question_cells",
    "question_uses",
    "star_imports_geolab",
    "ipython_source",
    "tampering",
]


@dataclass
class Rule:
    """What an exercise forbids: geolab names (functions, classes; the listed ones and the
    rest of their modules), methods, and peer-library paths."""

    names: set = field(default_factory=set)
    methods: set = field(default_factory=set)
    peers: set = field(default_factory=set)
    labels: dict = field(default_factory=dict)  # name -> how the reason names it

    def __bool__(self):
        return bool(self.names or self.methods or self.peers)


def _module_names(name, may):
    """The other functions and classes of the geolab module defining `name` (minus `may`)."""
    try:
        import sys

        import geolab  # the grader's own geolab

        obj = getattr(geolab, name, None)
        home = getattr(obj, "__module__", None)
        module = sys.modules.get(home) if isinstance(home, str) else None
    except Exception:
        return {}
    if module is None or not home.startswith("geolab"):
        return {}
    import types

    return {
        attr: f"{home}.{attr} (in the module of geolab.{name})"
        for attr, value in vars(module).items()
        if callable(value)
        and not isinstance(value, types.ModuleType)
        and attr not in may
        and getattr(value, "__module__", None) == home
    }


def parse_rule(entries, may_use=()):
    """A :class:`Rule` from the metadata lists (see solutions/README.md).

    ``geolab.x`` and ``x`` are geolab's ``x``, and the rest of its module except ``may_use``;
    ``.m`` or ``Class.m`` (with or without a trailing ``(``) is the method ``m``; any other
    dotted entry is a peer-library path.
    """
    rule = Rule()
    may = {str(n).strip().rsplit(".", 1)[-1] for n in may_use or []}
    for entry in entries or []:
        kind = classify(entry)
        if kind[0] == "geolab" and kind[1]:
            rule.names.add(kind[1])
            rule.labels[kind[1]] = f"geolab.{kind[1]}"
            for attr, label in _module_names(kind[1], may).items():
                rule.names.add(attr)
                rule.labels.setdefault(attr, label)
        elif kind[0] == "method":
            rule.methods.add(kind[2])
        elif kind[0] == "peer":
            rule.peers.add(kind[1])
    return rule


def _is_geolab_module_name(text):
    return isinstance(text, str) and (text == "geolab" or text.startswith("geolab."))


def _const_str(node):
    return node.value if isinstance(node, ast.Constant) and isinstance(node.value, str) else None


def _aliases(trees):
    """Names bound to geolab or one of its submodules, anywhere in the student's cells."""
    aliases = {"geolab"}  # the set-up cell's `import geolab`
    changed = True
    while changed:
        changed = False
        for tree in trees:
            for node in ast.walk(tree):
                new = set()
                if isinstance(node, ast.Import):
                    for a in node.names:
                        if _is_geolab_module_name(a.name):
                            new.add(a.asname or a.name.split(".")[0])
                elif (
                    isinstance(node, ast.ImportFrom)
                    and node.module
                    and (_is_geolab_module_name(node.module))
                ):
                    for a in node.names:  # from geolab import knot_insertion (a submodule)
                        if a.name != "*" and _module_like(a.name):
                            new.add(a.asname or a.name)
                elif isinstance(node, (ast.Assign, ast.AnnAssign, ast.NamedExpr)):
                    value = node.value
                    if value is not None and _is_geolab_expr(value, aliases):
                        targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                        for t in targets:
                            new |= {n.id for n in ast.walk(t) if isinstance(n, ast.Name)}
                if new - aliases:
                    aliases |= new
                    changed = True
    return aliases


@functools.cache
def _submodules():
    import pkgutil

    import geolab  # the grader's own geolab: which submodules exist

    names, paths = set(), list(geolab.__path__)
    while paths:  # every level (geolab.splines.basis), without importing anything
        for module in pkgutil.iter_modules([paths.pop()]):
            names.add(module.name)
            if module.ispkg:
                paths.append(f"{module.module_finder.path}/{module.name}")
    return frozenset(names)


def _module_like(name):
    """A name that is one of geolab's submodules, at any level (``splines``, ``basis``)."""
    return name in _submodules()


def _is_geolab_expr(node, aliases):
    """An expression that evaluates to geolab or a submodule of it."""
    if isinstance(node, ast.Name):
        return node.id in aliases
    if isinstance(node, ast.Attribute):
        return _is_geolab_expr(node.value, aliases) and _module_like(node.attr)
    if isinstance(node, ast.Call):
        func = node.func
        fname = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
        if fname in ("import_module", "__import__") and node.args:
            return _is_geolab_module_name(_const_str(node.args[0]))
    if isinstance(node, ast.Subscript):  # sys.modules["geolab"]
        return _is_geolab_module_name(_const_str(node.slice))
    return False


def _describe(name, rule):
    if name in rule.names:
        return rule.labels.get(name, f"geolab.{name}")
    return f".{name}"


def _module_aliases(trees):
    """Names bound to a dotted path by imports: ``{name: "scipy.interpolate"}``."""
    out = {}
    for tree in trees:
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for a in node.names:
                    if a.asname:
                        out[a.asname] = a.name
                    else:
                        head = a.name.split(".")[0]
                        out[head] = head
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                for a in node.names:
                    if a.name != "*":
                        out[a.asname or a.name] = f"{node.module}.{a.name}"
            elif isinstance(node, ast.Assign) and isinstance(node.value, ast.Call):
                func = node.value.func
                fname = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
                path = _const_str(node.value.args[0]) if node.value.args else None
                if fname in ("import_module", "__import__") and path:
                    for target in node.targets:
                        if isinstance(target, ast.Name):
                            out[target.id] = path
    return out


def _dotted(node, modules):
    """The dotted path an expression names through the imports (``si.BSpline``), or None."""
    if isinstance(node, ast.Name):
        return modules.get(node.id)
    if isinstance(node, ast.Attribute):
        base = _dotted(node.value, modules)
        return f"{base}.{node.attr}" if base else None
    return None


def _peer_hit(path, rule):
    if not path:
        return None
    for peer in rule.peers:
        if path == peer or path.startswith(peer + "."):
            return peer
    return None


def _peer_uses(tree, rule, modules):
    found = set()
    for node in ast.walk(tree):
        hit = None
        if isinstance(node, ast.ImportFrom) and node.module and not node.level:
            for a in node.names:
                hit = (
                    hit
                    or _peer_hit(f"{node.module}.{a.name}", rule)
                    or _peer_hit(node.module, rule)
                )
        elif isinstance(node, ast.Attribute):
            hit = _peer_hit(_dotted(node, modules), rule)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load):
            hit = _peer_hit(modules.get(node.id), rule)
        elif (
            isinstance(node, ast.Call)
            and getattr(node.func, "id", None) == "getattr"
            and (len(node.args) >= 2)
        ):
            base, literal = _dotted(node.args[0], modules), _const_str(node.args[1])
            if base and literal:
                hit = _peer_hit(f"{base}.{literal}", rule)
        if hit:
            found.add(hit)
    return found


def forbidden_uses(sources, rule, all_sources=None):
    """For each source (the code of one cell), the sorted list of forbidden names it uses.

    ``all_sources`` (default: ``sources``) are every student cell, where aliases of geolab are
    looked for. A cell that does not parse is skipped (it cannot run either).
    """
    trees = [_parse(s) for s in sources]
    alias_trees = [t for t in (_parse(s) for s in (all_sources or sources)) if t is not None]
    aliases = _aliases(alias_trees)
    own, star = set(), False
    for t in alias_trees:
        own |= defined_names(t, star_geolab=False)
        star = star or any(
            isinstance(n, ast.ImportFrom)
            and _is_geolab_module_name(n.module)
            and any(a.name == "*" for a in n.names)
            for n in ast.walk(t)
        )
    modules = _module_aliases(alias_trees)
    out = []
    for tree in trees:
        found = set()
        if tree is not None and rule:
            found = _uses(tree, rule, aliases, own, star) | _peer_uses(tree, rule, modules)
        out.append(sorted(found))
    return out


def _uses(tree, rule, aliases, own, star):
    found = set()
    banned = rule.names | rule.methods
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and _is_geolab_module_name(node.module):
            for a in node.names:
                if a.name in banned:
                    found.add(_describe(a.name, rule))
        elif isinstance(node, ast.Attribute):
            if node.attr in rule.methods:
                found.add(_describe(node.attr, rule))
            elif node.attr in rule.names and _is_geolab_expr(node.value, aliases):
                found.add(_describe(node.attr, rule))
        elif isinstance(node, ast.Call):
            fname = getattr(node.func, "id", None)
            if fname == "getattr" and len(node.args) >= 2:
                literal = _const_str(node.args[1])
                if literal in banned:
                    found.add(_describe(literal, rule))
                elif literal is None and _is_geolab_expr(node.args[0], aliases):
                    found.add("getattr(geolab, <computed name>)")
            elif fname == "vars" and node.args and _is_geolab_expr(node.args[0], aliases):
                found.add("vars(geolab)")
        elif isinstance(node, ast.Subscript):
            literal = _const_str(node.slice)
            if literal in banned:
                found.add(_describe(literal, rule))
        if (
            isinstance(node, ast.Attribute)
            and node.attr == "__dict__"
            and (_is_geolab_expr(node.value, aliases))
        ):
            found.add("geolab.__dict__")
    if star:
        for node in ast.walk(tree):
            if isinstance(node, ast.Name) and node.id in rule.names and node.id not in own:
                found.add(_describe(node.id, rule))
    return found


#: ``geolab-grade --jobs N`` scans submissions in N threads at once. CPython 3.11 (before 3.11.8)
#: keeps the recursion depth of its C-to-Python AST conversion in shared state, so two
#: ``ast.parse`` calls at the same moment can fail with "SystemError: AST constructor recursion
#: depth mismatch" (CPython issue 106905). One lock makes the parses take turns.
_PARSE_LOCK = threading.Lock()


#: Line and cell magics that run the Python code given to them.
CODE_MAGICS = frozenset({"time", "timeit", "prun", "capture", "debug"})


@functools.lru_cache(maxsize=1)
def _transformer():
    try:
        from IPython.core.inputtransformer2 import TransformerManager
    except ImportError:  # no IPython: plain Python only
        return None
    return TransformerManager()


def ipython_source(source):
    """The Python code IPython runs for a cell (magics and ``!`` lines transformed)."""
    manager = _transformer()
    if manager is None:
        return source
    try:
        with _PARSE_LOCK:
            return manager.transform_cell(source)
    except Exception:
        return source


def _magic_code(tree):
    """The statements given as code to %time, %timeit, %%time... in a transformed cell."""
    extra = []
    for node in ast.walk(tree):
        if not (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr in ("run_line_magic", "run_cell_magic")
            and node.args
        ):
            continue
        if _const_str(node.args[0]) not in CODE_MAGICS:
            continue
        for arg in node.args[1:]:
            code = _const_str(arg)
            if code:
                sub = _parse(code, ipython=True)
                if sub is not None:
                    extra.extend(sub.body)
    return extra


def _parse(source, ipython=True):
    text = ipython_source(source) if ipython else source
    try:
        with _PARSE_LOCK:
            tree = ast.parse(text)
    except (SyntaxError, ValueError):
        if text == source:
            return None
        try:
            with _PARSE_LOCK:
                tree = ast.parse(source)
        except (SyntaxError, ValueError):
            return None
    extra = _magic_code(tree)
    if extra:
        tree.body.extend(extra)
    return tree


def defined_names(tree, star_geolab=True, rule=None):
    """Names a cell binds at its top level (functions, classes, assignments, imports).

    With ``star_geolab`` and a ``rule``, ``from geolab import *`` binds the rule's names.
    """
    names = set()
    if tree is None:
        return names
    for node in tree.body:
        for sub in (
            ast.walk(node)
            if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef))
            else [node]
        ):
            if isinstance(sub, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names.add(sub.name)
            elif isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Store):
                names.add(sub.id)
            elif isinstance(sub, (ast.Import, ast.ImportFrom)):
                for a in sub.names:
                    if a.name == "*":
                        if (
                            star_geolab
                            and rule is not None
                            and isinstance(sub, ast.ImportFrom)
                            and _is_geolab_module_name(sub.module)
                        ):
                            names |= rule.names
                    else:
                        names.add(a.asname or a.name.split(".")[0])
    return names


def loaded_names(tree):
    """Every name a cell reads, anywhere (function bodies included)."""
    if tree is None:
        return set()
    return {n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load)}


def free_names(source):
    """Names a test cell reads without binding them and that are not built-ins: the student's."""
    tree = _parse(source)
    if tree is None:
        return set()
    bound = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and isinstance(node.ctx, (ast.Store, ast.Del)):
            bound.add(node.id)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            bound.add(node.name)
            args = node.args if not isinstance(node, ast.ClassDef) else None
            if args is not None:
                for a in args.posonlyargs + args.args + args.kwonlyargs:
                    bound.add(a.arg)
                for a in (args.vararg, args.kwarg):
                    if a is not None:
                        bound.add(a.arg)
        elif isinstance(node, ast.Lambda):
            for a in node.args.posonlyargs + node.args.args + node.args.kwonlyargs:
                bound.add(a.arg)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            for a in node.names:
                bound.add(a.asname or a.name.split(".")[0])
        elif isinstance(node, ast.ExceptHandler) and node.name:
            bound.add(node.name)
        elif isinstance(node, ast.arg):
            bound.add(node.arg)
    return loaded_names(tree) - bound - set(dir(builtins))


def question_cells(test_source, cells, rule=None):
    """The student cells a test depends on, and where each name it needs was defined.

    ``cells`` are the sources of the student's cells in the order they run (all before the
    test). The test's free names lead to the last cell defining each; the names those cells
    read lead further, until nothing new is found. Returns ``(indices, {name: index})``.
    """
    trees = [_parse(c) for c in cells]
    defs = [defined_names(t, rule=rule) for t in trees]
    reads = [loaded_names(t) for t in trees]
    wanted, seen, out, where = set(free_names(test_source)), set(), set(), {}
    while wanted:
        name = wanted.pop()
        seen.add(name)
        for index in range(len(cells) - 1, -1, -1):
            if name in defs[index]:
                where[name] = index
                if index not in out:
                    out.add(index)
                    wanted |= reads[index] - seen
                break
    return sorted(out), where


def _statement_free(node):
    """The global names a top-level statement reads (what it needs from other cells)."""
    tree = ast.Module(body=[node], type_ignores=[])
    bound = set()
    for sub in ast.walk(tree):
        if isinstance(sub, ast.Name) and isinstance(sub.ctx, (ast.Store, ast.Del)):
            bound.add(sub.id)
        elif isinstance(sub, ast.arg):
            bound.add(sub.arg)
        elif isinstance(sub, (ast.Import, ast.ImportFrom)):
            bound |= {a.asname or a.name.split(".")[0] for a in sub.names if a.name != "*"}
        elif isinstance(sub, ast.ExceptHandler) and sub.name:
            bound.add(sub.name)
    if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
        bound.discard(node.name)  # a recursive function reads itself
    return loaded_names(tree) - bound - set(dir(builtins))


def question_uses(test_source, cells, rule):
    """The forbidden names that the definitions a test depends on use, sorted.

    ``cells`` are the sources of the student's cells in the order they run (all before the
    test). Each name the test reads leads to the last top-level statement that binds it (a
    ``def``, ``class``, assignment, import, or a compound statement holding one); the names
    that statement reads lead further. Only those statements are scanned: a statement that
    binds nothing, or a definition nothing needs, costs nothing.
    """
    if not rule:
        return []
    trees = [_parse(c) for c in cells]
    alias_trees = [t for t in trees if t is not None]
    aliases = _aliases(alias_trees)
    modules = _module_aliases(alias_trees)
    own = set()
    for t in alias_trees:
        own |= defined_names(t, star_geolab=False)
    statements = []  # (names bound, node), in the order they run
    for tree in alias_trees:
        for node in tree.body:
            one = ast.Module(body=[node], type_ignores=[])
            statements.append((defined_names(one, rule=rule), node))
    wanted, seen, used, found = set(free_names(test_source)), set(), set(), set()
    while wanted:
        name = wanted.pop()
        seen.add(name)
        for index in range(len(statements) - 1, -1, -1):
            bound, node = statements[index]
            if name not in bound:
                continue
            if (
                isinstance(node, ast.ImportFrom)
                and _is_geolab_module_name(node.module)
                and any(a.name == "*" for a in node.names)
                and name in rule.names
            ):
                found.add(_describe(name, rule))
            if index not in used:
                used.add(index)
                one = ast.Module(body=[node], type_ignores=[])
                star = any(
                    isinstance(n, ast.ImportFrom)
                    and _is_geolab_module_name(n.module)
                    and any(a.name == "*" for a in n.names)
                    for _, s in statements[:index]
                    for n in ast.walk(s)
                )
                found |= _uses(one, rule, aliases, own, star) | _peer_uses(one, rule, modules)
                wanted |= _statement_free(node) - seen
            break
    return sorted(found)


#: What only a submission that works around the run-time guard needs: the import system's
#: finders, the interpreter's frames, closures and object graph, tracing hooks.
TAMPERING = frozenset(
    {
        "meta_path",
        "path_hooks",
        "path_importer_cache",
        "_getframe",
        "f_back",
        "f_locals",
        "__closure__",
        "cell_contents",
        "get_referents",
        "get_referrers",
        "get_objects",
        "_current_frames",
    }
)


def tampering(sources):
    """The names in any of the student's cells by which code reaches into the grader's guard
    (``sys.meta_path``, frames, closures, the garbage collector's object graph), sorted."""
    found = set()
    for tree in (_parse(s) for s in sources):
        if tree is None:
            continue
        for node in ast.walk(tree):
            name = (
                node.attr
                if isinstance(node, ast.Attribute)
                else (node.id if isinstance(node, ast.Name) else _const_str(node))
            )
            if name in TAMPERING or (isinstance(name, str) and "_geolab_guard" in name):
                found.add(name)
    return sorted(found)


def star_imports_geolab(source):
    """True if the cell runs ``from geolab import *`` (or from a submodule)."""
    tree = _parse(source)
    return tree is not None and any(
        isinstance(n, ast.ImportFrom)
        and _is_geolab_module_name(n.module)
        and any(a.name == "*" for a in n.names)
        for n in ast.walk(tree)
    )
