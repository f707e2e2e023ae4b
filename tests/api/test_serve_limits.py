"""``sketchbot serve`` bounds slow and idle clients: connection limit, keep-alive, header size and header time."""

from __future__ import annotations

import socket
import time

import pytest
import uvicorn
from typer.testing import CliRunner

from app.api.server import h11_with_header_timeout
from app.cli import cli
from tests.api.serve import exchange, serve


def test_serve_passes_the_limits_to_uvicorn(monkeypatch):
    calls = []
    monkeypatch.setattr(uvicorn, "run", lambda app, **kwargs: calls.append((app, kwargs)))
    result = CliRunner().invoke(cli, ["serve", "--port", "8123"])
    assert result.exit_code == 0, result.output
    [(app, kwargs)] = calls
    assert kwargs["limit_concurrency"] == 512  # beyond it uvicorn answers 503
    assert kwargs["timeout_keep_alive"] == 5
    assert kwargs["h11_max_incomplete_event_size"] == 8 * 1024
    assert kwargs["timeout_graceful_shutdown"] == 10
    assert kwargs["http"].header_timeout_s == 10
    config = uvicorn.Config(app, **kwargs)  # every name is one uvicorn knows
    config.load()
    assert config.http_protocol_class is kwargs["http"]


async def _hello(scope, receive, send) -> None:  # noqa: ANN001
    if scope["type"] != "http":
        return
    if scope["path"] == "/slow":
        import anyio

        await anyio.sleep(1.0)
    await send({"type": "http.response.start", "status": 200, "headers": [(b"content-length", b"2")]})
    await send({"type": "http.response.body", "body": b"hi"})


@pytest.fixture()
def port():
    with serve(_hello, lifespan="off", http=h11_with_header_timeout(0.5)) as (_, port):
        yield port


def test_a_request_head_that_stalls_is_cut_off_with_408(port):
    started = time.monotonic()
    reply = exchange(port, b"GET / HTTP/1.1\r\nHost: x\r\n")  # the blank line that ends the head never comes
    assert 0.4 < time.monotonic() - started < 3
    assert reply.startswith(b"HTTP/1.1 408"), reply
    assert b"application/problem+json" in reply and b"connection: close" in reply.lower()


def test_a_head_trickled_byte_by_byte_is_cut_off_too(port):
    started = time.monotonic()
    with socket.create_connection(("127.0.0.1", port), timeout=5) as conn:
        try:
            for byte in b"GET / HTTP/1.1\r\nHost: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\r\n":
                conn.sendall(bytes([byte]))
                time.sleep(0.05)
        except OSError:
            pass  # closed under our feet: that is the point
        reply = conn.recv(4096)
    assert reply.startswith(b"HTTP/1.1 408"), reply
    assert time.monotonic() - started < 3


def test_an_idle_connection_without_a_request_is_closed(port):
    started = time.monotonic()
    reply = exchange(port, b"")
    assert time.monotonic() - started < 3
    assert reply == b"" or reply.startswith(b"HTTP/1.1 408")


def test_keep_alive_and_slow_answers_still_work(port):
    with socket.create_connection(("127.0.0.1", port), timeout=5) as conn:
        for path in ("/", "/slow", "/"):  # /slow takes longer than the head timeout: only the head is timed
            conn.sendall(f"GET {path} HTTP/1.1\r\nHost: x\r\n\r\n".encode())
            reply = b""
            while not reply.endswith(b"hi"):
                reply += conn.recv(4096)
            assert reply.startswith(b"HTTP/1.1 200"), reply
            time.sleep(0.3)  # idle between requests, under the keep-alive and head timeouts
