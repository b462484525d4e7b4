"""One meaning per letter across the course.

Every lesson opens with a notation table (``| symbol | meaning |``). This test reads the ten tables,
splits each symbol cell into its letters, and checks that a letter means the same thing in every
lesson that lists it.

What counts as one letter (the *key*): the letter itself with its accent (``\\bar u``, ``\\hat z``,
``\\tilde``), and whether it carries a subscript: ``n`` (the count in "n + 1 control points") and
``n_i`` (a valence) are two keys, as in the notes, which write both; ``N_{i,p}`` and ``N_i`` are one
key ``N_``. Superscripts and primes do not change the key (``P^w_i`` is a ``P_``, ``x'`` an ``x``).

What counts as one meaning: ``MEANINGS`` below gives, for every key that appears in more than one
lesson, a regular expression that each lesson's description of it must contain (the same meaning
in the lessons' different words). A key listed by two lessons and missing from ``MEANINGS`` fails,
so a new shared letter has to be stated here once. ``NOTES_OWN`` holds the one letter the lecture
notes themselves give two meanings; ``NOTES_AND_DESIGN`` the one letter the notes and the course
design give two meanings, told apart in every lesson by how it is written: a function with its
arguments, S(u, v), a matrix without, S V (read from the markdown maths, the code spans and the
printed outputs).
"""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
LESSONS = sorted((ROOT / "notebooks").glob("[01][0-9]_*.ipynb"))

# key -> the words every lesson's meaning of it must contain (one concept, several phrasings)
MEANINGS: dict[str, str] = {
    "u": r"parameter",
    "u_": r"knot|sample|parameter",
    "\\bar u": r"knot being inserted",
    "k": r"knot intervals",
    "p": r"degree",
    "n": r"number of control points|control points",
    "n_": r"valence",
    "n_u": r"numbers? of samples",
    "n_v": r"numbers? of samples",
    "k_u": r"knot intervals",
    "k_v": r"knot intervals",
    "m": r"control points",
    "j": r"ind(ex|ices)|neighbour",
    "i": r"ind(ex|ices)",
    "y": r"coordinate|vertex",
    "z": r"coordinate|vertex",
    "t": r"translation",
    "\\tau_": r"tangent",
    "N_": r"basis function|one-ring",
    "P_": r"control point|control polygon|homogeneous|points after",
    "Q_": r"control points after|points after|vertex point|edge point",
    "w_": r"weight",
    "C": r"curve",
    "V": r"vert",
    "F": r"triangle",
    "x": r"vertex|coordinate|position",
    "x_": r"position|vertex",
    "d_": r"differential coordinate",
    "D": r"differential coordinate",
    "X": r"stack|all of them|vertex",
    "M": r"uniform Laplacian|D = M X",
    "L_": r"cotangent Laplacian",
    "\\nu_": r"normal",
    "\\nu": r"normal",
    "\\kappa": r"curvature",
    "\\rho": r"radius",
    "\\theta": r"angle",
    "\\omega_": r"angles? opposite",
    "\\beta_": r"weight",
    "\\lambda_": r"eigenvalue",
    "\\ell": r"level",
    "R": r"rotation",
    "R_": r"rotation",
    "\\varepsilon": r"tolerance",
    "\\varepsilon_": r"distance|error",
    "\\mu": r"handles' weight",
    "S_": r"local subdivision matrix|matrix of step",
    "S_u": r"partial derivative",
    "S_v": r"partial derivative",
    "\\Omega": r"region of influence",
    "A": r"linear map",
    "\\alpha_": r"coefficient",
    "\\hat e_": r"unit vector",
}

# the notes themselves use N for the basis functions N_{i,p} and for the one-ring N_i
NOTES_OWN: dict[str, set[str]] = {"N_": {"basis function", "one-ring"}}

