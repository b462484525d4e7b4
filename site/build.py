"""Build the course website from the committed notebooks, offline (``python3 course.py site``).

    python site/build.py OUT [--links-json JSON]

Run with the Python of the course's virtual environment (the ``site`` extra: Sphinx, myst-nb,
furo), after ``npm ci`` in this folder has put MathJax in ``site/node_modules``. Steps:

1. stage the sources in ``OUT/../site-src``: the README as the home page, the lessons and the
   exercises' student copies as notebooks whose widgets are replaced by their saved pictures,
   each exercise followed by its hints with their lesson references turned into links, and a
   notation page gathered from the lessons' notation tables;
2. copy MathJax's es5 bundle (tex-mml-chtml and its fonts) into the staged ``_static``;
3. run Sphinx's HTML builder into ``OUT``. No notebook is executed.
"""

import argparse
import base64
import copy
import json
import re
import shutil
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


# -- widgets: their saved pictures --------------------------------------------------------
def widget_pictures(state, model_id, seen=None):
    """The PNG (or JPEG) pictures inside a saved widget, depth first, as (format, base64)."""
    seen = set() if seen is None else seen
    if model_id in seen or model_id not in state:
        return []
    seen.add(model_id)
    model = state[model_id]
    found = []
    if model.get("model_name") == "ImageModel":
        fmt = model.get("state", {}).get("format", "png")
        for buffer in model.get("buffers", []):
            if buffer.get("path") == ["value"] and buffer.get("encoding") == "base64":
                found.append((fmt, buffer["data"]))
    for value in model.get("state", {}).values():
        refs = value if isinstance(value, list) else [value]
        for ref in refs:
            if isinstance(ref, str) and ref.startswith("IPY_MODEL_"):
                found += widget_pictures(state, ref[len("IPY_MODEL_") :], seen)
    return found


def replace_widgets(nb):
    """Each widget output becomes its saved picture(s): its own ``image/*`` data if it has some
    (a three.js view's PNG), else the pictures in its saved widget state; the state is dropped."""
    state = nb.get("metadata", {}).pop("widgets", {}).get(WIDGET_STATE, {}).get("state", {})
    replaced = 0
    for number, cell in enumerate(nb["cells"]):
        cell.setdefault("id", f"site-{number}")
        outputs = []
        for out in cell.get("outputs", []):
            view = out.get("data", {}).get(WIDGET_VIEW)
            if view is None:
                outputs.append(out)
                continue
            own = {k: v for k, v in out["data"].items() if k.startswith("image/")}
            if own:  # a view that carries its own picture (View3D and the drag controls)
                text = out["data"].get("text/plain", "")
                outputs.append(
                    {
                        "output_type": "display_data",
                        "metadata": {},
                        "data": {**own, "text/plain": text},
                    }
                )
                replaced += 1
                continue
            pictures = widget_pictures(state, view.get("model_id"))
            for fmt, data in pictures:
                base64.b64decode(data, validate=True)  # a saved picture, or a clear failure
                mime = "image/jpeg" if fmt in ("jpg", "jpeg") else "image/" + fmt
                outputs.append(
                    {
                        "output_type": "display_data",
                        "metadata": {},
                        "data": {mime: data, "text/plain": out["data"]["text/plain"]},
                    }
                )
            if not pictures:
                outputs.append(
                    {
                        "output_type": "display_data",
                        "metadata": {},
                        "data": {"text/plain": out["data"].get("text/plain", "")},
                    }
                )
            replaced += 1
        if "outputs" in cell:
            cell["outputs"] = outputs
    return replaced


# -- hints linked to lesson sections --------------------------------------------------------
HEADING = re.compile(r"^(#{1,6})\s+(.+?)\s*#*\s*$", re.M)
LESSON_REF = re.compile(r'([Ll]esson (\d+)),? "([^"]+)"')


def heading_index(lessons):
    """{lesson number: {heading text: (notebook name, anchor)}} from the lessons' headings."""
    from docutils.nodes import make_id

    index = {}
    for path in lessons:
        number = int(path.name[:2])
        nb = json.loads(path.read_text())
        found = {}
        for cell in nb["cells"]:
            if cell["cell_type"] != "markdown":
                continue
            for _, text in HEADING.findall("".join(cell["source"])):
                # the id docutils gives the section: made from the heading's text as rendered,
                # where inline maths is its source without the dollars
                rendered = re.sub(r"\$([^$]*)\$", r"\1", text).replace("**", "").replace("`", "")
                found[rendered.strip()] = (path.stem, make_id(rendered))
        index[number] = found
    return index


