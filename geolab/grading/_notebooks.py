"""Running a notebook top to bottom the way the course saves it (private).

One implementation for the two places that re-execute committed notebooks: the solutions of the
exercises (:func:`geolab.grading.exercises.run_solutions`) and the lessons
(:func:`geolab.viz.view3d.saving.execute`). Needs nbclient (the ``grade`` and ``test`` extras).
"""

from __future__ import annotations

import os
from pathlib import Path

from .._headless import headless_environ


def execute_in_place(path, timeout):
    """Run the notebook at ``path`` in a fresh ``python3`` kernel, headless, and return it.

    The kernel starts in the notebook's folder with the headless settings of
    :mod:`geolab._headless` (those the saved outputs were made with). Outputs are stored with
    consecutive streams joined, and no per-cell timing (running twice gives the same file).
    The caller writes the result.
    """
    import nbformat
    from nbclient import NotebookClient

    path = Path(path)
    os.environ.update(headless_environ(override=True))  # the kernel inherits them
    nb = nbformat.read(path, as_version=4)
    NotebookClient(
        nb,
        timeout=timeout,
        kernel_name="python3",
        record_timing=False,
        coalesce_streams=True,
        resources={"metadata": {"path": str(path.parent)}},
    ).execute()
    return nb
