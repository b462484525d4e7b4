"""A Jupyter server extension: TCP_NODELAY on kernel websockets.

jupyter_server never sets TCP_NODELAY on the kernel's websocket, so Nagle's algorithm holds a
small message back until the previous one is acknowledged, and with delayed ACKs that is tens of
milliseconds (issue 18 measured a slider's round trip at 48 ms without it, 5.6 ms with it). A drag
in :class:`geolab.viz.view3d.View3D` is a stream of small messages, so it feels that delay on
every update. Tornado's ``WebSocketHandler.set_nodelay(True)`` turns the algorithm off for one
connection; this extension calls it as each kernel websocket opens.

The round trip with and without it is measured in the browser by
``tests/test_browser_view3d.py`` and ``benchmarks/bench_view3d.py --browser``; the text that offers
the change to jupyter_server (``KernelWebsocketHandler.open`` in
``jupyter_server/services/kernels/websocket.py`` would call ``set_nodelay(True)``) is in
``js/README.md``.

Enable it with ``--ServerApp.jpserver_extensions geolab.viz.view3d.nodelay=True`` (``course.py
lab`` does), or in a server's configuration::

    c.ServerApp.jpserver_extensions = {"geolab.viz.view3d.nodelay": True}
"""

from __future__ import annotations

import functools
import logging
import os

__all__ = ["patch_handler", "set_nodelay"]

_MARK = "_geolab_nodelay"
#: ``GEOLAB_TCP_NODELAY=0`` in the server's environment leaves the socket option alone (the
#: browser test and the benchmark measure the round trip both ways).
OFF_VARIABLE = "GEOLAB_TCP_NODELAY"
log = logging.getLogger(__name__)


def set_nodelay(handler):
    """Turn Nagle's algorithm off on one websocket handler's connection; True if it was done."""
    try:
        handler.set_nodelay(True)
    except Exception as exc:  # no stream yet, or a transport without the option: carry on
        log.debug("TCP_NODELAY not set on %r: %s", handler, exc)
        return False
    return True


def patch_handler(handler_class):
    """Wrap ``handler_class.open`` so that it sets TCP_NODELAY first; False if already done."""
    original = handler_class.open
    if getattr(original, _MARK, False):
        return False

    @functools.wraps(original)
    def open(self, *args, **kwargs):
        set_nodelay(self)
        return original(self, *args, **kwargs)

    setattr(open, _MARK, True)
    handler_class.open = open
    return True


def _jupyter_server_extension_points():
    return [{"module": "geolab.viz.view3d.nodelay"}]


def _load_jupyter_server_extension(serverapp):
    from jupyter_server.services.kernels.websocket import KernelWebsocketHandler

    if os.environ.get(OFF_VARIABLE, "") == "0":  # for measuring the round trip without it
        serverapp.log.info(
            "geolab: TCP_NODELAY on kernel websockets (disabled by %s=0)", OFF_VARIABLE
        )
        return
    patched = patch_handler(KernelWebsocketHandler)
    serverapp.log.info(
        "geolab: TCP_NODELAY on kernel websockets (%s)", "enabled" if patched else "already enabled"
    )
