"""The lessons as they are committed: run top to bottom, no timing, no bundled JavaScript.

A lesson re-executed by nbconvert saves the state of every widget it displayed in the notebook's
metadata. For an ipywidgets control that is a few kB, but an anywidget (geolab's View3D) carries
its whole ES module, three.js included, in that state: about 0.6 MB per 3D view, saved again with
every run. The saved pictures do not need it (each View3D output holds its own PNG), so the
committed lessons must not hold it.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LESSONS = sorted((ROOT / "notebooks").glob("[01][0-9]_*.ipynb"))
IDS = [path.stem for path in LESSONS]


def widget_states(nb):
    return nb["metadata"].get("widgets", {}).get("application/vnd.jupyter.widget-state+json", {})


def test_there_are_ten_lessons():
    assert len(LESSONS) == 10, [p.name for p in LESSONS]


@pytest.mark.parametrize("path", LESSONS, ids=IDS)
def test_a_lesson_is_saved_as_run_top_to_bottom_without_timing(path):
    nb = json.loads(path.read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert [c["execution_count"] for c in code] == list(range(1, len(code) + 1))
    assert not [k for k, c in enumerate(nb["cells"]) if "execution" in c["metadata"]]


@pytest.mark.parametrize("path", LESSONS, ids=IDS)
def test_a_lesson_saves_no_javascript_bundle_in_its_widget_state(path):
    nb = json.loads(path.read_text())
    states = widget_states(nb).get("state", {})
    bundled = [key for key, s in states.items() if "_esm" in s.get("state", {})]
    assert not bundled, f"{len(bundled)} anywidget states with their ES module saved in {path.name}"
