"""The course website (``python3 course.py site``), built once and read in a real Chromium.

The site is built from the committed notebooks by ``site/build.py`` with this Python (the
``site`` extra) and MathJax from npm, served on 127.0.0.1 by ``http.server`` in a thread, and
opened in Debian's Chromium through playwright. The checks:

* every page loads with no request leaving 127.0.0.1 (every request is routed: one to another
  host is refused and reported) and no local request failing (a 404 is a missing file), and
  no page names an external script, style sheet, font or image in its HTML or CSS;
* every image renders: it has loaded (naturalWidth > 0) and is not blank (more than one colour);
* every internal link works: a crawl from the home page follows every link to a page of the
  site, and every ``#anchor`` exists in the page it points to; every built page is reached;
* the mathematics is typeset by the bundled MathJax, with no MathJax error, on the pages of
  TYPESET (the lesson with the most formulas, an exercise, the notation page);
  search finds a lesson;
* in the dark theme a lesson's text contrasts with its background (WCAG ratio >= 4.5) and the
  figures keep their white face;
* and the same checks, run on a copy of the site with a CDN script, a broken link, a missing
  anchor and a blank picture put in, report each of them.
"""

import http.server
import importlib.util
import io
import json
import re
import shutil
import subprocess
import sys
import threading
from functools import partial
from html.parser import HTMLParser
from pathlib import Path
from typing import ClassVar
from urllib.parse import urldefrag, urljoin, urlparse
from urllib.request import urlopen

import pytest
from _launch import CHROMIUM_ARGS

ROOT = Path(__file__).resolve().parents[1]