# The one letter the lecture notes and the course design (COURSE.md) give two meanings, kept apart
# by how it is written. The notes write the surface S(u, v) (lesson 5); the design fixes S for the
# subdivision operator, so that code reads as the notes' formulas (`V1 = S @ V`; `loop_matrix`
# returns S; lessons 6 and 7). A function is always written with its arguments, S(u, v), S(u_r, v_s)
# (its partial derivatives are S_u, S_v and ∂S/∂u, other keys); a matrix is never a function of
# parameters: S V, S @ V (S(V + 1 t^T) is a product with a bracketed factor, not a list of arguments).
# key -> ((the word of its meaning as a function, the lessons), (as a matrix, the lessons))
NOTES_AND_DESIGN: dict[str, tuple[tuple[str, set[int]], tuple[str, set[int]]]] = {
    "S": (("surface", {5}), ("matrix", {6, 7})),
}

ACCENTS = ("bar", "hat", "tilde", "check", "dot", "vec")
GREEK = (
    "alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa lambda mu nu xi "
    "pi rho varrho sigma tau upsilon phi varphi chi psi omega Gamma Delta Theta Lambda Xi Pi Sigma "
    "Phi Psi Omega ell"
).split()


def notation_rows(path: Path) -> list[tuple[str, str]]:
    """The (symbol, meaning) rows of the notation table of a lesson notebook."""
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "markdown" and re.search(r"(?im)^#+\s*notation", cell.source):
            rows = []
            for line in cell.source.splitlines():
                parts = [p.strip() for p in line.strip().strip("|").split("|")]
                if len(parts) >= 2 and line.lstrip().startswith("|"):
                    if parts[0] in ("symbol", "---") or set(parts[0]) <= set("-: "):
                        continue
                    rows.append((parts[0], parts[1]))
            return rows
    raise AssertionError(f"{path.name} has no notation table")


def _skip_group(text: str, at: int) -> int:
    """Index just past the sub/superscript that starts at text[at] (a {...} group or one token)."""
    if at < len(text) and text[at] == "{":
        depth = 0
        for k in range(at, len(text)):
            depth += {"{": 1, "}": -1}.get(text[k], 0)
            if depth == 0:
                return k + 1
        return len(text)
    if at < len(text) and text[at] == "\\":
        m = re.match(r"\\[A-Za-z]+", text[at:])
        return at + (len(m.group(0)) if m else 1)
    return at + 1


def letters(symbol: str) -> set[str]:
    """The keys of the letters a symbol cell defines (see the module docstring)."""
    maths = re.findall(r"\$([^$]+)\$|`([^`]+)`", symbol)
    found: set[str] = set()
    for tex, code in maths:
        tex = tex or code
        if tex.lstrip().startswith("["):  # an interval such as [u_p, u_{k-p}]: a use, not a letter
            continue
        tex = re.sub(r"\\(mathrm|operatorname|text)\{[^}]*\}", " ", tex)
        tex = re.sub(r"[#]\w+", " ", tex)  # #V, #E, #F: counts written with their own sign
        k = 0
        while k < len(tex):
            accent = ""
            m = re.match(r"\\(" + "|".join(ACCENTS) + r")(?![A-Za-z])\s*(\{)?", tex[k:])
            if m:
                accent = "\\" + m.group(1) + " "
                k += len(m.group(0))
            m = re.match(r"\\([A-Za-z]+)|([A-Za-z])", tex[k:])
            if not m:
                k += 1
                continue
            word = m.group(1)
            k += len(m.group(0))
            if word is not None and word not in GREEK:  # \\sum, \\dots, \\times...: no letter
                continue
            base = ("\\" + word) if word else m.group(2)
            if accent and k < len(tex) and tex[k] == "}":
                k += 1
            subscript = ""
            while k < len(tex) and tex[k] in "_^'":
                mark = tex[k]
                end = k + 1 if mark == "'" else _skip_group(tex, k + 1)
                if mark == "_":
                    # a direction (n_u, k_v, S_u) is part of the name; an index is not
                    label = tex[k + 1 : end].strip("{}")
                    subscript = "_" + label if label in ("u", "v") else "_"
                k = end
            found.add(accent + base + subscript)
            if k < len(tex) and tex[k] == "(":  # the argument of a function, N_{i,p}(u): a use
                depth = 0
                for end in range(k, len(tex)):
                    depth += {"(": 1, ")": -1}.get(tex[end], 0)
                    if depth == 0:
                        break
                k = end + 1
    return found


