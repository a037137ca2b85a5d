"""A local Home Assistant REST API stand-in on 127.0.0.1, serving real-shaped responses.

``/api/states`` and ``/api/states/<entity_id>`` with bearer-token auth: 401 with Home Assistant's
body for a wrong or missing token, 404 ``{"message": "Entity not found."}`` for an unknown entity.
``delay`` makes every answer late (for timeouts), ``garbled`` answers bodies that are not JSON.
"""

from __future__ import annotations

import json
import socket
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

__all__ = ["HomeAssistantServer", "state"]


def state(
    entity_id: str,
    value: str,
    attributes: dict[str, Any] | None = None,
    *,
    last_updated: str = "2026-01-05T10:00:00.000000+00:00",
) -> dict[str, Any]:
    """A state object shaped like Home Assistant's."""
    return {
        "entity_id": entity_id,
        "state": value,
        "attributes": dict(attributes or {}),
        "last_changed": last_updated,
        "last_reported": last_updated,
        "last_updated": last_updated,
        "context": {"id": "01HZX0000000000000000000", "parent_id": None, "user_id": None},
    }


class HomeAssistantServer:
    """Serves ``states`` until :meth:`stop`; ``requests`` records (path, authorization)."""

    def __init__(self, token: str) -> None:
        self.token = token
        self.states: dict[str, dict[str, Any]] = {}
        self.delay = 0.0
        self.garbled = False
        self.requests: list[tuple[str, str]] = []
        server = self

        class Handler(BaseHTTPRequestHandler):
            def setup(self) -> None:
                super().setup()
                self.connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

            def log_message(self, format: str, *args: Any) -> None:
                pass  # keep test output clean

            def do_GET(self) -> None:
                auth = self.headers.get("Authorization", "")
                server.requests.append((self.path, auth))
                if server.delay:
                    time.sleep(server.delay)
                if auth != f"Bearer {server.token}":
                    self._send(401, b"401: Unauthorized", "text/plain; charset=utf-8")
                    return
                if server.garbled:
                    self._send(200, b"<html>gateway</html>", "text/html")
                    return
                if self.path == "/api/states":
                    self._json(200, list(server.states.values()))
                elif self.path.startswith("/api/states/"):
                    found = server.states.get(self.path.removeprefix("/api/states/"))
                    if found is None:
                        self._json(404, {"message": "Entity not found."})
                    else:
                        self._json(200, found)
                else:
                    self._json(404, {"message": "Not found"})

            def _json(self, code: int, body: object) -> None:
                self._send(code, json.dumps(body).encode(), "application/json")

            def _send(self, code: int, body: bytes, kind: str) -> None:
                try:
                    self.send_response(code)
                    self.send_header("Content-Type", kind)
                    self.send_header("Content-Length", str(len(body)))
                    self.end_headers()
                    self.wfile.write(body)
                except OSError:
                    pass  # the client gave up (a timeout test): nothing to answer

        self._httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self._httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self._httpd.server_address[1]}"
        self._thread = threading.Thread(
            target=self._httpd.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True
        )

    def start(self) -> HomeAssistantServer:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._httpd.shutdown()
        self._httpd.server_close()
        self._thread.join(timeout=5)
