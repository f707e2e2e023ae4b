"""Pure ASGI middleware of the HTTP layer: HEAD as GET without the body, plain-text errors as problem+json,
security headers on every response."""

from __future__ import annotations

import base64
import hashlib
import json
import re

import anyio
from starlette.datastructures import MutableHeaders
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.api.headers import CSP, DOCS_CSP, SECURITY_HEADERS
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


_INLINE_SCRIPT = re.compile(rb"<script>(.*?)</script>", re.S)


class SecurityHeadersMiddleware:
    """Add the security headers and a Content-Security-Policy to every response the app makes.

    A header the app already set is kept. For the HTML pages of ``inline_script_paths`` the body is read
    (it is small) and the hash of each inline ``<script>`` goes into script-src, so no 'unsafe-inline' is
    needed and the hash follows the page if FastAPI changes it.
    """

    def __init__(self, app: ASGIApp, inline_script_paths: tuple[str, ...] = ("/docs",)) -> None:
        self.app = app
        self.inline_script_paths = frozenset(inline_script_paths)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        hashing = scope["path"] in self.inline_script_paths
        start: Message | None = None
        body = b""

        async def send_secured(message: Message) -> None:
            nonlocal start, body
            if message["type"] == "http.response.start":
                headers = MutableHeaders(raw=list(message.get("headers", [])))
                for name, value in SECURITY_HEADERS.items():
                    headers.setdefault(name, value)
                message = {**message, "headers": headers.raw}
                if hashing and headers.get("content-type", "").startswith("text/html"):
                    start = message  # held until the body, and so its scripts, are known
                    return
                headers.setdefault("Content-Security-Policy", CSP)
            elif start is not None and message["type"] == "http.response.body":
                body += message.get("body", b"")
                if message.get("more_body", False):
                    return
                headers = MutableHeaders(raw=list(start["headers"]))
                hashes = " ".join(
                    f"'sha256-{base64.b64encode(hashlib.sha256(script).digest()).decode()}'"
                    for script in _INLINE_SCRIPT.findall(body)
                )
                headers.setdefault("Content-Security-Policy", DOCS_CSP.format(hashes=hashes))
                await send({**start, "headers": headers.raw})
                start = None
                message = {**message, "body": body}
            await send(message)

        await self.app(scope, receive, send_secured)
