"""geolab.viz.view3d.saving: a notebook saved after a live run keeps its static pictures.

The hook is run as jupyter_server runs it, on a real FileContentsManager saving a notebook
whose outputs hold geolab views (widget view + PNG) and a slider (widget view only).
"""

from __future__ import annotations

import copy
import json

import nbformat
import pytest

from geolab.viz.view3d import saving

PNG = "iVBORw0KGgo="  # any base64 text: the hook never decodes it


def _notebook(view_id="view-1", slider_id="slider-1", state=True):
    """A live view's output (``view_id`` None: its static form) and a slider's."""
    nb = nbformat.v4.new_notebook()
    data = {
        "image/png": PNG,
        "image/jpeg": "/9j/",
        "text/plain": "<PIL.Image.Image image mode=RGB size=720x540>",
    }
    if view_id is not None:
        data[saving.WIDGET_VIEW] = {"model_id": view_id, "version_major": 2, "version_minor": 0}
    picture = nbformat.v4.new_output("display_data", data=data)
    slider = nbformat.v4.new_output(
        "display_data",
        data={
            saving.WIDGET_VIEW: {"model_id": slider_id, "version_major": 2, "version_minor": 0},
            "text/plain": "IntSlider(value=0)",
        },
    )
    nb.cells = [
        nbformat.v4.new_code_cell("show(plotter)", outputs=[picture]),
        nbformat.v4.new_code_cell("slider", outputs=[slider]),
    ]
    if state:
        nb.metadata["widgets"] = {
            saving.WIDGET_STATE: {
                "state": {i: {} for i in (view_id, slider_id) if i is not None},
                "version_major": 2,
            }
        }
    return nb


def test_pictures_stay_and_widget_views_go():
    nb = _notebook()
    assert saving.keep_pictures(nb) == 1
    picture, slider = (cell.outputs[0].data for cell in nb.cells)
    assert saving.WIDGET_VIEW not in picture and picture["image/png"] == PNG
    assert sorted(picture) == ["image/jpeg", "image/png", "text/plain"]
    assert saving.WIDGET_VIEW in slider  # a widget without a picture is left alone
    state = nb.metadata["widgets"][saving.WIDGET_STATE]["state"]
    assert list(state) == ["slider-1"]


def test_a_slider_keeps_the_model_id_on_disk_only_when_otherwise_the_same():
    on_disk = _notebook(view_id=None, slider_id="committed")
    run = _notebook(slider_id="new-run")
    assert saving.keep_widget_references(run, on_disk) == 1  # the slider; the view has no match
    assert run.cells[1].outputs[0].data[saving.WIDGET_VIEW]["model_id"] == "committed"
    changed = _notebook(slider_id="new-run")
    changed.cells[1].outputs[0].data["text/plain"] = "IntSlider(value=3)"
    assert saving.keep_widget_references(changed, on_disk) == 0
    edited = _notebook(slider_id="new-run")
    edited.cells[1].source = "slider  # edited"
    assert saving.keep_widget_references(edited, on_disk) == 0


def test_a_widget_committed_with_its_view_keeps_it(tmp_path):
    # a lesson may commit a widget's view with its picture (a drag widget): saved after a live
    # run, the output keeps that form and the committed model id, so git sees no change
    manager = pytest.importorskip("jupyter_server.services.contents.filemanager")
    cm = manager.FileContentsManager(root_dir=str(tmp_path))
    cm.register_pre_save_hook(saving.pre_save_hook)
    committed = _notebook(view_id="committed-view", slider_id="committed")
    (tmp_path / "lesson.ipynb").write_text(nbformat.writes(committed))
    run = json.loads(nbformat.writes(_notebook(view_id="live", slider_id="new-run")))
    run["metadata"] = json.loads(nbformat.writes(committed))["metadata"]  # JupyterLab keeps it
    cm.save({"type": "notebook", "content": run}, "lesson.ipynb")
    saved = json.loads((tmp_path / "lesson.ipynb").read_text())
    on_disk = json.loads(nbformat.writes(committed))
    assert [c["outputs"] for c in saved["cells"]] == [c["outputs"] for c in on_disk["cells"]]
    assert saved["metadata"] == on_disk["metadata"]


def test_the_hook_on_a_contents_manager_save(tmp_path):
    manager = pytest.importorskip("jupyter_server.services.contents.filemanager")
    cm = manager.FileContentsManager(root_dir=str(tmp_path))
    cm.register_pre_save_hook(saving.pre_save_hook)
    on_disk = _notebook(view_id=None, slider_id="committed")  # a lesson's static picture
    (tmp_path / "lesson.ipynb").write_text(nbformat.writes(on_disk))
    run = json.loads(nbformat.writes(_notebook(view_id="live", slider_id="new-run")))
    cm.save({"type": "notebook", "content": copy.deepcopy(run)}, "lesson.ipynb")
    saved = json.loads((tmp_path / "lesson.ipynb").read_text())
    picture, slider = (cell["outputs"][0]["data"] for cell in saved["cells"])
    assert sorted(picture) == ["image/jpeg", "image/png", "text/plain"]
    assert slider[saving.WIDGET_VIEW]["model_id"] == "committed"
    assert "live" not in saved["metadata"]["widgets"][saving.WIDGET_STATE]["state"]


def test_the_course_lab_disables_the_busy_favicon_by_a_plugin_id_jupyterlab_has():
    """Every kernel message makes JupyterLab's busy favicon swap the tab's icon (a fetch, a
    layout and a repaint): during a drag that is the page's largest cost after drawing
    (js/README.md). The course's configuration folder (hub/server, first on
    JUPYTER_CONFIG_PATH for course.py lab, the hub and Binder) disables that one plugin; the
    id must be one the installed JupyterLab really has, or the setting does nothing."""
    import json
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    config = json.loads((root / "hub" / "server" / "labconfig" / "page_config.json").read_text())
    disabled = [name for name, off in config["disabledExtensions"].items() if off]
    assert disabled == ["@jupyterlab/application-extension:faviconbusy"]
    static = Path(sys.prefix) / "share" / "jupyter" / "lab" / "static"
    bundles = "".join(p.read_text(errors="ignore") for p in static.glob("*.js"))
    assert all(name in bundles for name in disabled), "a plugin id JupyterLab does not have"
