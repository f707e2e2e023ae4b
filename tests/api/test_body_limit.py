"""The request body limit: 413 for a body over the limit however it is sent, 408 for a body that stalls."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator

import anyio

from app.api.limits import BodyLimitMiddleware
from tests.api.problems import is_problem
from tests.api.serve import exchange, serve


def _chunks(total: int, size: int = 8192) -> Iterator[bytes]:
    # a generator body: httpx sends it chunked, without Content-Length
    sent = 0
    while sent < total:
        n = min(size, total - sent)
        sent += n
        yield b"x" * n


def test_chunked_body_over_the_limit_is_413(client):
    resp = client.post("/api/scenes", content=_chunks(70_000), headers={"content-type": "application/json"})
    assert "content-length" not in resp.request.headers
    problem = is_problem(resp, 413)
    assert str(64 * 1024) in problem["detail"]


def test_chunked_body_under_the_limit_is_read(client):
    body = json.dumps({"text": "a dog", "seed": 3}).encode()
    resp = client.post("/api/scenes", content=iter([body[:5], body[5:]]), headers={"content-type": "application/json"})
    assert resp.status_code == 201, resp.text
    assert resp.json()["seed"] == 3


def test_declared_length_over_the_limit_is_413(client):
    is_problem(client.post("/api/scenes", content=b"x" * 70_000, headers={"content-type": "application/json"}), 413)


# --------------------------------------------------------------------------- the middleware alone, over ASGI


async def _echo(scope, receive, send) -> None:
    """An app that reads the whole body and answers its length."""
    size = 0
    while True:
        message = await receive()
        size += len(message.get("body", b""))
        if not message.get("more_body", False):
            break
    await send({"type": "http.response.start", "status": 200, "headers": [(b"content-type", b"text/plain")]})
    await send({"type": "http.response.body", "body": str(size).encode()})


def _run(middleware: BodyLimitMiddleware, messages: list[dict | float]) -> list[dict]:
    """Drive the middleware with request messages; a float in ``messages`` is a pause of that many seconds."""
    sent: list[dict] = []
    queue = list(messages)

    async def receive() -> dict:
        while queue and isinstance(queue[0], float):
            await anyio.sleep(queue.pop(0))
        if queue:
            return queue.pop(0)  # type: ignore[return-value]
        await anyio.sleep_forever()
        raise AssertionError

    async def send(message: dict) -> None:
        sent.append(message)

    scope = {"type": "http", "method": "POST", "path": "/", "headers": []}

    async def main() -> None:
        with anyio.fail_after(5):
            await middleware(scope, receive, send)

    anyio.run(main)
    return sent


def _status_and_body(sent: list[dict]) -> tuple[int, bytes, dict[bytes, bytes]]:
    start = next(m for m in sent if m["type"] == "http.response.start")
    body = b"".join(m.get("body", b"") for m in sent if m["type"] == "http.response.body")
    return start["status"], body, dict(start["headers"])


def test_a_stalled_body_is_408():
    mw = BodyLimitMiddleware(_echo, max_bytes=100, read_timeout_s=0.2)
    status, body, headers = _status_and_body(_run(mw, [{"type": "http.request", "body": b"ab", "more_body": True}, 1.0,
                                                       {"type": "http.request", "body": b"cd"}]))
    assert status == 408
    assert headers[b"content-type"] == b"application/problem+json"
    assert headers[b"connection"] == b"close"
    assert json.loads(body)["status"] == 408


def test_a_slow_but_steady_body_is_read_whole():
    mw = BodyLimitMiddleware(_echo, max_bytes=100, read_timeout_s=0.5)
    messages: list[dict | float] = []
    for _ in range(4):
        messages += [{"type": "http.request", "body": b"abc", "more_body": True}, 0.1]
    messages.append({"type": "http.request", "body": b"", "more_body": False})
    status, body, _ = _status_and_body(_run(mw, messages))
    assert (status, body) == (200, b"12")


def test_a_trickled_body_has_an_overall_deadline():
    mw = BodyLimitMiddleware(_echo, max_bytes=10_000, read_timeout_s=0.3, total_timeout_s=0.5)
    messages: list[dict | float] = []
    for _ in range(20):
        messages += [{"type": "http.request", "body": b"a", "more_body": True}, 0.1]
    status, _, _ = _status_and_body(_run(mw, messages))
    assert status == 408


def test_many_small_chunks_over_the_limit_are_413():
    mw = BodyLimitMiddleware(_echo, max_bytes=10, read_timeout_s=1.0)
    status, body, headers = _status_and_body(_run(mw, [{"type": "http.request", "body": b"123456", "more_body": True},
                                                       {"type": "http.request", "body": b"789012", "more_body": True}]))
    assert status == 413 and headers[b"content-type"] == b"application/problem+json"
    assert json.loads(body)["title"] == "Request too large"


def test_a_client_that_leaves_gets_no_answer():
    mw = BodyLimitMiddleware(_echo, max_bytes=10, read_timeout_s=1.0)
    assert _run(mw, [{"type": "http.request", "body": b"1", "more_body": True}, {"type": "http.disconnect"}]) == []


# --------------------------------------------------------------------------- over a real socket


def test_uvicorn_sends_the_408_while_the_body_is_still_open():
    app = BodyLimitMiddleware(_echo, max_bytes=1000, read_timeout_s=0.5)
    with serve(app, lifespan="off") as (_, port):
        started = time.monotonic()
        # three bytes of a chunked body, then nothing; the server closes the connection after the 408
        reply = exchange(port, b"POST / HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n3\r\nabc\r\n")
        waited = time.monotonic() - started
    assert reply.startswith(b"HTTP/1.1 408"), reply
    assert b"application/problem+json" in reply
    assert 0.4 < waited < 3


def test_the_408_is_documented(client):
    responses = client.get("/openapi.json").json()["paths"]["/api/scenes"]["post"]["responses"]
    assert "application/problem+json" in responses["408"]["content"]  # declared like the 413
