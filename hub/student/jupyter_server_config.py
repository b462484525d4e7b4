# The students' JupyterLab (README, "Opening the course"): `python3 course.py lab` and each
# student's server on the hub (hub/jupyterhub_config.py) put this folder first on
# JUPYTER_CONFIG_PATH; `python3 course.py lab --instructor` leaves it out.
#
# * nbgrader is the instructor's tool: its JupyterLab extension (menu, sidebar, "Create
#   Assignment") is disabled in labconfig/page_config.json, and its server extensions here,
#   which also stops its warnings about a missing nbgrader_config.py;
# * JupyterLab's default settings come from hub/settings/overrides.json (the instructor's lab
#   uses them too): no "Jupyter news?" prompt and no update check (no request to
#   jupyter.org), and a file browser with the name column only, so that the lesson names are
#   read in full;
# * geolab's TCP_NODELAY extension is on (small messages are not held back by Nagle);
# * jupyter_lsp is off: no language server is installed, and its start-up line listing the
#   nineteen it skipped is gone;
# * kernels get CurveZMQ keys from the server ("auto": ipykernel's kernel spec declares
#   support), so their messages are encrypted even on 127.0.0.1, and ipykernel no longer warns
#   "Kernel is running over TCP without encryption" at every kernel start.
from pathlib import Path

c = get_config()  # noqa: F821 (Jupyter's config loader defines it)

HERE = Path(__file__).resolve().parent

c.LabApp.app_settings_dir = str(HERE.parent / "settings")
c.ServerApp.jpserver_extensions = {
    "nbgrader.server_extensions.formgrader": False,
    "nbgrader.server_extensions.validate_assignment": False,
    "nbgrader.server_extensions.assignment_list": False,
    "nbgrader.server_extensions.course_list": False,
    "jupyter_lsp": False,
    # TCP_NODELAY on kernel websockets: a small message (a slider step, a drag) leaves at once
    # instead of waiting ~40 ms for more data (geolab/viz/view3d/nodelay.py). Set here, not on
    # the command line, where it would replace this whole table.
    "geolab.viz.view3d.nodelay": True,
}
c.KernelManager.transport_encryption = "auto"
