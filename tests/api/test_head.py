"""HEAD answers like GET, without the body (RFC 9110 section 9.3.2), on every GET route and file."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from contextlib import asynccontextmanager

import pytest
import uvicorn
from fastapi.testclient import TestClient
from starlette.responses import FileResponse

from app.api import create_app
from app.scene.library import EmbeddedLibrary
from app.settings import Settings
from tests.api.fakes import FakePipeline
from tests.api.serve import exchange, serve


def _pipeline() -> FakePipeline:
    pipeline = FakePipeline()
    pipeline.library = EmbeddedLibrary.default()  # the library routes read the real one
    return pipeline


@pytest.fixture()
def client(tmp_path) -> Iterator[TestClient]:
    with TestClient(create_app(Settings(data_dir=tmp_path / "data"), pipeline=_pipeline())) as c:
        yield c


def _paths(client: TestClient) -> list[str]:
    scene = client.post("/api/scenes", json={"text": "a dog"}).json()
    sid = scene["id"]
    asset = next(iter(client.app.state.library.assets))
    return [
        "/", "/docs", "/openapi.json", "/static/app.js", "/docs-assets/swagger-ui.css", "/api/health",
        f"/api/scenes/{sid}", f"/api/scenes/{sid}/revisions", f"/api/scenes/{sid}/revisions/1",
        f"/api/scenes/{sid}/drawing.svg", f"/api/scenes/{sid}/files/program.mod",
        f"/api/scenes/{sid}/revisions/1/scene.png", "/api/library/search?q=dog", f"/api/library/{asset}",
        f"/api/library/{asset}/line", f"/api/library/{asset}/colour",
        # errors answer HEAD like GET too
        "/api/scenes/0123456789abcdef", "/api/scenes/not-an-id", "/api/library/no-such-asset", "/nowhere",
    ]


def test_head_answers_every_get_route_like_get(client):
    for path in _paths(client):
        got, head = client.get(path), client.head(path)
        assert head.status_code == got.status_code, path
        assert dict(head.headers) == dict(got.headers), path
        assert head.content == b"", path


def test_head_of_a_post_only_route_is_405_like_get(client):
    got, head = client.get("/api/scenes"), client.head("/api/scenes")
    assert head.status_code == got.status_code == 405
    assert head.headers["allow"] == got.headers["allow"]


@pytest.fixture()
def live(tmp_path) -> Iterator[tuple[FakePipeline, uvicorn.Server, int]]:
    pipeline = FakePipeline()
    with serve(create_app(Settings(data_dir=tmp_path / "data"), pipeline=pipeline)) as (server, port):
        yield pipeline, server, port


def _tasks_finish(server: uvicorn.Server, within_s: float = 2.0) -> bool:
    deadline = time.monotonic() + within_s
    while server.server_state.tasks:
        if time.monotonic() > deadline:
            return False
        time.sleep(0.02)
    return True


def _create(port: int) -> str:
    reply = exchange(port, b'POST /api/scenes?wait=false HTTP/1.1\r\nHost: t\r\nContent-Type: application/json\r\n'
                           b'Content-Length: 17\r\nConnection: close\r\n\r\n{"text": "a dog"}')
    assert reply.startswith(b"HTTP/1.1 202"), reply
    return json.loads(_split(reply)[1])["id"]


def _split(reply: bytes) -> tuple[bytes, bytes]:
    head, _, body = reply.partition(b"\r\n\r\n")
    return head, body


def test_head_of_a_running_event_stream_returns_the_headers_and_stops(live):
    pipeline, server, port = live
    pipeline.gate.clear()  # the generation does not end while the test runs: a GET of the stream stays open
    try:
        sid = _create(port)
        # a kept-alive connection: only the app itself can end the stream
        reply = exchange(port, f"HEAD /api/scenes/{sid}/events HTTP/1.1\r\nHost: t\r\n\r\n".encode(),
                         timeout_s=3, until=b"\r\n\r\n")
        assert _tasks_finish(server), "the HEAD of the event stream is still running"
    finally:
        pipeline.gate.set()
    head, _ = _split(reply)
    assert head.startswith(b"HTTP/1.1 200") and b"text/event-stream" in head


def test_head_does_not_read_the_file(live, monkeypatch):
    _, _, port = live
    # wait=true: the scene and its files exist when the answer comes
    reply = exchange(port, b'POST /api/scenes HTTP/1.1\r\nHost: t\r\nContent-Type: application/json\r\n'
                           b'Content-Length: 17\r\nConnection: close\r\n\r\n{"text": "a dog"}')
    assert reply.startswith(b"HTTP/1.1 201"), reply
    sid = json.loads(_split(reply)[1])["id"]
    opened = []
    original = FileResponse._open_file

    @asynccontextmanager
    async def tracking(self):  # noqa: ANN001, ANN202
        async with original(self) as file:
            opened.append(self.path)
            yield file

    monkeypatch.setattr(FileResponse, "_open_file", tracking)
    path = f"/api/scenes/{sid}/files/scene.png"
    reply = exchange(port, f"HEAD {path} HTTP/1.1\r\nHost: t\r\nConnection: close\r\n\r\n".encode())
    assert reply.startswith(b"HTTP/1.1 200") and _split(reply)[1] == b""
    assert opened == []
    reply = exchange(port, f"GET {path} HTTP/1.1\r\nHost: t\r\nConnection: close\r\n\r\n".encode())
    assert _split(reply)[1].startswith(b"PNG")
    assert len(opened) == 1  # the tracking does see a GET read the file


def test_head_sends_no_body_over_the_wire(live):
    _, _, port = live
    for path in ("/", "/api/health", "/static/style.css", "/api/scenes/0123456789abcdef"):
        reply = exchange(port, f"HEAD {path} HTTP/1.1\r\nHost: t\r\nConnection: close\r\n\r\n".encode())
        head, body = _split(reply)
        assert head.startswith((b"HTTP/1.1 200", b"HTTP/1.1 404")), (path, head)
        assert b"content-length: " in head.lower(), path
        assert body == b"", path


def test_head_stops_a_stream_that_never_ends_even_without_a_disconnect():
    """An ASGI 2.4 server does not tell a StreamingResponse the response is over: the middleware must stop it."""
    import anyio
    from starlette.responses import StreamingResponse

    from app.api.middleware import HeadAsGetMiddleware

    produced = []

    async def forever():  # noqa: ANN202
        while True:
            produced.append(1)
            yield b"data: tick\n\n"
            await anyio.sleep(0.01)

    async def app(scope, receive, send):  # noqa: ANN001, ANN202
        assert scope["method"] == "GET"
        await StreamingResponse(forever(), media_type="text/event-stream")(scope, receive, send)

    sent = []

    async def receive():  # noqa: ANN202
        await anyio.sleep_forever()

    async def send(message):  # noqa: ANN001, ANN202
        sent.append(message)

    scope = {"type": "http", "method": "HEAD", "path": "/", "headers": [], "asgi": {"spec_version": "2.4"}}

    async def main() -> None:
        with anyio.fail_after(2):
            await HeadAsGetMiddleware(app)(scope, receive, send)

    anyio.run(main)
    assert [m["type"] for m in sent] == ["http.response.start", "http.response.body"]
    assert sent[1] == {"type": "http.response.body", "body": b"", "more_body": False}
    assert len(produced) <= 1  # stopped at its first await
