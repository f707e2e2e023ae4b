"""A real sketchbot server on 127.0.0.1 in a thread, for the tests that talk HTTP to it (browser, schemathesis)."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import uvicorn

from app.api import create_app
from app.settings import Settings


@contextmanager
def live_server(
    data_dir: Path, start_timeout_s: float = 60.0, pipeline: object | None = None, **settings: object
) -> Iterator[str]:
    """Serve the app with its data in ``data_dir`` on a free loopback port; yields the base URL.

    ``pipeline``: a stand-in for the real one; ``settings``: more Settings fields."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    app = create_app(Settings(data_dir=data_dir, **settings), pipeline=pipeline)  # type: ignore[arg-type]
    srv = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + start_timeout_s
    while not srv.started:
        if time.monotonic() > deadline or not thread.is_alive():
            raise RuntimeError("the test server did not start")
        time.sleep(0.05)
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        srv.should_exit = True
        thread.join(10)
