"""A small client of a Jupyter server's REST and kernel APIs, for tests that drive a running
server the way JupyterLab does: the contents API for files, the kernels API to start kernels,
and the kernel's websocket (Jupyter's JSON message protocol) to run code in them.

Standard library plus tornado (a dependency of jupyter_server), so it works on any server:
a plain ``jupyter lab`` (tests/test_course_script.py) or a student's server behind a
JupyterHub (tests/test_hub.py).
"""

import json
import urllib.request
import uuid

from tornado import ioloop
from tornado.httpclient import HTTPRequest
from tornado.websocket import websocket_connect


class Server:
    """A Jupyter server at ``url`` (ending in ``/``), reached with an API ``token``."""

    def __init__(self, url, token, timeout=60):
        self.url = url if url.endswith("/") else url + "/"
        self.token = token
        self.timeout = timeout

    def request(self, method, path, body=None, timeout=None):
        """``method path`` with a JSON body; the decoded JSON reply (None if empty)."""
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(
            self.url + path,
            data=data,
            method=method,
            headers={"Authorization": "token " + self.token, "Content-Type": "application/json"},
        )
        with urllib.request.urlopen(req, timeout=timeout or self.timeout) as reply:
            text = reply.read().decode()
        return json.loads(text) if text.strip() else None

    def get_text(self, path, timeout=None):
        req = urllib.request.Request(
            self.url + path, headers={"Authorization": "token " + self.token}
        )
        with urllib.request.urlopen(req, timeout=timeout or self.timeout) as reply:
            return reply.status, reply.read().decode()

    # -- contents --------------------------------------------------------------------------
    def read_notebook(self, path):
        return self.request("GET", "api/contents/" + path + "?content=1")["content"]

    def write_notebook(self, path, nb):
        self.request(
            "PUT", "api/contents/" + path, {"type": "notebook", "format": "json", "content": nb}
        )

    # -- kernels ---------------------------------------------------------------------------
    def kernels(self):
        return self.request("GET", "api/kernels")

    def start_kernel(self, path=""):
        """A new python3 kernel (through a session on ``path``, as JupyterLab opens one)."""
        session = self.request(
            "POST",
            "api/sessions",
            {
                "path": path,
                "name": path.rsplit("/", 1)[-1],
                "type": "notebook",
                "kernel": {"name": "python3"},
            },
        )
        return session["kernel"]["id"]

    def run(self, kernel_id, sources, timeout=180):
        """Run each source in the kernel, in order, over its websocket; the replies' outputs.

        Returns a list, per source, of ``(status, stream text)``; stops at the first error and
        raises AssertionError with the kernel's traceback.
        """
        return ioloop.IOLoop().run_sync(lambda: self._run(kernel_id, sources), timeout=timeout)

    async def _run(self, kernel_id, sources):
        session = uuid.uuid4().hex
        ws_url = (
            self.url.replace("http", "ws", 1)
            + f"api/kernels/{kernel_id}/channels?session_id={session}"
        )
        conn = await websocket_connect(
            # tornado's default 20 s is too short for five servers starting kernels at once on
            # 2 cores (a CI rehearsal timed out here)
            HTTPRequest(
                ws_url,
                headers={"Authorization": "token " + self.token},
                connect_timeout=120,
                request_timeout=120,
            )
        )
        results = []
        try:
            for source in sources:
                msg_id = uuid.uuid4().hex
                conn.write_message(
                    json.dumps(
                        {
                            "header": {
                                "msg_id": msg_id,
                                "msg_type": "execute_request",
                                "username": "rehearsal",
                                "session": session,
                                "version": "5.3",
                                "date": "",
                            },
                            "parent_header": {},
                            "metadata": {},
                            "channel": "shell",
                            "content": {
                                "code": source,
                                "silent": False,
                                "store_history": True,
                                "user_expressions": {},
                                "allow_stdin": False,
                                "stop_on_error": True,
                            },
                        }
                    )
                )
                text, status, idle = [], None, False
                while status is None or not idle:
                    raw = await conn.read_message()
                    if raw is None:
                        raise AssertionError("the kernel's websocket closed")
                    if isinstance(raw, bytes):
                        continue  # binary buffers: not used by these cells' replies
                    msg = json.loads(raw)
                    if msg.get("parent_header", {}).get("msg_id") != msg_id:
                        continue
                    kind = msg["header"]["msg_type"]
                    if kind == "stream":
                        text.append(msg["content"]["text"])
                    elif kind == "error":
                        raise AssertionError("\n".join(msg["content"]["traceback"]))
                    elif kind == "execute_reply":
                        status = msg["content"]["status"]
                    elif kind == "status" and msg["content"]["execution_state"] == "idle":
                        idle = True
                results.append((status, "".join(text)))
        finally:
            conn.close()
        return results


def code_cells(nb, count):
    """The sources of the first ``count`` code cells of a notebook (a JSON dict)."""
    cells = [c for c in nb["cells"] if c["cell_type"] == "code"]
    return [
        "".join(c["source"]) if isinstance(c["source"], list) else c["source"]
        for c in cells[:count]
    ]
