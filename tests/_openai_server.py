"""A local server that speaks the OpenAI chat-completions protocol, for the LLM backend's tests.

It runs on 127.0.0.1 in a thread, records every request, and answers from a script: a queue of
replies (JSON content, raw text, an HTTP error status, or a delay past the client's timeout). When
the queue is empty it answers with ``default`` (or a 500 if there is none), so a test that asks for
more calls than it scripted fails visibly.
"""

from __future__ import annotations

import json
import socket
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

__all__ = ["ChatServer", "Reply"]


@dataclass(frozen=True)
class Reply:
    """One scripted answer."""

    content: str = ""
    status: int = 200
    delay: float = 0.0
    """Seconds to wait before answering (past the client's timeout: a timeout)."""
    prompt_tokens: int = 100
    completion_tokens: int = 50

    @classmethod
    def json(cls, payload: Any, **kwargs: Any) -> Reply:
        """A reply whose message content is ``payload`` as JSON."""
        return cls(content=json.dumps(payload), **kwargs)


@dataclass
class Recorded:
    """One request the server received."""

    path: str
    body: dict[str, Any]
    headers: dict[str, str] = field(default_factory=dict)

    @property
    def messages(self) -> list[dict[str, Any]]:
        return list(self.body.get("messages", []))

    @property
    def prompt(self) -> str:
        """Every message's content, joined (for assertions on what the prompt carried)."""
        return "\n".join(str(m.get("content", "")) for m in self.messages)


class _Server(ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True

    def server_bind(self) -> None:
        self.socket.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        super().server_bind()


class ChatServer:
    """Start with :meth:`start`, stop with :meth:`stop`; script replies with :meth:`script`."""

    def __init__(self) -> None:
        self.requests: list[Recorded] = []
        self.default: Reply | None = None
        self.responder: Callable[[dict[str, Any]], Reply] | None = None
        """When set, answers every request the queue does not (given the request body)."""
        self._queue: deque[Reply] = deque()
        self._lock = threading.Lock()
        self._server: _Server | None = None
        self._thread: threading.Thread | None = None

    # ------------------------------------------------------------------ lifecycle

    def start(self) -> ChatServer:
        owner = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, format: str, *args: Any) -> None:
                return

            def setup(self) -> None:
                super().setup()
                self.connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

            def do_POST(self) -> None:
                length = int(self.headers.get("Content-Length", "0"))
                raw = self.rfile.read(length)
                try:
                    body = json.loads(raw or b"{}")
                except json.JSONDecodeError:
                    body = {"_raw": raw.decode("utf-8", "replace")}
                owner._answer(self, body)

        self._server = _Server(("127.0.0.1", 0), Handler)
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        if self._server is not None:
            self._server.shutdown()
            self._server.server_close()
        if self._thread is not None:
            self._thread.join(timeout=5)
        self._server = None
        self._thread = None

    @property
    def url(self) -> str:
        """The ``api_base`` to give the client (``http://127.0.0.1:PORT/v1``)."""
        assert self._server is not None, "server not started"
        return f"http://127.0.0.1:{self._server.server_address[1]}/v1"

    # ------------------------------------------------------------------ script

    def script(self, *replies: Reply) -> None:
        """Replace the queue of replies, drop any responder, and forget earlier requests."""
        with self._lock:
            self._queue = deque(replies)
            self.responder = None
            self.requests = []

    def pending(self) -> int:
        """Scripted replies not yet used."""
        with self._lock:
            return len(self._queue)

    def _next(self, body: dict[str, Any]) -> Reply:
        with self._lock:
            if self._queue:
                return self._queue.popleft()
        if self.responder is not None:
            return self.responder(body)
        return self.default or Reply(status=500, content="no reply scripted")

    def _answer(self, handler: BaseHTTPRequestHandler, body: dict[str, Any]) -> None:
        with self._lock:
            self.requests.append(
                Recorded(path=handler.path, body=body, headers=dict(handler.headers.items()))
            )
        reply = self._next(body)
        if reply.delay:
            time.sleep(reply.delay)
        if reply.status != 200:
            payload: dict[str, Any] = {
                "error": {"message": reply.content or "error", "type": "server_error"}
            }
        else:
            payload = {
                "id": f"chatcmpl-{len(self.requests)}",
                "object": "chat.completion",
                "created": int(time.time()),
                "model": body.get("model", "test-model"),
                "choices": [
                    {
                        "index": 0,
                        "message": {"role": "assistant", "content": reply.content},
                        "finish_reason": "stop",
                    }
                ],
                "usage": {
                    "prompt_tokens": reply.prompt_tokens,
                    "completion_tokens": reply.completion_tokens,
                    "total_tokens": reply.prompt_tokens + reply.completion_tokens,
                },
            }
        data = json.dumps(payload).encode()
        try:
            handler.send_response(reply.status)
            handler.send_header("Content-Type", "application/json")
            handler.send_header("Content-Length", str(len(data)))
            # One request per connection: no idle keep-alive socket outlives a test.
            handler.send_header("Connection", "close")
            handler.close_connection = True
            if reply.status == 429:
                handler.send_header("Retry-After", "0")
            handler.end_headers()
            handler.wfile.write(data)
            handler.wfile.flush()
        except (BrokenPipeError, ConnectionResetError):  # the client gave up (a timeout)
            pass
