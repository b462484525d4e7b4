"""A Jupyter server extension: a saved notebook keeps the pictures of its live views.

A live 3D view's output holds a widget reference (``application/vnd.jupyter.widget-view+json``)
next to the scene's static picture (``image/png``, and ``image/jpeg`` and ``text/plain`` as
pyvista's static backend writes them: :mod:`geolab.viz.view3d.from_plotter`). Saved as it is,
the notebook reopened without a kernel reads "model not found" where the widget was, and each
lesson shows as modified in git. This extension registers a ``pre_save`` hook on the server's
contents manager that, in every output holding both a widget view and a PNG, drops the widget
view (and that widget's entry in the notebook's saved widget state), so the output on disk is
the static one: the picture shows without a kernel, and a lesson run live then saved differs
from the committed one by its execution counts only. Outputs of widgets without a picture (the
lessons' sliders) are left alone.

Enable it with ``jupyter_server_config.d`` (``course.py lab`` and the hub put
``hub/server`` on ``JUPYTER_CONFIG_PATH``, whose ``jupyter_server_config.d/geolab.json`` lists
it), or in a server's configuration::

    c.ServerApp.jpserver_extensions = {"geolab.viz.view3d.saving": True}
"""

from __future__ import annotations

__all__ = ["keep_pictures", "pre_save_hook"]

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


def keep_pictures(notebook):
    """Drop the widget view of every output that also holds a PNG, in place.

    ``notebook`` is a notebook as a dict (nbformat 4). Returns the number of outputs changed.
    The widgets whose views were dropped also leave the notebook's saved widget state (which
    is dropped when nothing is left in it).
    """
    dropped = set()
    for cell in notebook.get("cells", []):
        if cell.get("cell_type") != "code":
            continue
        for output in cell.get("outputs", []):
            data = output.get("data")
            if not isinstance(data, dict) or WIDGET_VIEW not in data or "image/png" not in data:
                continue
            view = data.pop(WIDGET_VIEW)
            if isinstance(view, dict) and "model_id" in view:
                dropped.add(view["model_id"])
            metadata = output.get("metadata")
            if isinstance(metadata, dict):
                metadata.pop(WIDGET_VIEW, None)
    widgets = notebook.get("metadata", {}).get("widgets")
    if dropped and isinstance(widgets, dict) and isinstance(widgets.get(WIDGET_STATE), dict):
        state = widgets[WIDGET_STATE].get("state")
        if isinstance(state, dict):
            for model_id in dropped:
                state.pop(model_id, None)
            if not state:
                del widgets[WIDGET_STATE]
        if not widgets:
            del notebook["metadata"]["widgets"]
    return len(dropped)


def pre_save_hook(model, path=None, contents_manager=None, **kwargs):
    """The contents manager's hook: applies :func:`keep_pictures` to a notebook being saved."""
    if model.get("type") == "notebook" and isinstance(model.get("content"), dict):
        changed = keep_pictures(model["content"])
        if changed and contents_manager is not None:
            contents_manager.log.debug(
                "geolab: %s saved with the static pictures of %d live views", path, changed
            )


def _jupyter_server_extension_points():
    return [{"module": "geolab.viz.view3d.saving"}]


def _load_jupyter_server_extension(serverapp):
    serverapp.contents_manager.register_pre_save_hook(pre_save_hook)
    serverapp.log.info("geolab: notebooks are saved with the static pictures of live views")
