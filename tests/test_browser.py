"""The course end to end, as a student meets it: JupyterLab in Debian's Chromium.

JupyterLab is started with the README's first command in its no-browser form
(``python3 course.py lab --no-browser --ip 127.0.0.1 --port N``), with throw-away settings,
workspace and runtime folders and a known token; Chromium is the system's own (``chromium``,
from Debian's packages), driven by Playwright's Python API. No browser is ever downloaded.

The kernel gets the environment of a person, not of the test suite: no static pyvista backend
and no Agg matplotlib, so the lessons show their live 3D views as a student sees them: geolab's
View3D widget (anywidget, three.js), with no trame/vtk.js view (an iframe) left anywhere. The
server runs under a URL prefix with the variable a JupyterHub sets
(``JUPYTERHUB_SERVICE_PREFIX``), as every student's server on a hub or on Binder does.

For each lesson present in ``notebooks/`` (``NN_name.ipynb``) the test opens it, clears its
saved outputs, runs all cells, waits for the kernel, and checks: the cells ran once each, top
to bottom, in a fresh kernel; no error output and no traceback; every image loaded; every live
3D view drawn, with its labels in the page (``browser/views3d.py``); lesson 7 saved after its
live run onto a copy, equal to the committed lesson, and reopened without a kernel with every
picture shown. It measures the time from opening the notebook to its last output.
The picture is the scene: every image in the outputs, and the picture of every widget that has
a slider, before and after that slider is dragged (the drag's callback runs where ipykernel
handles the comm message), must not be one colour, striped (each row or each column one
colour) or banded (rows repeating with a short period), and a drag must change its widget's
picture (``browser/pictures.py``); lesson 9's old slider, which redrew one plotter from the
comm's thread, turned into vertical colour stripes and failed here.
At two window widths (1024 and 1920 px) it takes screenshots and checks that no widget
overflows its cell and no slider's value or label is cut off.
In the NURBS lesson it drags a weight slider and checks that the figure changes. Then it
switches to the dark theme and checks that every figure keeps an opaque white face.

All ten lessons run in one page and stay open there, each with its kernel (about 2.7 GB
for ten kernels): once the last has run, the test goes back to each lesson in turn and reads
every view back again, the other lessons hidden in their tabs (their views give their WebGL
contexts back), and the page never holds Chromium's limit of 16 contexts. Screenshots and a
report with the run times (``report-lessons01-10.json``) land in ``artifacts/browser/``
(git-ignored).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helpers in tests/browser/
from browser.suite import browser_part

globals().update(browser_part(1, 10, "browser-lessons"))
