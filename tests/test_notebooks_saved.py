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


WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def _references(value):
    """The model ids a widget's saved state refers to ("IPY_MODEL_<id>"), at any depth."""
    if isinstance(value, str):
        return [value[len("IPY_MODEL_") :]] if value.startswith("IPY_MODEL_") else []
    if isinstance(value, dict):
        return [ref for item in value.values() for ref in _references(item)]
    if isinstance(value, list):
        return [ref for item in value for ref in _references(item)]
    return []


@pytest.mark.parametrize("path", LESSONS, ids=IDS)
def test_every_saved_widget_view_names_models_the_lesson_saved(path):
    """Reopened without a kernel, JupyterLab draws a widget view from the saved state: a view
    of a model the lesson did not save (or of a box whose child it did not save) reads "model
    not found" (a 3D view is saved as its picture instead: ``committed_form`` in
    geolab.viz.view3d.saving)."""
    nb = json.loads(path.read_text())
    states = widget_states(nb).get("state", {})
    missing = []
    for k, cell in enumerate(nb["cells"]):
        for output in cell.get("outputs", []):
            if WIDGET_VIEW not in output.get("data", {}):
                continue
            todo, seen = [output["data"][WIDGET_VIEW]["model_id"]], set()
            while todo:
                model_id = todo.pop()
                if model_id in seen:
                    continue
                seen.add(model_id)
                if model_id not in states:
                    missing.append((k, model_id))
                else:
                    todo.extend(_references(states[model_id].get("state", {})))
    assert not missing, f"cells of {path.name} whose widgets have no saved state: {missing}"


@pytest.mark.parametrize("path", LESSONS, ids=IDS)
def test_a_lesson_holds_its_streams_joined_as_jupyterlab_saves_them(path):
    nb = json.loads(path.read_text())
    split = [
        k
        for k, cell in enumerate(nb["cells"])
        for a, b in zip(cell.get("outputs", []), cell.get("outputs", [])[1:])
        if a["output_type"] == b["output_type"] == "stream" and a["name"] == b["name"]
    ]
    assert not split, f"cells of {path.name} with consecutive stream outputs: {split}"


def test_committed_form_keeps_pictures_joins_streams_and_drops_bundles():
    from geolab.viz.view3d.saving import committed_form

    picture = {"image/png": "iVBOR", "text/plain": "View3D", WIDGET_VIEW: {"model_id": "m1"}}
    nb = {
        "metadata": {
            "widgets": {
                "application/vnd.jupyter.widget-state+json": {
                    "state": {"m1": {"state": {"_esm": "x" * 10}}, "m2": {"state": {"value": 1}}}
                }
            }
        },
        "cells": [
            {
                "cell_type": "code",
                "metadata": {"execution": {"t": 1}},
                "outputs": [
                    {"output_type": "stream", "name": "stdout", "text": "a\n"},
                    {"output_type": "stream", "name": "stdout", "text": ["b\n"]},
                    {"output_type": "display_data", "data": dict(picture), "metadata": {}},
                ],
            }
        ],
    }
    committed_form(nb)
    cell = nb["cells"][0]
    assert cell["metadata"] == {}
    assert cell["outputs"][0]["text"] == "a\nb\n" and len(cell["outputs"]) == 2
    assert set(cell["outputs"][1]["data"]) == {"image/png", "text/plain"}
    state = nb["metadata"]["widgets"]["application/vnd.jupyter.widget-state+json"]["state"]
    assert set(state) == {"m2"}
