"""Request body limit as pure ASGI middleware: 413 for a body over the limit, 408 for a body that stalls.

The body is read here, up to the limit, before the app sees the request, and then replayed to it. Bodies are
small (64 KiB at most, but for the upload paths given in ``path_limits``: a tactile recording, 32 MB by
default), so holding one in memory costs little, and it is the only way to answer a chunked
body (no Content-Length) over the limit with a 413: an exception raised inside ``receive`` while FastAPI reads
the body would be turned into a 400 "error parsing the body".
"""

from __future__ import annotations

import json
import time

import anyio
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.api.problems import PROBLEM_JSON, title_for

#: Longest wait for the next piece of a body: a client that sends nothing for this long gets 408.
BODY_READ_TIMEOUT_S = 30.0
#: Longest time to receive a whole body, so a client cannot trickle one byte per chunk timeout for days.
BODY_TOTAL_TIMEOUT_S = 60.0


class BodyLimitMiddleware:
    def __init__(
        self,
        app: ASGIApp,
        max_bytes: int,
        read_timeout_s: float = BODY_READ_TIMEOUT_S,
        total_timeout_s: float = BODY_TOTAL_TIMEOUT_S,
        path_limits: dict[str, int] | None = None,
    ) -> None:
        self.app = app
        self.max_bytes = max_bytes
        # Paths that take an upload (a tactile recording) and their own, larger, limit.
        self.path_limits = dict(path_limits or {})
        self.read_timeout_s = read_timeout_s
        self.total_timeout_s = total_timeout_s

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        limit = self.path_limits.get(scope.get("path", ""), self.max_bytes)
        for name, value in scope.get("headers", []):
            if name == b"content-length" and value.isdigit() and int(value) > limit:
                await self._refuse(send, 413, limit)  # refused before a byte of the body is read
                return
        chunks: list[bytes] = []
        size = 0
        deadline = time.monotonic() + self.total_timeout_s
        while True:
            wait = min(self.read_timeout_s, max(0.0, deadline - time.monotonic()))
            message: Message | None = None
            with anyio.move_on_after(wait):
                message = await receive()
            if message is None:
                await self._refuse(send, 408)
                return
            if message["type"] == "http.disconnect":
                return  # the client left: there is nobody to answer
            body = message.get("body", b"")
            size += len(body)
            if size > limit:
                await self._refuse(send, 413, limit)
                return
            chunks.append(body)
            if not message.get("more_body", False):
                break

        whole: Message | None = {"type": "http.request", "body": b"".join(chunks), "more_body": False}

        async def replay() -> Message:
            nonlocal whole
            if whole is not None:
                message, whole = whole, None
                return message
            # after the body, the next message is the disconnect that streaming responses listen for
            return await receive()

        await self.app(scope, replay, send)

    async def _refuse(self, send: Send, status: int, limit: int | None = None) -> None:
        if status == 413:
            detail = f"the request body is over the limit of {limit or self.max_bytes} bytes"
        else:
            detail = (f"the request body did not arrive in time: at most {self.read_timeout_s:g} s between parts "
                      f"and {self.total_timeout_s:g} s in all")
        body = json.dumps({"type": "about:blank", "title": title_for(status), "status": status,
                           "detail": detail}).encode()
        headers = [
            (b"content-type", PROBLEM_JSON.encode()),
            (b"content-length", str(len(body)).encode()),
            # the rest of the body may still be on its way: close rather than read it as the next request
            (b"connection", b"close"),
        ]
        await send({"type": "http.response.start", "status": status, "headers": headers})
        await send({"type": "http.response.body", "body": body})
