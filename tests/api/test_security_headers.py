"""Every response carries the security headers; the page's CSP allows no inline script or style."""

from __future__ import annotations

import base64
import hashlib
import re

from fastapi.testclient import TestClient

from app.api import create_app
from app.settings import Settings
from tests.api.fakes import FakePipeline

HEADERS = {"x-content-type-options": "nosniff", "x-frame-options": "DENY", "referrer-policy": "no-referrer"}



def _directives(csp: str) -> dict[str, list[str]]:
    out = {}
    for part in csp.split(";"):
        name, *values = part.split()
        out[name] = values
    return out


def _check(resp) -> dict[str, list[str]]:
    for name, value in HEADERS.items():
        assert resp.headers.get(name) == value, (resp.request.url, name)
    csp = _directives(resp.headers["content-security-policy"])
    assert csp["frame-ancestors"] == ["'none'"] and csp["object-src"] == ["'none'"]
    assert csp["default-src"] == ["'self'"]
    return csp


def test_every_kind_of_response_has_the_headers(client):
    scene = client.post("/api/scenes", json={"text": "a dog"})
    _check(scene)
    sid = scene.json()["id"]
    for path in ["/", "/static/app.js", "/static/style.css", "/api/health", f"/api/scenes/{sid}",
                 f"/api/scenes/{sid}/drawing.svg", f"/api/scenes/{sid}/files/program.mod", "/openapi.json",
                 "/docs-assets/swagger-ui.css", "/api/scenes/0123456789abcdef", "/api/scenes/bad", "/nowhere"]:
        _check(client.get(path))
        _check(client.head(path))
    _check(client.put("/api/health"))  # 405
    _check(client.post("/api/scenes", content=b"x" * 70_000))  # 413 from the body limit
    _check(client.get(f"/api/scenes/{sid}/drawing.svg", headers={"Range": "bytes=99999-"}))  # 416


def test_the_page_allows_no_inline_code(client):
    csp = _check(client.get("/"))
    for directive in ("script-src", "style-src", "img-src", "connect-src"):
        assert csp[directive] == ["'self'"], directive
    assert "unsafe" not in client.get("/").headers["content-security-policy"]


def test_the_docs_allow_exactly_their_inline_script(client):
    page = client.get("/docs")
    csp = _check(page)
    scripts = re.findall(r"<script>(.*?)</script>", page.text, flags=re.S)
    assert len(scripts) == 1
    digest = base64.b64encode(hashlib.sha256(scripts[0].encode()).digest()).decode()
    assert csp["script-src"] == ["'self'", f"'sha256-{digest}'"]
    assert "'unsafe-inline'" not in csp["script-src"] and "'unsafe-eval'" not in csp["script-src"]
    assert "data:" in csp["img-src"]  # swagger-ui.css draws its icons from data: URLs
    head = client.head("/docs")
    assert head.headers["content-security-policy"] == page.headers["content-security-policy"]


def test_a_header_the_app_sets_itself_is_kept(client):
    from starlette.responses import PlainTextResponse

    from app.api.middleware import SecurityHeadersMiddleware

    async def app(scope, receive, send):  # noqa: ANN001, ANN202
        await PlainTextResponse("x", headers={"X-Frame-Options": "SAMEORIGIN"})(scope, receive, send)

    resp = TestClient(SecurityHeadersMiddleware(app)).get("/")  # no lifespan: the app answers only HTTP
    assert resp.headers["x-frame-options"] == "SAMEORIGIN"
    assert resp.headers["x-content-type-options"] == "nosniff"


def test_an_internal_error_has_the_headers_too(tmp_path):
    class Broken(FakePipeline):
        def create(self, text, seed=0, progress=None):  # noqa: ANN001, ANN201
            raise RuntimeError("a bug")

    app = create_app(Settings(data_dir=tmp_path / "data"), pipeline=Broken())
    with TestClient(app, raise_server_exceptions=False) as c:
        resp = c.post("/api/scenes", json={"text": "a dog"})
    assert resp.status_code == 500 and resp.headers["content-type"] == "application/problem+json"
    _check(resp)
