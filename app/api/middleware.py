"""Pure ASGI middleware of the HTTP layer: HEAD as GET without the body, plain-text errors as problem+json."""

from __future__ import annotations

import json

import anyio
from starlette.datastructures import MutableHeaders
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.api.problems import PROBLEM_JSON, title_for

#: The most of a plain-text error body kept as the problem's detail.
_MAX_DETAIL = 500


class HeadAsGetMiddleware:
    """Answer HEAD as the same request with GET would be answered, without the body (RFC 9110 section 9.3.2).

    FastAPI routes declared with ``@router.get`` answer only GET, so HEAD got 405. Here the app sees a GET; its
    response start (status and headers: Content-Length, ETag, ...) goes to the client, then an empty end of
    body, and the app is cancelled: a file is not read and an event stream, which may never end, is not run.
    """

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] != "HEAD":
            await self.app(scope, receive, send)
            return
        # a copy: the server keeps its own scope, which must still say HEAD so it sends no body itself
        get_scope = {**scope, "method": "GET"}
        done = False
        with anyio.CancelScope() as app_scope:

            async def send_head(message: Message) -> None:
                nonlocal done
                if done:
                    return
                if message["type"] == "http.response.start":
                    await send(message)
                    await send({"type": "http.response.body", "body": b"", "more_body": False})
                    done = True
                    app_scope.cancel()  # takes effect at the app's next await

            await self.app(get_scope, receive, send_head)


class PlainErrorsAsProblemsMiddleware:
    """Turn the plain-text error responses Starlette makes by itself into problem+json.

    ``FileResponse`` (downloads and static files) answers a Range it cannot serve with a text/plain 416 and a
    malformed Range with a text/plain 400, without raising anything the exception handlers could catch. Any
    error response that is not JSON already is rewritten here: the title from its status, the detail from its
    text (or a description of the status), every other header (Content-Range, Allow, ...) kept.
    """

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        start: Message | None = None
        text = b""

        async def send_problem(message: Message) -> None:
            nonlocal start, text
            if message["type"] == "http.response.start":
                content_type = MutableHeaders(raw=list(message.get("headers", []))).get("content-type", "")
                if message["status"] >= 400 and (not content_type or content_type.startswith("text/plain")):
                    start = message  # held until the body is known
                    return
            elif start is not None and message["type"] == "http.response.body":
                if len(text) <= _MAX_DETAIL:
                    text += message.get("body", b"")[: _MAX_DETAIL + 1]
                if message.get("more_body", False):
                    return
                await self._send(send, start, text)
                start = None
                return
            await send(message)

        await self.app(scope, receive, send_problem)

    @staticmethod
    async def _send(send: Send, start: Message, text: bytes) -> None:
        status = start["status"]
        headers = MutableHeaders(raw=list(start.get("headers", [])))
        detail = text.decode("utf-8", "replace").strip()[:_MAX_DETAIL]
        if status == 416:
            size = headers.get("content-range", "").rpartition("/")[2]
            detail = f"the requested range is outside the file ({size} bytes)" if size.isdigit() else detail
        body = json.dumps({"type": "about:blank", "title": title_for(status), "status": status,
                           "detail": detail or title_for(status).lower()}).encode()
        headers["content-type"] = PROBLEM_JSON
        headers["content-length"] = str(len(body))
        await send({"type": "http.response.start", "status": status, "headers": headers.raw})
        await send({"type": "http.response.body", "body": body})
