"""uvicorn's h11 protocol with a time limit on the request head, against slow-header ("slowloris") clients.

uvicorn 0.56 with h11 (httptools is not installed) has no such limit: its keep-alive timer runs only between
requests and stops at the first byte of the next one, so a client that opens a connection and sends nothing,
or a header line a minute, holds the connection for ever. Here each connection, and each request after a
response on a kept-alive connection, must deliver its whole head (request line and headers) within
``header_timeout_s``; the body has its own limit in :class:`app.api.limits.BodyLimitMiddleware`.

This subclasses uvicorn's internals (pinned in pyproject.toml); tests/api/test_serve_limits.py covers it.
"""

from __future__ import annotations

import asyncio
import json

import h11
from uvicorn.protocols.http.h11_impl import H11Protocol

from app.api.problems import PROBLEM_JSON

#: Longest time for a request head to arrive.
HEADER_TIMEOUT_S = 10.0


class HeaderTimeoutH11Protocol(H11Protocol):
    header_timeout_s: float = HEADER_TIMEOUT_S
    _head_timer: asyncio.TimerHandle | None = None

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._arm_head_timer()

    def on_response_complete(self) -> None:
        super().on_response_complete()
        self._arm_head_timer()  # the next request on this connection gets its own time

    def connection_lost(self, exc: Exception | None) -> None:
        self._cancel_head_timer()
        super().connection_lost(exc)

    def _arm_head_timer(self) -> None:
        self._cancel_head_timer()
        self._head_timer = self.loop.call_later(self.header_timeout_s, self._head_timed_out)

    def _cancel_head_timer(self) -> None:
        if self._head_timer is not None:
            self._head_timer.cancel()
            self._head_timer = None

    def _head_timed_out(self) -> None:
        self._head_timer = None
        if self.transport.is_closing() or self.conn.their_state is not h11.IDLE:
            return  # the head arrived: the request is being answered, or its body is being read
        if self.cycle is not None and not self.cycle.response_complete:
            return
        if self.conn.trailing_data[0]:  # part of a head: say why the connection ends
            body = json.dumps({
                "type": "about:blank", "title": "Request timeout", "status": 408,
                "detail": f"the request line and headers did not arrive within {self.header_timeout_s:g} s",
            }).encode()
            self.transport.write(
                b"HTTP/1.1 408 Request Timeout\r\ncontent-type: " + PROBLEM_JSON.encode()
                + b"\r\ncontent-length: " + str(len(body)).encode() + b"\r\nconnection: close\r\n\r\n" + body
            )
        self.transport.close()  # nothing at all: close quietly, like an idle keep-alive connection


def h11_with_header_timeout(timeout_s: float = HEADER_TIMEOUT_S) -> type[HeaderTimeoutH11Protocol]:
    """The protocol class to pass as uvicorn's ``http``, with the given head time limit."""
    return type("HeaderTimeoutH11Protocol", (HeaderTimeoutH11Protocol,), {"header_timeout_s": timeout_s})