def load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# -- building and serving -------------------------------------------------------------------
@pytest.fixture(scope="module")
def site_dir(tmp_path_factory):
    if shutil.which("npm") is None:
        pytest.skip("no npm: the site bundles MathJax from npm (apt-get install npm)")
    pytest.importorskip("sphinx", reason="the site extra (Sphinx, myst-nb, furo) is missing")
    course = load("_geolab_course_for_site", ROOT / "course.py")
    course.ensure_mathjax()
    out = tmp_path_factory.mktemp("site") / "site"
    result = subprocess.run(
        [sys.executable, str(ROOT / "site" / "build.py"), str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert "warning" not in (result.stdout + result.stderr).lower(), result.stdout + result.stderr
    return out


class Server:
    """A folder served on 127.0.0.1 by http.server, in a thread."""

    def __init__(self, folder):
        handler = partial(Quiet, directory=str(folder))
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/"
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()

    def stop(self):
        self.httpd.shutdown()
        self.httpd.server_close()


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def served(site_dir):
    server = Server(site_dir)
    yield server.url
    server.stop()


@pytest.fixture(scope="module")
def browser():
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("no system Chromium (apt-get install chromium); no browser is downloaded")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        yield browser
        browser.close()


def pages_of(folder):
    return sorted(p.relative_to(folder).as_posix() for p in Path(folder).rglob("*.html"))


# -- the checks, as functions (the last test runs them on a spoilt copy) --------------------
class Links(HTMLParser):
    """The ids, the links and the external resources of one HTML page."""

    RESOURCE: ClassVar[dict[str, str]] = {
        "script": "src",
        "img": "src",
        "iframe": "src",
        "source": "src",
        "video": "src",
        "audio": "src",
        "embed": "src",
        "object": "data",
    }

    def __init__(self):
        super().__init__()
        self.ids, self.links, self.resources, self.styles = set(), [], [], []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for key in ("id", "name"):
            if attrs.get(key):
                self.ids.add(attrs[key])
        if tag == "a" and attrs.get("href"):
            self.links.append(attrs["href"])
        if tag in self.RESOURCE and attrs.get(self.RESOURCE[tag]):
            self.resources.append(attrs[self.RESOURCE[tag]])
        if tag == "link" and attrs.get("href") and attrs.get("rel", "") != "canonical":
            self.resources.append(attrs["href"])
        if attrs.get("srcset"):
            self.resources += [part.split()[0] for part in attrs["srcset"].split(",")]
        if attrs.get("style"):
            self.styles.append(attrs["style"])


def parse(html):
    parser = Links()
    parser.feed(html)
    return parser


CSS_URL = re.compile(r"""url\(\s*['"]?([^'")]+)|@import\s+['"]([^'"]+)""")


def is_external(url):
    return (
        bool(re.match(r"^(https?:)?//", url.strip()))
        and urlparse(urljoin("http://127.0.0.1/", url)).hostname != "127.0.0.1"
    )


def external_references(folder):
    """Every external script, style, font or image that a page or style sheet names."""
    found = []
    for page in pages_of(folder):
        parsed = parse((Path(folder) / page).read_text(errors="replace"))
        found += [f"{page}: {url}" for url in parsed.resources if is_external(url)]
        for style in parsed.styles:
            found += [f"{page}: {a or b}" for a, b in CSS_URL.findall(style) if is_external(a or b)]
    for css in Path(folder).rglob("*.css"):
        for a, b in CSS_URL.findall(css.read_text(errors="replace")):
            if is_external(a or b):
                found.append(f"{css.relative_to(folder)}: {a or b}")
    return found


def crawl(base):
    """Follow every internal link from the home page: (pages reached, broken links)."""
    seen, broken, ids, todo, wanted = set(), [], {}, ["index.html"], []
    while todo:
        page = todo.pop()
        if page in seen:
            continue
        seen.add(page)
        try:
            html = urlopen(base + page).read().decode("utf-8", "replace")
        except OSError as exc:
            broken.append(f"{page} ({exc})")
            continue
        parsed = parse(html)
        ids[page] = parsed.ids
        for href in parsed.links:
            target = urljoin(base + page, href)
            if urlparse(target).hostname != "127.0.0.1" or not target.startswith(base):
                continue  # a link to another site: not this site's to check
            url, fragment = urldefrag(target)
            path = url[len(base) :].split("?")[0] or "index.html"
            if path.endswith("/"):
                path += "index.html"
            if path.endswith(".html"):
                todo.append(path)
                if fragment:
                    wanted.append((page, href, path, fragment))
            else:
                try:
                    urlopen(url).close()
                except OSError as exc:
                    broken.append(f"{page} -> {href} ({exc})")
    for page, href, path, fragment in wanted:
        if path in ids and fragment not in ids[path]:
            broken.append(f"{page} -> {href} (no id {fragment!r} in {path})")
        elif path not in ids:
            broken.append(f"{page} -> {href} (no page)")
    return seen, broken


IMAGES = """async () => {
  const found = [];
  for (const img of Array.from(document.images)) {
    img.loading = "eager";
    if (!img.complete) await new Promise(done => { img.onload = img.onerror = done; });
    const w = img.naturalWidth, h = img.naturalHeight;
    const colours = new Set();
    if (w > 0 && h > 0) {
      const c = document.createElement("canvas");
      c.width = Math.min(w, 160); c.height = Math.min(h, 160);
      const g = c.getContext("2d");
      g.drawImage(img, 0, 0, c.width, c.height);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      for (let i = 0; i < d.length && colours.size < 2; i += 4)
        colours.add(d[i] + "," + d[i + 1] + "," + d[i + 2] + "," + d[i + 3]);
    }
    found.push({src: img.getAttribute("src").slice(0, 80), width: w, colours: colours.size});
  }
  return found;
}"""

MATH_DONE = """async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) await MathJax.startup.promise;
  return {math: document.querySelectorAll("mjx-container").length,
          errors: document.querySelectorAll("mjx-merror").length};
}"""


#: The pages whose mathematics is typeset in the test (MathJax and every file it fetches:
#: fonts, TeX extensions). On the other pages MathJax's files are held back, since typesetting
#: a lesson takes 10-15 s of a loaded shared machine's time; everything else is checked there.
TYPESET = (
    "notation.html",
    "notebooks/01_basis_functions.html",
    "exercises/lesson04/04_boehm_insertion.html",
)


def visit(context, url, typeset=True):
    """Open one page: what left the site, what failed, its images and its mathematics."""
    left, failed = [], []

    def route(route):
        if urlparse(route.request.url).hostname != "127.0.0.1":
            left.append(route.request.url)
            route.abort()
        elif not typeset and "/_static/mathjax/" in route.request.url:
            route.abort("blockedbyclient")
        else:
            route.continue_()

    page = context.new_page()
    page.route("**/*", route)
    page.on("response", lambda r: r.status >= 400 and failed.append(f"{r.status} {r.url}"))
    page.on(
        "requestfailed",
        lambda r: (
            urlparse(r.url).hostname == "127.0.0.1"
            and (typeset or "/_static/mathjax/" not in r.url)
            and failed.append("failed " + r.url)
        ),
    )
    page.goto(url, wait_until="load")
    math = page.evaluate(MATH_DONE)
    images = page.evaluate(IMAGES)
    page.close()
    return {"left": left, "failed": failed, "images": images, **math}


def blank_or_broken(images):
    return [i for i in images if i["width"] == 0 or i["colours"] < 2]


# -- the tests ------------------------------------------------------------------------------
def test_the_site_holds_every_lesson_exercise_and_the_notation(site_dir):
    pages = set(pages_of(site_dir))
    lessons = {
        "notebooks/" + p.stem + ".html" for p in (ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb")
    }
    exercises = {
        p.relative_to(ROOT).with_suffix(".html").as_posix()
        for p in (ROOT / "exercises").glob("lesson*/*.ipynb")
    }
    assert len(lessons) == 10 and len(exercises) >= 10
    assert lessons <= pages and exercises <= pages
    assert {"index.html", "notation.html", "search.html"} <= pages
    notation = (site_dir / "notation.html").read_text()
    # one section per lesson, each with its table and a link back to the lesson's own table
    assert notation.count("<table") == 10
    for lesson in lessons:
        assert f'{lesson}#notation"' in notation
    # the home page is the README; the exercises carry their hints, linked to lesson sections
    assert "For teaching assistants" in (site_dir / "index.html").read_text()
    hinted = (site_dir / "exercises/lesson04/04_boehm_insertion.html").read_text()
    assert 'href="../../notebooks/04_knot_insertion.html#inserting-the-same-knot-again"' in hinted


def test_no_page_names_an_external_script_style_font_or_image(site_dir):
    assert external_references(site_dir) == []


def test_every_internal_link_and_anchor_works(site_dir, served):
    reached, broken = crawl(served)
    assert broken == []
    unreached = set(pages_of(site_dir)) - reached - {"genindex.html", "search.html"}
    assert unreached == set()


def test_every_page_loads_from_the_site_alone_with_its_images_and_math(site_dir, served, browser):
    context = browser.new_context(viewport={"width": 1200, "height": 900})
    context.set_default_timeout(60_000)
    problems, images, typeset = [], 0, {}
    for page in pages_of(site_dir):
        seen = visit(context, served + page, typeset=page in TYPESET)
        images += len(seen["images"])
        typeset[page] = seen["math"]
        for kind in ("left", "failed"):
            problems += [f"{page}: {kind} {url}" for url in seen[kind]]
        problems += [f"{page}: blank or broken image {i}" for i in blank_or_broken(seen["images"])]
        if seen["errors"]:
            problems.append("{}: {} MathJax errors".format(page, seen["errors"]))
    context.close()
    assert problems == []
    # the lessons' figures and 3D views' saved pictures (their own PNGs), and a picture for
    # every widget saved without one (the site draws it from the saved widget state)
    outputs = [
        o.get("data", {})
        for p in (ROOT / "notebooks").glob("*.ipynb")
        for c in json.loads(p.read_text())["cells"]
        for o in c.get("outputs", [])
    ]
    figures = sum(1 for data in outputs if "image/png" in data)
    widgets = sum(
        1
        for data in outputs
        if "application/vnd.jupyter.widget-view+json" in data and "image/png" not in data
    )
    assert widgets >= 5, widgets
    assert images >= figures + widgets, (images, figures, widgets)
    assert all(typeset[page] > 0 for page in TYPESET), typeset


def test_search_finds_a_lesson(served, browser):
    page = browser.new_page()
    page.goto(served + "search.html?q=Boehm")
    page.wait_for_selector("ul.search li a", timeout=60_000)
    hits = page.eval_on_selector_all("ul.search li a", "links => links.map(a => a.href)")
    page.close()
    assert any("04_knot_insertion" in hit for hit in hits)


LUMINANCE = """element => {
  const rgb = s => s.match(/[\\d.]+/g).slice(0, 3).map(Number);
  const lum = c => { const [r, g, b] = c.map(v => { v /= 255;
      return v <= 0.03928 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4); });
    return 0.2126 * r + 0.7152 * g + 0.0722 * b; };
  let node = element, bg = "rgba(0, 0, 0, 0)";
  while (node && /rgba\\(.*, 0\\)$/.test(bg)) { bg = getComputedStyle(node).backgroundColor;
                                              node = node.parentElement; }
  return {text: lum(rgb(getComputedStyle(element).color)), background: lum(rgb(bg))};
}"""


def test_a_lesson_reads_in_the_dark_theme_with_white_figures(served, browser):
    from PIL import Image

    context = browser.new_context(color_scheme="dark", viewport={"width": 1200, "height": 900})
    page = context.new_page()
    page.goto(served + "notebooks/02_bspline_curves.html", wait_until="load")
    paragraph = page.query_selector("article p")
    lum = paragraph.evaluate(LUMINANCE)
    contrast = (max(lum.values()) + 0.05) / (min(lum.values()) + 0.05)
    assert lum["background"] < 0.1, "the dark theme is not applied"
    assert contrast >= 4.5, "text {text:.3f} on background {background:.3f}".format(**lum)
    figure = page.query_selector(".cell_output img")
    figure.scroll_into_view_if_needed()
    shot = Image.open(io.BytesIO(figure.screenshot())).convert("RGB")
    corners = [shot.getpixel((x, y)) for x in (1, shot.width - 2) for y in (1, shot.height - 2)]
    context.close()
    assert all(min(pixel) >= 245 for pixel in corners), corners


def test_the_home_page_shows_the_binder_link_once_published():
    build = load("_geolab_site_build", ROOT / "site" / "build.py")
    readme = "# geolab\n\nintro\n\n## What this is\n\ntext\n"
    link = "https://mybinder.org/v2/gh/someone/geolab/HEAD?urlpath=lab/tree/notebooks"
    assert link in build.home_page(readme, {"binder": link})
    assert "mybinder" not in build.home_page(readme, {})


def test_the_checks_catch_a_cdn_script_a_broken_link_and_a_blank_picture(
    site_dir, browser, tmp_path
):
    from PIL import Image

    spoilt = tmp_path / "spoilt"
    shutil.copytree(site_dir, spoilt)
    Image.new("RGB", (40, 30), "white").save(spoilt / "_images" / "blank.png")
    index = spoilt / "index.html"
    index.write_text(
        index.read_text()
        .replace(
            "</head>",
            (
                '<script src="https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-mml-chtml.js"></script>'
                "</head>"
            ),
            1,
        )
        .replace(
            "</article>",
            (
                '<a href="notebooks/no_such_lesson.html">gone</a>'
                '<a href="notation.html#no-such-symbol">gone</a>'
                '<img src="_images/blank.png" alt="blank"></article>'
            ),
            1,
        )
    )
    assert any("cdn.jsdelivr.net" in ref for ref in external_references(spoilt))
    server = Server(spoilt)
    try:
        _, broken = crawl(server.url)
        context = browser.new_context()
        seen = visit(context, server.url + "index.html")
        context.close()
    finally:
        server.stop()
    assert any("no_such_lesson" in b for b in broken)
    assert any("no-such-symbol" in b for b in broken)
    assert any("cdn.jsdelivr.net" in url for url in seen["left"])
    assert [i["src"] for i in blank_or_broken(seen["images"])] == ["_images/blank.png"]
