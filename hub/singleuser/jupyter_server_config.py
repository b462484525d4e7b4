# Each student's server on the hub (hub/jupyterhub_config.py puts this folder on the spawned
# server's JUPYTER_CONFIG_PATH, before hub/student, the students' JupyterLab settings).
#
# Kernel culling: jupyter_server leaves every kernel running until it is shut down, so a
# student who opens lesson after lesson holds all their kernels' memory (lesson 7's alone is
# about 1 GB). A kernel idle for KERNEL_CULL_IDLE_TIMEOUT seconds (20 minutes, the hub's
# configuration) is shut down, even if a browser tab is still connected to it; the notebook
# stays open and its outputs stay, only the kernel's variables are lost (Kernel > Restart and
# Run All brings them back). The times come from the hub's configuration, through the
# environment, so that they are written in one place.
import os

c = get_config()  # noqa: F821 (Jupyter's config loader defines it)

c.MappingKernelManager.cull_idle_timeout = int(
    os.environ.get("GEOLAB_KERNEL_CULL_IDLE_TIMEOUT", 1200)
)
c.MappingKernelManager.cull_interval = int(os.environ.get("GEOLAB_KERNEL_CULL_INTERVAL", 120))
c.MappingKernelManager.cull_connected = True
# a kernel that is busy (a long computation) is not idle, and is not culled
c.MappingKernelManager.cull_busy = False

# jupyter-resource-usage: the memory of the student's server and kernels in JupyterLab's
# status bar, against the limit the hub passes as MEM_LIMIT (the spawner's mem_limit), and
# turning red when within 10% of it
c.ResourceUseDisplay.mem_warning_threshold = 0.1
c.ResourceUseDisplay.track_cpu_percent = False
