"""The browser tests, made once for each part of the course (see ``tests/test_browser*.py``).

Each part gets its own JupyterLab server and Chromium page (one xdist scope each), so that the
two parts run side by side on two workers. ``browser_tests(lessons, name)`` returns the fixture
and the tests; a test module puts them into its namespace, where pytest collects them.
"""

from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path

import pytest
from _launch import CHROMIUM_ARGS

from .drags import DRAG_VIEWS, check_lesson_drags
from .page import (
    JS_CLOSE,
    JS_FACES,
    JS_OPEN,
    VIEWPORT,
    check_fit,
    check_pictures,
    drag_weight_slider,
    drag_widget_sliders,
    run_lesson,
    screenshot_notebook,
    wait_for_media,
)
from .server import ARTIFACTS, ROOT, Lab
from .views3d import LESSON_LABELS, SAVED_LESSON, check_geolab_views, check_saved_and_reopened

NURBS_LESSON = "notebooks/03_nurbs_curves.ipynb"

#: Chromium's limit of live WebGL contexts in one page: past it, the oldest one is lost.
CONTEXT_LIMIT = 16

JS_OPEN_NOTEBOOKS = """() => Array.from(window.jupyterapp.shell.widgets('main'))
    .filter((w) => w.context && w.context.path.endsWith('.ipynb')).map((w) => w.context.path)"""

LESSON_BUDGET = 30  # seconds; the design's limit for one lesson: reported against, not asserted


