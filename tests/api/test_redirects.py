"""No response puts the request's Host header into a Location: a trailing slash is a plain 404."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from fastapi.testclient import TestClient

from app.api import create_app
from app.settings import Settings
from tests.api.fakes import FakePipeline


@pytest.fixture()
def client(tmp_path) -> Iterator[TestClient]:
    app = create_app(Settings(data_dir=tmp_path / "data"), pipeline=FakePipeline())
    with TestClient(app, follow_redirects=False) as c:
        yield c


@pytest.mark.parametrize("path", ["/api/scenes/", "/api/health/", "/docs/", "/openapi.json/", "/static",
                                  "/docs-assets", "/api/library/search/?q=dog"])
@pytest.mark.parametrize("method", ["GET", "POST", "HEAD"])
def test_a_trailing_slash_is_a_404_problem_without_a_location(client, path, method):
    resp = client.request(method, path, headers={"Host": "evil.example"})
    assert "location" not in resp.headers, resp.headers["location"]
    assert resp.status_code == 404
    assert resp.headers["content-type"] == "application/problem+json"


def test_created_scenes_have_a_relative_location(client):
    for query, status in (("", 201), ("?wait=false", 202)):
        resp = client.post(f"/api/scenes{query}", json={"text": "a dog"}, headers={"Host": "evil.example"})
        assert resp.status_code == status
        location = resp.headers["location"]
        assert location.startswith("/api/") and "evil.example" not in location
