# The JupyterHub configuration of a geolab class (README, "For instructors").
#
#     jupyterhub -f hub/jupyterhub_config.py
#
# tests/test_hub.py runs a class rehearsal on this very file: it loads it first, then changes
# only what a test must (ports, folders, a dummy login, and short timeouts so that culling
# happens within the test, through the GEOLAB_*_CULL_* variables read below: see that
# file). A Zero to JupyterHub deployment sets the same values in its chart (README); the
# numbers below are the ones to copy.
#
# What it sets:
# * memory: a guarantee and a limit per student, from the measured figures (README, "Memory");
#   the local spawner cannot enforce a limit, but it passes it on (MEM_LIMIT), and
#   jupyter-resource-usage shows each student their use against it in JupyterLab's status bar;
# * kernel culling in every student's server (hub/singleuser/jupyter_server_config.py): a
#   kernel idle for 20 minutes is shut down, connected or not;
# * server culling by jupyterhub-idle-culler: a server idle for an hour is stopped (its
#   files stay in the student's home directory);
# * each student's server starts in JupyterLab, with the student-mode settings of
#   hub/singleuser (no nbgrader instructor tools, no news prompt, no update toast).
import os
import sys
from pathlib import Path

c = get_config()  # noqa: F821 (JupyterHub's config loader defines it)

HERE = Path(__file__).resolve().parent

#: Memory per student, measured (README, "Memory on a hub"): the guarantee covers JupyterLab
#: and two open lessons; the limit covers every lesson of the course open at once.
MEM_GUARANTEE = "1G"
MEM_LIMIT = "3G"


def _seconds(name, default):
    """A culling time in seconds: ``default``, unless the environment variable says otherwise
    (the rehearsal shortens them all so that culling happens within the test)."""
    return int(os.environ.get(name, default))


#: Kernel culling, in each student's server (read by hub/singleuser/jupyter_server_config.py).
KERNEL_CULL_IDLE_TIMEOUT = _seconds("GEOLAB_KERNEL_CULL_IDLE_TIMEOUT", 1200)
KERNEL_CULL_INTERVAL = _seconds("GEOLAB_KERNEL_CULL_INTERVAL", 120)

#: Server culling, by the hub's idle-culler service.
SERVER_CULL_TIMEOUT = _seconds("GEOLAB_SERVER_CULL_TIMEOUT", 3600)
SERVER_CULL_EVERY = _seconds("GEOLAB_SERVER_CULL_EVERY", 300)

c.JupyterHub.ip = "127.0.0.1"
c.JupyterHub.port = 8000

c.Spawner.mem_guarantee = MEM_GUARANTEE
c.Spawner.mem_limit = MEM_LIMIT
c.Spawner.default_url = "/lab"
# the single-user settings travel as config folders on the spawned server's
# JUPYTER_CONFIG_PATH: hub/singleuser (kernel culling, resource display), hub/student (the
# students' JupyterLab, as `python3 course.py lab` opens it) and hub/server (geolab's server
# extensions: TCP_NODELAY, saved notebooks keep their pictures); the culling times go with them
c.Spawner.environment = {
    "JUPYTER_CONFIG_PATH": os.pathsep.join(
        [str(HERE / "singleuser"), str(HERE / "student"), str(HERE / "server")]
    ),
    "GEOLAB_KERNEL_CULL_IDLE_TIMEOUT": str(KERNEL_CULL_IDLE_TIMEOUT),
    "GEOLAB_KERNEL_CULL_INTERVAL": str(KERNEL_CULL_INTERVAL),
}

c.JupyterHub.load_roles = [
    {
        "name": "idle-culler",
        "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
        "services": ["idle-culler"],
    }
]
c.JupyterHub.services = [
    {
        "name": "idle-culler",
        "command": [
            sys.executable,
            "-m",
            "jupyterhub_idle_culler",
            f"--timeout={SERVER_CULL_TIMEOUT}",
            f"--cull-every={SERVER_CULL_EVERY}",
        ],
    }
]
