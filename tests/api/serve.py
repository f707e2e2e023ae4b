"""Any ASGI app on a free loopback port in a thread, for the tests that need real sockets (timeouts, HEAD)."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import uvicorn


@contextmanager
def serve(app, **config) -> Iterator[tuple[uvicorn.Server, int]]:  # noqa: ANN001 - any ASGI app
    """Serve ``app`` with uvicorn on 127.0.0.1; yields (server, port). ``config`` goes to uvicorn.Config."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning", **config))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not server.started:
        if time.monotonic() > deadline or not thread.is_alive():
            raise RuntimeError("the test server did not start")
        time.sleep(0.02)
    try:
        yield server, port
    finally:
        server.should_exit = True
        thread.join(10)


def exchange(port: int, request: bytes, timeout_s: float = 5.0, until: bytes | None = None) -> bytes:
    """Send raw bytes and read until the server closes the connection, or ``until`` has arrived."""
    with socket.create_connection(("127.0.0.1", port), timeout=timeout_s) as conn:
        conn.sendall(request)
        reply = b""
        while chunk := conn.recv(65536):
            reply += chunk
            if until is not None and until in reply:
                break
    return reply