def link_lesson_refs(text, index, prefix):
    """Turn `Lesson 4, "Title"` into a link to that section of lesson 4, where it exists."""
    missing = []

    def link(match):
        words, number, title = match.group(1), int(match.group(2)), match.group(3)
        headings = index.get(number, {})
        key = (
            title
            if title in headings
            else next((h for h in headings if h.lower().startswith(title.lower())), None)
        )
        if key is None:
            missing.append(match.group(0))
            return match.group(0)
        name, anchor = headings[key]
        # a plain HTML link to the section's id (the test of the site follows every one)
        return f'<a href="{prefix}{name}.html#{anchor}">{words}, "{title}"</a>'

    return LESSON_REF.sub(link, text), missing


def read_hints(path):
    try:
        import tomllib
    except ImportError:  # Python 3.10
        import tomli as tomllib
    return tomllib.loads(path.read_text()).get("hint", [])


def hints_cell(hints, index):
    lines = [
        "## Hints",
        "",
        "What the grader tells you when a test fails, with the lesson section to reread.",
        "",
    ]
    missing = []
    for hint in hints:
        text, lost = link_lesson_refs(" ".join(hint["text"].split()), index, "../../notebooks/")
        missing += lost
        where = hint.get("question", "any question")
        lines.append(f"- **{where}**: {text}")
    return {
        "cell_type": "markdown",
        "id": "site-hints",
        "metadata": {},
        "source": "\n".join(lines) + "\n",
    }, missing


LESSON_PATH = re.compile(r"`notebooks/(\d\d_\w+)\.ipynb`")


# -- the notation page ----------------------------------------------------------------------
NOTATION_INTRO = """\
# Notation

The lessons share one set of letters, and each lesson lists the ones it uses in a table near
its start. This page gathers those tables, lesson by lesson, so that a symbol can be looked up
without opening the lesson it comes from.

A few conventions hold throughout. The parameter of a curve is $u$ (and $v$ the second one of
a surface); the knots $u_0 \\le \\dots \\le u_k$ split the parameter line into $k$ intervals.
$p$ is always the **degree** of the polynomial pieces, which the lecture notes call the order
$p$. A curve has $n + 1$ control points $P_0, \\dots, P_n$, and it is defined on its domain
$[u_p, u_{k-p}]$, the knot range with $p$ intervals cut off at each end. From lesson 5 on, a
mesh is an array $V$ of vertex positions, one row per vertex, and an array $F$ of triangles,
one row of three vertex indices per triangle, listed anticlockwise seen from outside; the
position of vertex $i$ is $x_i$ (lesson 7 writes $v_i$), its valence $n_i$ and its one-ring
$N_i$. Where a lesson gives a letter a local meaning (such as $j$ for a control-point index in
lesson 5), its table says so.

Some letters keep one meaning everywhere: $\\ell$ is the level of subdivision (the number of
steps done), $\\rho$ a radius, $\\kappa$ a curvature, $\\nu$ a unit normal, $R$ a rotation,
$\\bar u$ a knot being inserted and $m_{\\bar u}$ its multiplicity, $i'$ a second
control-point index beside $i$ (in the denominators of NURBS), $\\tilde N_{i,p}$ a rational
basis function, $\\omega_{ij}$ an angle opposite an edge and $\\beta_n$ Loop's vertex weight. Accents make new letters: $\\bar x_i$ is a vertex
at rest, $\\hat e_i$ a unit vector. The test `tests/test_notation.py` reads the tables below and
checks that no letter means two things in two lessons.
"""


def notation_page(lessons):
    parts = [NOTATION_INTRO]
    for path in lessons:
        nb = json.loads(path.read_text())
        title = next(
            (
                HEADING.search("".join(c["source"])).group(2)
                for c in nb["cells"]
                if c["cell_type"] == "markdown" and HEADING.search("".join(c["source"]))
            ),
            path.stem,
        )
        for cell in nb["cells"]:
            source = "".join(cell["source"])
            match = re.search(r"^(#+)\s+Notation\s*$", source, re.M)
            if cell["cell_type"] == "markdown" and match:
                body = source[match.end() :].strip()
                parts.append(
                    "## [{}](notebooks/{}.ipynb#notation)\n\n{}\n".format(
                        title.replace("[", "(").replace("]", ")"), path.stem, body
                    )
                )
                break
    return "\n".join(parts)


# -- the home page --------------------------------------------------------------------------
def home_page(readme, links):
    """The README, with the course's links (or none while it is unpublished) and the tree."""
    # a picture from another host (a badge) would be loaded by every visitor: its words instead
    text = re.sub(r"!\[([^\]]*)\]\((?:https?:)?//[^)]*\)", r"\1", readme)
    if links.get("binder"):
        badge = "[![Binder](_static/binder-badge.svg)]({})".format(links["binder"])
        text = text.replace(
            "\n## What this is", f"\nOpen the course on Binder: {badge}\n\n## What this is", 1
        )
    tree = """

```{toctree}
:caption: Lessons
:maxdepth: 1
:glob:

notebooks/*
```

```{toctree}
:caption: Exercises
:maxdepth: 1
:glob:

exercises/*/*
```

```{toctree}
:caption: Reference
:maxdepth: 1

notation
```
"""
    return text + tree


