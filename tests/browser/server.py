"""JupyterLab for the browser test, started with the README's first command (course.py lab).

The server gets throw-away settings, workspace, runtime and data folders and a known token,
and a person's environment rather than the test suite's (see :class:`Lab`).
"""

from __future__ import annotations

import json
import os
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

from _launch import lab_command

ROOT = Path(__file__).resolve().parents[2]
ARTIFACTS = ROOT / "artifacts" / "browser"
HUB_PREFIX = "/user/student/"  # the URL prefix of one student's server on a JupyterHub
SERVER_START_LIMIT = 240  # seconds, a guard against a hang; course.py may install first

# JupyterLab settings for the run: never save (the committed notebooks keep their outputs),
# every cell stays in the page (no windowing, so the checks and the screenshots see all of
# them), record each cell's run time, and no news or update pop-ups.
LAB_SETTINGS = {
    "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {"autosave": False},
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {
        "windowingMode": "none",
        "recordTiming": True,
    },
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
    "@jupyterlab/apputils-extension/themes.jupyterlab-settings": {"theme": "JupyterLab Light"},
}

# Environment variables the test suite sets for headless runs; a person's kernel has none.
SUITE_ONLY_ENV = (
    "PYVISTA_JUPYTER_BACKEND",
    "PYVISTA_OFF_SCREEN",
    "MPLBACKEND",
    "VTK_DEFAULT_OPENGL_WINDOW",
)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Lab:
    """A JupyterLab server started with course.py, and one Chromium page on it."""

    def __init__(self, tmp: Path):
        self.tmp = tmp
        self.port = free_port()
        self.token = secrets.token_hex(16)
        self.url = f"http://127.0.0.1:{self.port}{HUB_PREFIX.rstrip('/')}"
        self.log_path = ARTIFACTS / "jupyterlab.log"
        settings = tmp / "settings"
        for name, value in LAB_SETTINGS.items():
            path = settings / name
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(value))
        env = {k: v for k, v in os.environ.items() if k not in SUITE_ONLY_ENV}
        env.update(
            # JupyterLab from the environment running these tests, which has the course in it
            # (the test extra contains the course extra): course.py installs nothing
            GEOLAB_VENV=sys.prefix,
            GEOLAB_NO_INSTALL="1",
            JUPYTER_CONFIG_DIR=str(tmp / "config"),
            JUPYTER_RUNTIME_DIR=str(tmp / "runtime"),
            JUPYTER_DATA_DIR=str(tmp / "data"),  # notebook signatures and secrets
            IPYTHONDIR=str(tmp / "ipython"),
            # Served under a prefix as a JupyterHub (and so Binder) serves each student: there
            # the kernel's own ports are closed to the browser, and pyvista, seeing the hub's
            # variable, routes the 3D views through jupyter-server-proxy under the prefix.
            JUPYTERHUB_SERVICE_PREFIX=HUB_PREFIX,
        )
        self.cmd = lab_command(
            self.port,
            "--ServerApp.port_retries=0",
            f"--ServerApp.base_url={HUB_PREFIX}",
            f"--IdentityProvider.token={self.token}",
            f"--LabApp.user_settings_dir={settings}",
            f"--LabApp.workspaces_dir={tmp / 'workspaces'}",
            f"--FileCheckpoints.checkpoint_dir={tmp / 'checkpoints'}",  # not beside lessons
            "--LabApp.expose_app_in_browser=True",  # window.jupyterapp, to drive commands
        )
        self.log = open(self.log_path, "w")
        self.process = subprocess.Popen(
            self.cmd,
            cwd=ROOT,
            env=env,
            stdout=self.log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )

    def wait_until_up(self):
        deadline = time.monotonic() + SERVER_START_LIMIT
        status = f"{self.url}/api/status?token={self.token}"
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(
                    f"course.py lab exited with {self.process.returncode}; see "
                    f"{self.log_path}:\n{self.log_path.read_text()[-3000:]}"
                )
            try:
                with urllib.request.urlopen(status, timeout=2) as response:
                    if response.status == 200:
                        return
            except OSError:
                pass
            time.sleep(0.3)
        raise RuntimeError(
            f"JupyterLab did not answer within {SERVER_START_LIMIT} s; see {self.log_path}"
        )

    def memory_mb(self):
        """Resident memory of JupyterLab and its kernels: what one student costs a hub."""
        try:
            import psutil
        except ImportError:
            return None
        try:
            root = psutil.Process(self.process.pid)
            tree = [root] + root.children(recursive=True)
            return round(sum(p.memory_info().rss for p in tree) / 2**20)
        except psutil.Error:
            return None

    def stop(self):
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGTERM)  # course.py and the jupyter it started
            try:
                self.process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self.log.close()
