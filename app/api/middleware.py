"""Pure ASGI middleware of the HTTP layer: HEAD as GET without the body."""

from __future__ import annotations

import anyio
from starlette.types import ASGIApp, Message, Receive, Scope, Send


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