def lessons_of_part(first, last):
    """The lessons numbered first..last that are present (or that GEOLAB_BROWSER_NOTEBOOKS names:
    paths from the repository's root, separated by commas, e.g. a notebook being written)."""
    chosen = os.environ.get("GEOLAB_BROWSER_NOTEBOOKS")
    paths = (
        chosen.split(",")
        if chosen
        else (
            p.relative_to(ROOT).as_posix() for p in (ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb")
        )
    )
    return sorted(p for p in paths if first <= int(Path(p).name[:2]) <= last)


def browser_part(first, last, group):
    """What the test module of lessons first..last puts into its namespace: ``LESSONS``, its
    ``pytestmark`` (skipped when no lesson is there; one xdist ``group`` for its server and page)
    and the tests of :func:`browser_tests`."""
    lessons = lessons_of_part(first, last)
    return {
        "LESSONS": lessons,
        "pytestmark": [
            pytest.mark.skipif(not lessons, reason=f"no lessons {first}-{last} in notebooks/"),
            # one server and one page for the whole module: keep it on one xdist worker
            pytest.mark.xdist_group(group),
        ],
        **browser_tests(lessons, f"lessons{first:02d}-{last:02d}"),
    }


def browser_tests(LESSONS, part):
    """The fixture ``lab`` and the tests of one part; ``part`` names its report file."""

    @pytest.fixture(scope="module")
    def lab(tmp_path_factory):
        chromium = shutil.which("chromium")
        if chromium is None:
            pytest.skip(
                "no system Chromium: install Debian's package (apt-get install chromium); "
                ".ci/run does this before the tests. No browser is ever downloaded."
            )
        sync_api = pytest.importorskip(
            "playwright.sync_api", reason="the playwright package is in the test extra"
        )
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
                page.wait_for_function(
                    "window.jupyterapp && window.jupyterapp.shell", timeout=60_000
                )
                page.evaluate("async () => { await window.jupyterapp.restored; }")
                report = {
                    "chromium": browser.version,
                    "cpus": os.cpu_count(),
                    "seconds_server_start": round(up, 1),
                    "seconds_lab_loaded": round(time.monotonic() - began, 1),
                    "opened": [],
                    "runs": [],
                    "slider": None,
                    "dark": [],
                }
                yield page, report, server
                report["seconds_total"] = round(time.monotonic() - began, 1)
                (ARTIFACTS / f"report-{part}.json").write_text(json.dumps(report, indent=2))
                browser.close()
        finally:
            server.stop()

    @pytest.mark.parametrize("lesson", LESSONS)
    def test_lesson_runs_in_the_browser(lab, lesson):
        page, report, server = lab
        report["opened"].append(lesson)
        began = time.monotonic()
        record = run_lesson(page, lesson, "light")
        record["memory_mb_server_and_kernel"] = server.memory_mb()
        ran = time.monotonic()
        # every live 3D view is geolab's View3D: no trame/vtk.js view (an iframe) is left
        assert record["iframes"] == 0, f"{lesson}: {record['iframes']} iframe views in its outputs"
        # geolab's live views (tests/browser/views3d.py): each drawn, its labels in the page;
        # one lesson is saved after its live run (onto a copy), compared and reopened
        record["geolab_views"] = check_geolab_views(
            page, lesson, LESSON_LABELS.get(lesson, ()), every=lesson == SAVED_LESSON
        )
        if lesson == SAVED_LESSON:
            record["saved_and_reopened"] = check_saved_and_reopened(page, lesson)
        # the picture is the scene: every image in the outputs (the 3D views were checked above)
        record["pictures"] = check_pictures(page, lesson)
        record["over_budget"] = record["seconds_to_last_output"] > LESSON_BUDGET
        report["runs"].append(record)
        viewed = time.monotonic()
        screenshot_notebook(page, ARTIFACTS / f"{Path(lesson).stem}.png")
        # at the narrowest and the widest window: screenshots, and nothing overflows its cell
        record["fit"] = check_fit(page, lesson, ARTIFACTS)
        record["seconds_of_checks"] = {
            "run": round(ran - began, 1),
            "views_3d": round(viewed - ran, 1),
            "screenshots_and_fit": round(time.monotonic() - viewed, 1),
        }
        if lesson == NURBS_LESSON:
            report["slider"] = drag_weight_slider(page)
            screenshot_notebook(page, ARTIFACTS / f"{Path(lesson).stem}-after-drag.png")
        # every widget with a picture: drag its first slider; the picture changes and stays a
        # picture of the scene (drawn where ipykernel runs the comm's callback)
        dragged = time.monotonic()
        record["widget_drags"] = drag_widget_sliders(page, lesson, ARTIFACTS)
        record["seconds_of_checks"]["widget_drags"] = round(time.monotonic() - dragged, 1)
        # the drag views grabbed with the mouse: start, middle and end (browser/drags.py)
        if lesson in DRAG_VIEWS:
            dragged = time.monotonic()
            record["drag_views"] = check_lesson_drags(page, lesson, ARTIFACTS)
            record["seconds_of_checks"]["drag_views"] = round(time.monotonic() - dragged, 1)
        # the lesson stays open, its kernel alive, for the dark-theme test

    def test_nurbs_weight_slider_was_dragged(lab):
        _page, report, _ = lab
        if NURBS_LESSON not in LESSONS:
            pytest.skip(
                f"{NURBS_LESSON} is not among the lessons run (not written yet, or "
                f"GEOLAB_BROWSER_NOTEBOOKS left it out): no slider to drag"
            )
        assert report["slider"], "the slider drag did not run: see the failure of the lesson's test"
        assert report["slider"]["figure_changed"]

    def test_every_view_drawn_with_all_lessons_open(lab):
        """All the lessons run stay open in one tab, each with its kernel: go back to each in turn
        (JupyterLab hides the others, whose views give their WebGL contexts back) and read every
        view's panels back from its context, and its labels from the page."""
        page, report, _ = lab
        opened = [lesson for lesson in LESSONS if lesson in report["opened"]]
        if not opened:
            pytest.skip("no lesson ran in this page (run with the lessons' test)")
        tabs = page.evaluate(JS_OPEN_NOTEBOOKS)
        assert sorted(tabs) == sorted(opened), f"open notebook tabs {tabs}, lessons run {opened}"
        records = []
        for lesson in opened:
            page.evaluate(JS_OPEN, lesson)  # revealed, not reopened: its kernel and views live
            record = check_geolab_views(page, lesson, LESSON_LABELS.get(lesson, ()), every=True)
            records.append({"lesson": lesson, **record})
        report["all_open"] = {
            "tabs": len(tabs),
            "views": sum(r["views"] for r in records),
            "panels": sum(r["panels"] for r in records),
            "most_contexts": max(r["most_contexts"] for r in records),
            "lessons": records,
        }
        assert report["all_open"]["most_contexts"] < CONTEXT_LIMIT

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
            # the 3D views were checked in the light pass; here only the figures' faces count
            record = {
                "lesson": lesson,
                "theme": "dark",
                "images": len(media["images"]),
                "corner_pixels": [f["corners"] for f in faces],
            }
            report["dark"].append(record)
            # the window only: the whole-notebook picture (a viewport as tall as the lesson, laid
            # out again) costs seconds a lesson, and the light pass has one of every lesson
            page.screenshot(path=str(ARTIFACTS / f"{Path(lesson).stem}-dark.png"))
            page.evaluate(JS_CLOSE, lesson)
            dark = [
                f for f in faces if any(px[3] < 250 or min(px[:3]) < 230 for px in f["corners"])
            ]
            assert not dark, (
                f"{lesson}: figures without an opaque white face, unreadable on a "
                f"dark page (corner RGBA): {[f['corners'] for f in dark]}"
            )

    found = {
        "lab": lab,
        "test_lesson_runs_in_the_browser": test_lesson_runs_in_the_browser,
        "test_every_view_drawn_with_all_lessons_open": test_every_view_drawn_with_all_lessons_open,
        "test_dark_theme_keeps_figures_readable": test_dark_theme_keeps_figures_readable,
    }
    if NURBS_LESSON in LESSONS:
        found["test_nurbs_weight_slider_was_dragged"] = test_nurbs_weight_slider_was_dragged
    return found