def course_table(paths: list[Path]) -> dict[str, dict[int, str]]:
    """key -> {lesson number: the meanings that lesson gives it, joined}."""
    table: dict[str, dict[int, str]] = {}
    for path in paths:
        lesson = int(path.name[:2])
        for symbol, meaning in notation_rows(path):
            for key in letters(symbol):
                previous = table.setdefault(key, {}).get(lesson)
                table[key][lesson] = meaning if previous is None else previous + " / " + meaning
    return table


def clashes(paths: list[Path]) -> dict[str, dict[int, str]]:
    """The keys whose meanings disagree between lessons (or with MEANINGS), with those meanings."""
    out = {}
    for key, by_lesson in course_table(paths).items():
        if key in MEANINGS:
            pattern = re.compile(MEANINGS[key], re.IGNORECASE)
            if all(pattern.search(m) for m in by_lesson.values()):
                continue
        elif len(by_lesson) < 2:
            continue
        out[key] = by_lesson
    return out


def test_every_lesson_has_a_notation_table() -> None:
    assert len(LESSONS) == 10
    for path in LESSONS:
        assert len(notation_rows(path)) >= 5, path.name


def test_letters_are_read_as_the_course_writes_them() -> None:
    assert letters(r"$u_i$, $k$") == {"u_", "k"}
    assert letters(r"$\bar x_i$, $x_i$") == {r"\bar x_", "x_"}
    assert letters(r"$P^w_i$") == {"P_"}
    assert letters(r"$n + 1$") == {"n"}
    assert letters(r"$[u_p, u_{k-p}]$") == set()
    assert letters(r"`V`, `Q`, `F`") == {"V", "Q", "F"}
    assert letters(r"$\mathrm{vol}(V, F)$") == {"V", "F"}
    assert letters(r"$S_{\mathrm{loc}}$, $\lambda_k$") == {"S_", r"\lambda_"}
    assert letters(r"$\hat{z}$, $\nu_i^\infty$") == {r"\hat z", r"\nu_"}


def test_one_meaning_per_letter() -> None:
    found = clashes(LESSONS)
    for key in (*NOTES_OWN, *NOTES_AND_DESIGN):
        found.pop(key, None)
    assert not found, "letters with two meanings across the lessons:\n" + "\n".join(
        f"  {key}: " + "; ".join(f"lesson {n}: {m}" for n, m in sorted(v.items()))
        for key, v in sorted(found.items())
    )


@pytest.mark.parametrize("key", sorted(NOTES_OWN))
def test_the_notes_own_double_meanings_are_only_those(key: str) -> None:
    by_lesson = course_table(LESSONS)[key]
    for meaning in by_lesson.values():
        assert any(word in meaning for word in NOTES_OWN[key]), (key, meaning)


def exercise_titles() -> dict[str, int]:
    """file stem -> the number in the exercise's title ("# Exercise 7: ...")."""
    titles = {}
    for path in sorted((ROOT / "solutions").glob("lesson*/*.ipynb")):
        first = nbformat.read(path, as_version=4).cells[0].source
        match = re.match(r"#\s*Exercise (\d+):", first)
        assert match, f"{path.name} does not open with '# Exercise N: ...'"
        titles[path.stem] = int(match.group(1))
    return titles


