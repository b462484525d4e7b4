"""A Jupyter server extension: a saved notebook keeps the pictures of its live views.

A live 3D view's output holds a widget reference (``application/vnd.jupyter.widget-view+json``)
next to the scene's static picture (``image/png``, and ``image/jpeg`` and ``text/plain`` as
pyvista's static backend writes them: :mod:`geolab.viz.view3d.from_plotter`). Saved as it is,
the notebook reopened without a kernel reads "model not found" where the widget was, and each
lesson shows as modified in git. This extension registers a ``pre_save`` hook on the server's
contents manager that, in every output holding both a widget view and a PNG, drops the widget
view (and that widget's entry in the notebook's saved widget state), so the output on disk is
the static one: the picture shows without a kernel, and a lesson run live then saved differs
from the committed one by its execution counts only. An output that the file on disk holds as
a widget view at the same place (a lesson's slider, or a widget committed with its view) keeps
its form and the model id on disk (:func:`keep_widget_references`), so that it does not show in
git and names the model the saved widget state holds.

Enable it with ``jupyter_server_config.d`` (``course.py lab`` and the hub put
``hub/server`` on ``JUPYTER_CONFIG_PATH``, whose ``jupyter_server_config.d/geolab.json`` lists
it), or in a server's configuration::

    c.ServerApp.jpserver_extensions = {"geolab.viz.view3d.saving": True}
"""

from __future__ import annotations

__all__ = ["committed_form", "execute", "keep_pictures", "keep_widget_references", "pre_save_hook"]

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


def keep_pictures(notebook, keep=()):
    """Drop the widget view of every output that also holds a PNG, in place.

    ``notebook`` is a notebook as a dict (nbformat 4); outputs in ``keep`` (a collection of
    ``id()`` of outputs) are left as they are. Returns the number of outputs changed. The
    widgets whose views were dropped also leave the notebook's saved widget state (which is
    dropped when nothing is left in it).
    """
    dropped = set()
    for cell in notebook.get("cells", []):
        if cell.get("cell_type") != "code":
            continue
        for output in cell.get("outputs", []):
            if id(output) in keep:
                continue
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


def _text(value):
    # on disk nbformat stores multi-line text as a list of lines; the browser sends one string
    return "".join(value) if isinstance(value, list) else value


def _source(cell):
    return _text(cell.get("source", ""))


def keep_widget_references(notebook, saved):
    """Give widget outputs that are the same as the saved ones their saved model ids, in place.

    A widget without a picture (a slider) gets a new model id at every run, so a lesson run
    and saved would differ from its committed copy in those ids, and its reference would name
    a model that no saved widget state holds. Where a code cell has the same source as the
    cell at the same place in ``saved`` (the notebook on disk), and an output there is a
    widget view with the same text, the saved reference is kept: the saved widget state
    (committed with the lesson) draws it when no kernel runs. Returns how many were kept.
    """
    return len(_restore_matching_references(notebook, saved))


def _restore_matching_references(notebook, saved):
    """Give each output of ``notebook`` that is a widget view where ``saved`` has the same
    widget view output (same cell source and place, same keys and text) the saved model id.
    Returns the set of their ``id()``."""
    matched = set()
    old_cells = saved.get("cells", [])
    for k, cell in enumerate(notebook.get("cells", [])):
        if cell.get("cell_type") != "code" or k >= len(old_cells):
            continue
        old = old_cells[k]
        if old.get("cell_type") != "code" or _source(old) != _source(cell):
            continue
        for new_output, old_output in zip(cell.get("outputs", []), old.get("outputs", [])):
            new_data, old_data = new_output.get("data"), old_output.get("data")
            if not (isinstance(new_data, dict) and isinstance(old_data, dict)):
                continue
            if WIDGET_VIEW not in new_data or WIDGET_VIEW not in old_data:
                continue
            if set(new_data) != set(old_data):
                continue
            if _text(new_data.get("text/plain")) != _text(old_data.get("text/plain")):
                continue
            matched.add(id(new_output))
            new_data[WIDGET_VIEW] = old_data[WIDGET_VIEW]
    return matched


