"""The one check that an answer is an RFC 9457 problem."""

from __future__ import annotations

from typing import Any


def is_problem(resp: Any, status: int) -> dict[str, Any]:
    """Assert ``resp`` is an application/problem+json answer with ``status``; its body."""
    assert resp.status_code == status, resp.text
    assert resp.headers["content-type"].startswith("application/problem+json")
    body = resp.json()
    assert body["status"] == status and body["title"] and body["detail"]
    return body