def test_lessons_name_the_exercises_by_their_titles() -> None:
    titles = exercise_titles()
    assert sorted(titles.values()) == list(range(1, len(titles) + 1))
    for path in LESSONS:
        for index, cell in enumerate(nbformat.read(path, as_version=4).cells):
            if cell.cell_type != "markdown":
                continue
            text = re.sub(r"`[^`]*`|\([^)]*\.ipynb\)", "", cell.source)  # file names aside
            old = re.findall(r"\b[Ee]xercises?\s+0\d[ab]?\b|\b0\d[ab]\b", text)
            assert not old, f"{path.name}, cell {index}: {old}: say 'Exercise N', as its title does"
            for number in re.findall(r"\bExercises? (\d+)", text):
                assert int(number) in titles.values(), (
                    f"{path.name}, cell {index}: Exercise {number}"
                )
            for stem in re.findall(r"exercises/lesson\d\d/(\w+)\.ipynb", cell.source):
                assert f"Exercise {titles[stem]}" in cell.source, (
                    f"{path.name}, cell {index} links {stem} without its title, Exercise {titles[stem]}"
                )


def written(path: Path) -> list[tuple[str, str]]:
    """(where, text) for the markdown maths, the code spans and the printed outputs of a lesson."""
    out = []
    for index, cell in enumerate(nbformat.read(path, as_version=4).cells):
        if cell.cell_type == "markdown":
            for match in re.finditer(r"\$\$?[^$]+\$\$?|`[^`]+`", cell.source):
                out.append((f"{path.name}, cell {index}", match.group(0)))
        for output in cell.get("outputs", []):
            text = output.get("text", "") or output.get("data", {}).get("text/plain", "")
            out.append((f"{path.name}, cell {index} (output)", "".join(text)))
    return out


def uses(key: str, text: str) -> list[str]:
    """The standalone uses of a capital letter in text, each as the few characters that follow it
    (S_u, S_loc, ``S_grid`` and ∂S/∂u are not uses of S)."""
    text = text.replace("\\partial " + key, " ")
    pattern = r"(?<![A-Za-z\\_])" + key + r"(?![A-Za-z_0-9])(?=(.{0,30}))"
    return [match.group(1) for match in re.finditer(pattern, text, re.DOTALL)]


def with_arguments(after: str) -> bool:
    """Whether a letter followed by ``after`` is a function of parameters: S(u, v), S(u_r, v_s),
    S(3.5, 3.25), S(u): an argument list with a comma, or a parameter u or v. A matrix times a
    bracketed factor, S (V A^T) or S(V + 1 t^T), is a product, not a list of arguments."""
    return re.match(r"\(\s*(?:[uv](?![A-Za-z])|[^()]*,)", after) is not None


def test_letters_are_found_as_the_lessons_write_them() -> None:
    found = uses("S", r"$S(u, v)$, $S_u \times S_v$, $\partial S / \partial u$, $S(u_r, v_s)$")
    assert [with_arguments(a) for a in found] == [True, True]
    found = uses("S", "`S @ V`, row i of S: and `S_grid.reshape`, NURBS(, $S(V + \\mathbf 1 t)$")
    assert [with_arguments(a) for a in found] == [False, False, False]
    found = uses("S", "`S.reshape(-1, 3)`, S(3.5, 3.25)")
    assert [with_arguments(a) for a in found] == [False, True]


@pytest.mark.parametrize("key", sorted(NOTES_AND_DESIGN))
def test_the_notes_and_design_double_meaning_is_kept_apart(key: str) -> None:
    (function, function_lessons), (matrix, matrix_lessons) = NOTES_AND_DESIGN[key]
    by_lesson = course_table(LESSONS)[key]
    assert set(by_lesson) == function_lessons | matrix_lessons, (key, sorted(by_lesson))
    for lesson, meaning in by_lesson.items():
        word = function if lesson in function_lessons else matrix
        assert word in meaning, (key, lesson, meaning)
    for path in LESSONS:
        lesson = int(path.name[:2])
        for where, text in written(path) if lesson in function_lessons | matrix_lessons else []:
            after = uses(key, text)
            if lesson in function_lessons:
                assert all(with_arguments(a) for a in after), (
                    f"{where}: the {function} {key} written without its arguments: {text[:120]!r}"
                )
            else:
                assert not any(with_arguments(a) for a in after), (
                    f"{where}: the {matrix} {key} written with arguments, as lesson "
                    f"{min(function_lessons)}'s {function}: {text[:120]!r}"
                )