BINDER_BADGE = """<svg xmlns="http://www.w3.org/2000/svg" width="109" height="20" role="img" \
aria-label="launch binder"><rect width="64" height="20" fill="#555"/><rect x="64" width="45" \
height="20" fill="#579aca"/><g fill="#fff" font-family="Verdana,sans-serif" font-size="11">\
<text x="6" y="14">launch</text><text x="69" y="14">binder</text></g></svg>
"""


# -- staging and building -------------------------------------------------------------------
def stage(src, links):
    """Write every source of the site into ``src`` (made afresh); return the hints not linked."""
    if src.exists():
        shutil.rmtree(src)
    (src / "_static").mkdir(parents=True)
    shutil.copy(HERE / "conf.py", src / "conf.py")
    shutil.copy(HERE / "geolab.css", src / "_static" / "geolab.css")
    (src / "_static" / "binder-badge.svg").write_text(BINDER_BADGE)
    lessons = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
    index = heading_index(lessons)
    widgets = 0
    for path in lessons:
        nb = json.loads(path.read_text())
        widgets += replace_widgets(nb)
        out = src / "notebooks" / path.name
        out.parent.mkdir(exist_ok=True)
        out.write_text(json.dumps(nb))
    missing = []
    exercises = sorted((ROOT / "exercises").glob("lesson*/*.ipynb"))
    for path in exercises:
        nb = copy.deepcopy(json.loads(path.read_text()))
        widgets += replace_widgets(nb)
        for cell in nb["cells"]:
            if cell["cell_type"] == "markdown":
                source = "".join(cell["source"])
                cell["source"] = LESSON_PATH.sub(r"[lesson \1](../../notebooks/\1.ipynb)", source)
        hints = ROOT / "solutions" / path.parent.name / (path.stem + ".hints.toml")
        if hints.exists():
            cell, lost = hints_cell(read_hints(hints), index)
            nb["cells"].append(cell)
            missing += lost
        out = src / "exercises" / path.parent.name / path.name
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(nb))
    (src / "notation.md").write_text(notation_page(lessons))
    (src / "index.md").write_text(home_page((ROOT / "README.md").read_text(), links))
    print(
        f"[site] staged {len(lessons)} lessons, {len(exercises)} exercises, "
        f"{widgets} widgets as their saved pictures"
    )
    return missing


#: What of MathJax's es5 bundle the pages load: the TeX-to-HTML component, and what it fetches
#: on demand (fonts, TeX extensions such as \cancel, the accessibility and menu parts).
MATHJAX_PARTS = (
    "tex-mml-chtml.js",
    "output/chtml",
    "input/tex/extensions",
    "a11y",
    "ui",
    "adaptors",
    "sre",
)


def copy_mathjax(static):
    es5 = HERE / "node_modules" / "mathjax" / "es5"
    if not (es5 / "tex-mml-chtml.js").exists():
        sys.exit(
            "[site] error: {} is missing: run 'npm ci' in {} first (python3 course.py site "
            "does)".format(es5 / "tex-mml-chtml.js", HERE)
        )
    for part in MATHJAX_PARTS:
        source, target = es5 / part, static / "mathjax" / part
        if source.is_dir():
            shutil.copytree(source, target)
        elif source.exists():
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(source, target)


def build(out, links):
    from sphinx.cmd.build import build_main

    start = time.perf_counter()
    out = Path(out).resolve()
    src = out.parent / (out.name + "-src")
    missing = stage(src, links)
    for ref in missing:
        print("[site] warning: a hint names a lesson section that does not exist: " + ref)
    copy_mathjax(src / "_static")
    if out.exists():
        shutil.rmtree(out)
    code = build_main(
        ["-b", "html", "-q", "-j", "1", "-d", str(src / "_doctrees"), str(src), str(out)]
    )
    if code:
        sys.exit(code)
    (out / ".nojekyll").write_text("")  # GitHub Pages: serve _static/ and _images/ as they are
    size = sum(f.stat().st_size for f in out.rglob("*") if f.is_file())
    pages = len(list(out.rglob("*.html")))
    print(
        "[site] built {} ({} pages, {:.1f} MB) in {:.1f} s; open {}".format(
            out, pages, size / 1e6, time.perf_counter() - start, out / "index.html"
        )
    )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="the folder to write the site into (replaced)")
    parser.add_argument("--links-json", default="{}", help="the course links (course.py links)")
    args = parser.parse_args(argv)
    build(args.out, json.loads(args.links_json))


if __name__ == "__main__":
    main()
