"""How the tests start the course's programs: JupyterLab through ``course.py lab``, and Debian's
Chromium through playwright (shared by test_course_script.py, test_site.py and tests/browser/).
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: Chromium's switches for a headless run here: no sandbox (containers), no GPU, and nothing
#: that would reach the network on its own.
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def lab_command(port, *args):
    """The command line of ``course.py lab`` with this Python, without a browser, serving on
    127.0.0.1:``port``, followed by ``args``."""
    return [
        sys.executable,
        str(ROOT / "course.py"),
        "lab",
        "--no-browser",
        "--ip",
        "127.0.0.1",
        "--port",
        str(port),
        *args,
    ]