def _saved_notebook(contents_manager, path):
    """The notebook on disk at ``path`` as a dict, or None (read directly: the server's
    contents manager is asynchronous, and a hook runs synchronously)."""
    import json
    import os

    try:
        if hasattr(contents_manager, "_get_os_path"):
            os_path = contents_manager._get_os_path(path)
        else:
            os_path = os.path.join(contents_manager.root_dir, path)
        with open(os_path, encoding="utf-8") as file:
            return json.load(file)
    except Exception:  # no such file yet, unreadable, not a notebook: nothing to keep
        return None


def pre_save_hook(model, path=None, contents_manager=None, **kwargs):
    """The contents manager's hook, on a notebook being saved: the widget outputs the copy on
    disk holds at the same place keep their saved references (as :func:`keep_widget_references`
    does; matched once), and every other widget view with a picture becomes the picture
    (:func:`keep_pictures`)."""
    if model.get("type") != "notebook" or not isinstance(model.get("content"), dict):
        return
    saved = _saved_notebook(contents_manager, path)
    # outputs the file on disk holds as widget views at the same place stay so, with its
    # model ids (a lesson's committed form); elsewhere a picture replaces a widget view
    matched = set() if saved is None else _restore_matching_references(model["content"], saved)
    kept = len(matched)
    changed = keep_pictures(model["content"], keep=matched)
    if (changed or kept) and contents_manager is not None:
        contents_manager.log.debug(
            "geolab: %s saved with the static pictures of %d live views (%d widget references "
            "kept)",
            path,
            changed,
            kept,
        )


def committed_form(notebook):
    """Put an executed lesson into the form the course commits, in place; returns it.

    - every output holding a widget view and a PNG keeps the PNG only (:func:`keep_pictures`):
      reopened without a kernel it shows the scene, and after a live run the pre-save hook
      gives the same form back, so git stays clean;
    - no saved widget state carries an anywidget's ES module (``_esm``: about 0.6 MB each, the
      whole bundle), which no saved picture needs;
    - consecutive stream outputs of one name are joined, as JupyterLab joins them on saving;
    - no cell keeps timing metadata.
    """
    keep_pictures(notebook)
    widgets = notebook.get("metadata", {}).get("widgets", {})
    state = widgets.get(WIDGET_STATE, {}).get("state", {})
    for model_id in [k for k, v in state.items() if "_esm" in v.get("state", {})]:
        del state[model_id]
    for cell in notebook.get("cells", []):
        cell.get("metadata", {}).pop("execution", None)
        if cell.get("cell_type") != "code":
            continue
        joined = []
        for output in cell.get("outputs", []):
            last = joined[-1] if joined else None
            if (
                output.get("output_type") == "stream"
                and last is not None
                and last.get("output_type") == "stream"
                and last.get("name") == output.get("name")
            ):
                last["text"] = _text(last["text"]) + _text(output["text"])
            else:
                joined.append(output)
        cell["outputs"] = joined
    return notebook


def execute(path, timeout=900):
    """Run the lesson at ``path`` top to bottom in a fresh kernel, headless (the settings of
    the tests and the saved outputs), and save it in :func:`committed_form`.

    ``python -m geolab.viz.view3d.saving NOTEBOOK...`` (or ``python3 course.py execute``) does
    this for each notebook named.
    """
    from pathlib import Path

    import nbformat

    from geolab.grading._notebooks import execute_in_place

    path = Path(path)
    if path.suffix != ".ipynb" or not path.is_file():
        raise ValueError(f"path must be an existing .ipynb notebook, got {str(path)!r}")
    nb = execute_in_place(path, timeout)
    committed_form(nb)
    nbformat.write(nb, path)


def _jupyter_server_extension_points():
    return [{"module": "geolab.viz.view3d.saving"}]


def _load_jupyter_server_extension(serverapp):
    serverapp.contents_manager.register_pre_save_hook(pre_save_hook)
    serverapp.log.info("geolab: notebooks are saved with the static pictures of live views")


if __name__ == "__main__":
    import sys

    for name in sys.argv[1:]:
        print(f"executing {name}", flush=True)
        execute(name)
