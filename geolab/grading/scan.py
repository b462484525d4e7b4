"""The forbidden-names rule, checked on the syntax tree of the student's cells.

Each exercise lists, in its notebook metadata ``geolab.answers_must_not_use``, the geolab names
its answers must not use (``"insert_knot"``, ``"geolab.grid_quads"``, a method as
``".segment("`` or ``"NurbsSurface.tessellate"``). :func:`forbidden_uses` finds, in the source
of the student's cells, every use of such a name through geolab: an attribute of geolab or of
one of its submodules under any alias (``import geolab as g; g.insert_knot``,
``g = importlib.import_module("geolab")``, ``sys.modules["geolab"]``), a ``from geolab import``
(also ``*`` and ``as``), ``getattr``/``vars``/``__dict__`` with the name as a literal, a
``getattr`` of geolab with a computed name, and, for a method, the attribute on any object.
:func:`question_cells` tells which cells a test cell depends on (the names it calls, and what
those use in turn), so that a question gets 0 only for what its own answer uses.
"""

from __future__ import annotations

import ast
import builtins
import functools
import threading
from dataclasses import dataclass, field

__all__ = ["Rule", "parse_rule", "forbidden_uses", "defined_names", "loaded_names",
           "free_names", "question_cells", "star_imports_geolab"]


@dataclass
class Rule:
    """The names of geolab (functions, classes) and the methods an exercise forbids."""

    names: set = field(default_factory=set)
    methods: set = field(default_factory=set)

    def __bool__(self):
        return bool(self.names or self.methods)


def parse_rule(entries):
    """A :class:`Rule` from the metadata list: ``geolab.x`` and ``x`` are geolab's ``x``;
    ``.m`` or ``Class.m`` (with or without a trailing ``(``) is the method ``m``."""
    rule = Rule()
    for entry in entries or []:
        text = str(entry).strip().rstrip("(").strip()
        if text.startswith("geolab."):
            text = text[len("geolab."):]
        if "." in text:
            rule.methods.add(text.rsplit(".", 1)[1])
        elif text:
            rule.names.add(text)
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
                elif isinstance(node, ast.ImportFrom) and node.module and (
                        _is_geolab_module_name(node.module)):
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


@functools.lru_cache(maxsize=None)
def _submodules():
    import pkgutil

    import geolab  # the grader's own geolab: which submodules exist

    return frozenset(m.name for m in pkgutil.iter_modules(geolab.__path__))


def _module_like(name):
    """A name that is one of geolab's submodules (``knot_insertion``, ``plot``, ...)."""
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
    return f"geolab.{name}" if name in rule.names else f".{name}"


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
            isinstance(n, ast.ImportFrom) and _is_geolab_module_name(n.module)
            and any(a.name == "*" for a in n.names) for n in ast.walk(t))
    out = []
    for tree in trees:
        found = set()
        if tree is not None and rule:
            found = _uses(tree, rule, aliases, own, star)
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
        if isinstance(node, ast.Attribute) and node.attr == "__dict__" and (
                _is_geolab_expr(node.value, aliases)):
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


def _parse(source):
    try:
        with _PARSE_LOCK:
            return ast.parse(source)
    except (SyntaxError, ValueError):
        return None


def defined_names(tree, star_geolab=True, rule=None):
    """Names a cell binds at its top level (functions, classes, assignments, imports).

    With ``star_geolab`` and a ``rule``, ``from geolab import *`` binds the rule's names.
    """
    names = set()
    if tree is None:
        return names
    for node in tree.body:
        for sub in ast.walk(node) if not isinstance(
                node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) else [node]:
            if isinstance(sub, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names.add(sub.name)
            elif isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Store):
                names.add(sub.id)
            elif isinstance(sub, (ast.Import, ast.ImportFrom)):
                for a in sub.names:
                    if a.name == "*":
                        if star_geolab and rule is not None and isinstance(
                                sub, ast.ImportFrom) and _is_geolab_module_name(sub.module):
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


def star_imports_geolab(source):
    """True if the cell runs ``from geolab import *`` (or from a submodule)."""
    tree = _parse(source)
    return tree is not None and any(
        isinstance(n, ast.ImportFrom) and _is_geolab_module_name(n.module)
        and any(a.name == "*" for a in n.names) for n in ast.walk(tree))
