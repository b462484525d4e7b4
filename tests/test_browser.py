"""The course end to end, as a student meets it: JupyterLab in Debian's Chromium.

JupyterLab is started with the README's first command in its no-browser form
(``python3 course.py lab --no-browser --ip 127.0.0.1 --port N``), with throw-away settings,
workspace and runtime folders and a known token; Chromium is the system's own (``chromium``,
from Debian's packages), driven by Playwright's Python API. No browser is ever downloaded.

The kernel gets the environment of a person, not of the test suite: no static pyvista backend
and no Agg matplotlib, so the 3D views use geolab.scene's interactive (trame) backend and the
test checks that they load in the page. The server runs under a URL prefix with the variable
a JupyterHub sets (``JUPYTERHUB_SERVICE_PREFIX``), as every student's server on a hub or on
Binder does, so the 3D views take the hub's route: through jupyter-server-proxy.

For each lesson present in ``notebooks/`` (``NN_name.ipynb``) the test opens it, clears its
saved outputs, runs all cells, waits for the kernel, and checks: the cells ran once each, top
to bottom, in a fresh kernel; no error output and no traceback; every image loaded; every 3D
view drew something. It measures the time from opening the notebook to its last output.
At two window widths (1024 and 1920 px) it takes screenshots and checks that no widget
overflows its cell and no slider's value or label is cut off.
In the NURBS lesson it drags a weight slider and checks that the figure changes. Then it
switches to the dark theme and checks that every figure keeps an opaque white face.

Screenshots and a report with the run times land in ``artifacts/browser/`` (git-ignored).
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helpers in tests/browser/
from browser.page import (  # noqa: E402
    JS_FACES, JS_OPEN, JS_CLOSE, VIEWPORT, check_3d_views, check_fit, drag_weight_slider,
    run_lesson, screenshot_notebook, wait_for_media,
)
from browser.server import ARTIFACTS, ROOT, Lab  # noqa: E402

# Every lesson present; GEOLAB_BROWSER_NOTEBOOKS (paths from the repository's root, separated
# by commas) runs others instead, e.g. a notebook being written.
LESSONS = sorted(
    os.environ["GEOLAB_BROWSER_NOTEBOOKS"].split(",") if os.environ.get("GEOLAB_BROWSER_NOTEBOOKS")
    else (p.relative_to(ROOT).as_posix() for p in (ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
)
NURBS_LESSON = "notebooks/03_nurbs_curves.ipynb"

CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]
LESSON_BUDGET = 30  # seconds; the design's limit for one lesson: reported against, not asserted

pytestmark = [
    pytest.mark.skipif(not LESSONS, reason="no lessons in notebooks/ yet"),
    # one server and one page for the whole module: keep it on one xdist worker
    pytest.mark.xdist_group("browser"),
]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("no system Chromium: install Debian's package (apt-get install chromium); "
                    ".ci/run does this before the tests. No browser is ever downloaded.")
    sync_api = pytest.importorskip("playwright.sync_api",
                                   reason="the playwright package is in the test extra")
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    began = time.monotonic()
    server = Lab(tmp_path_factory.mktemp("lab"))
    try:
        server.wait_until_up()
        up = time.monotonic() - began
        with sync_api.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport=VIEWPORT)
            page.set_default_timeout(60_000)
            page.goto(f"{server.url}/lab?token={server.token}")
            page.wait_for_function("window.jupyterapp && window.jupyterapp.shell", timeout=60_000)
            page.evaluate("async () => { await window.jupyterapp.restored; }")
            report = {"chromium": browser.version, "cpus": os.cpu_count(),
                      "seconds_server_start": round(up, 1),
                      "seconds_lab_loaded": round(time.monotonic() - began, 1),
                      "opened": [], "runs": [], "slider": None, "dark": []}
            yield page, report, server
            report["seconds_total"] = round(time.monotonic() - began, 1)
            (ARTIFACTS / "report.json").write_text(json.dumps(report, indent=2))
            browser.close()
    finally:
        server.stop()


@pytest.mark.parametrize("lesson", LESSONS)
def test_lesson_runs_in_the_browser(lab, lesson):
    page, report, server = lab
    report["opened"].append(lesson)
    record = run_lesson(page, lesson, "light")
    record["memory_mb_server_and_kernel"] = server.memory_mb()
    record["views_3d"] = check_3d_views(page, lesson)
    record["over_budget"] = record["seconds_to_last_output"] > LESSON_BUDGET
    report["runs"].append(record)
    screenshot_notebook(page, ARTIFACTS / f"{Path(lesson).stem}.png")
    # at the narrowest and the widest window: screenshots, and nothing overflows its cell
    record["fit"] = check_fit(page, lesson, ARTIFACTS)
    if lesson == NURBS_LESSON:
        report["slider"] = drag_weight_slider(page)
        screenshot_notebook(page, ARTIFACTS / f"{Path(lesson).stem}-after-drag.png")
    # the lesson stays open, its kernel alive, for the dark-theme test



def test_nurbs_weight_slider_was_dragged(lab):
    page, report, _ = lab
    if NURBS_LESSON not in LESSONS:
        pytest.skip(f"{NURBS_LESSON} is not among the lessons run (not written yet, or "
                    f"GEOLAB_BROWSER_NOTEBOOKS left it out): no slider to drag")
    assert report["slider"], "the slider drag did not run: see the failure of the lesson's test"
    assert report["slider"]["figure_changed"]


def test_dark_theme_keeps_figures_readable(lab):
    """Switch the open lessons to the dark theme; every figure must keep its white face."""
    page, report, _ = lab
    page.evaluate("""async () => {
        await window.jupyterapp.commands.execute('apputils:change-theme',
                                                 {theme: 'JupyterLab Dark'});
    }""")
    page.wait_for_function("document.body.dataset.jpThemeLight === 'false'", timeout=30_000)
    for lesson in LESSONS:
        if lesson in report["opened"]:
            page.evaluate(JS_OPEN, lesson)  # still open from its run, kernel alive: show it
        else:  # this test alone (-k dark): run the lesson now, in the dark theme
            report["runs"].append(run_lesson(page, lesson, "dark"))
        media = wait_for_media(page, lesson)
        faces = page.evaluate(JS_FACES)
        record = {"lesson": lesson, "theme": "dark", "images": len(media["images"]),
                  "corner_pixels": [f["corners"] for f in faces],
                  "views_3d": check_3d_views(page, lesson, rotate=False)}
        report["dark"].append(record)
        screenshot_notebook(page, ARTIFACTS / f"{Path(lesson).stem}-dark.png")
        page.evaluate(JS_CLOSE)
        dark = [f for f in faces
                if any(px[3] < 250 or min(px[:3]) < 230 for px in f["corners"])]
        assert not dark, (f"{lesson}: figures without an opaque white face, unreadable on a "
                          f"dark page (corner RGBA): {[f['corners'] for f in dark]}")
