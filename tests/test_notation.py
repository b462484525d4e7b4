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
notes themselves give two meanings; ``PENDING`` the clashes that only a code cell of a lesson can
remove (a printed label or a figure), each with the cell that holds it; the test fails as soon as
one of them is resolved, so the entry is removed with it.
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

# Clashes that only a code cell can remove: in this change lessons 5, 7, 9 and 10 were edited in
# their markdown only, and these letters are printed by their code cells (cell indices as in the
# notebooks). key -> (the lessons it clashes between, what keeps it there and the proposed fix).
PENDING: dict[str, tuple[set[int], str]] = {
    "S": (
        {5, 6, 7},
        "the surface S(u, v) (the notes') is printed by lesson 5 (cells 6, 8, 15, 22, and the title "
        "of cell 10); the subdivision matrix S by lesson 7 (cells 14-65: 'row i of S', S_loc)",
    ),
    "T": (
        {7, 9},
        "lesson 7 prints the tangent masks as 'T' (cell 46), lesson 9 the stacked targets "
        "('μ² Π^T T', cell 26)",
    ),
    "v_": (
        {5, 7},
        "lesson 7 prints vertex positions v_a + v_b = v_o1 + v_o2 (cell 17), v_i^l - v_i^inf "
        "(cell 43), against lesson 5's knots and samples v_j, v_s; lessons 8-9 write x_i",
    ),
    "\\mu": (
        {9, 10},
        "lesson 9 prints the handles' weight μ (cells 17, 26); lesson 10 prints the taper rate "
        "'mu' ('sigma(z) = 1 + mu z', cells 18, 41, 47)",
    ),
    "n": (
        {2, 10},
        "lesson 10 prints a normal as n ('the wrong rule J n', cell 41); n + 1 counts control "
        "points in lessons 2-6 (and lessons 7-8 write normals ν)",
    ),
    "K": (
        {8, 9},
        "lesson 8's Gaussian curvature K; lesson 9 prints its normal-equation matrix as "
        "'K_rigid' (cell 26)",
    ),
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
    for key, (lessons, where) in PENDING.items():
        assert key in found and set(found[key]) >= lessons, (
            f"the clash of {key!r} ({where}) is resolved: remove it from PENDING"
        )
    for key in NOTES_OWN:
        found.pop(key, None)
    unexpected = {key: found[key] for key in found if key not in PENDING}
    assert not unexpected, "letters with two meanings across the lessons:\n" + "\n".join(
        f"  {key}: " + "; ".join(f"lesson {n}: {m}" for n, m in sorted(v.items()))
        for key, v in sorted(unexpected.items())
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
