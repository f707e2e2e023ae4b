"""Every error the API returns is ``application/problem+json`` (RFC 9457)."""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from app.api.headers import CSP, SECURITY_HEADERS
from app.errors import SketchbotError

PROBLEM_JSON = "application/problem+json"
log = logging.getLogger("sketchbot.api")

#: Titles of the statuses the HTTP layer itself answers (not the ones a SketchbotError names).
TITLES = {400: "Bad request", 404: "Not found", 405: "Method not allowed", 408: "Request timeout",
          413: "Request too large", 416: "Range not satisfiable"}


def title_for(status: int) -> str:
    return TITLES.get(status, "Error")


def problem_response(
    status: int, title: str, detail: str, headers: dict[str, str] | None = None, **extra: Any
) -> JSONResponse:
    body = {"type": "about:blank", "title": title, "status": status, "detail": detail, **extra}
    return JSONResponse(body, status_code=status, media_type=PROBLEM_JSON, headers=headers)


def _describe_validation(exc: RequestValidationError) -> tuple[str, list[dict[str, Any]]]:
    errors = []
    parts = []
    for err in exc.errors():
        loc = [str(p) for p in err.get("loc", ()) if p not in ("body", "query", "path")]
        where = ".".join(loc) or "body"
        msg = err.get("msg", "invalid")
        if err.get("type") == "json_invalid":
            msg = "the request body is not valid JSON"
        parts.append(f"{where}: {msg}")
        errors.append({"field": where, "message": msg})
    return "; ".join(parts) or "invalid request", errors


def install(app: FastAPI) -> None:
    @app.exception_handler(SketchbotError)
    async def _sketchbot_error(_: Request, exc: SketchbotError) -> JSONResponse:
        retry_after = getattr(exc, "retry_after_s", None)  # 429 and 503 say when to come back
        headers = {"Retry-After": str(retry_after)} if retry_after is not None else None
        return problem_response(exc.status, exc.title, exc.detail, headers, **exc.extra)

    @app.exception_handler(RequestValidationError)
    async def _validation_error(_: Request, exc: RequestValidationError) -> JSONResponse:
        detail, errors = _describe_validation(exc)
        return problem_response(422, "Invalid input", detail, errors=errors)

    @app.exception_handler(StarletteHTTPException)
    async def _http_error(_: Request, exc: StarletteHTTPException) -> JSONResponse:
        detail = exc.detail if isinstance(exc.detail, str) else "request failed"
        return problem_response(exc.status_code, title_for(exc.status_code), detail, dict(exc.headers or {}))

    @app.exception_handler(Exception)
    async def _internal_error(_: Request, exc: Exception) -> JSONResponse:
        log.exception("internal error", exc_info=exc)
        # Starlette sends this from outside every middleware, so the security headers are added here
        return problem_response(500, "Internal error", "the server failed to handle this request; it has been logged",
                                {**SECURITY_HEADERS, "Content-Security-Policy": CSP})
