"""Range requests on downloads and static files: a Range that cannot be served is a problem+json error."""

from __future__ import annotations

import pytest

from tests.api.problems import is_problem


@pytest.fixture()
def download(client) -> str:
    return client.post("/api/scenes", json={"text": "a dog"}).json()["links"]["program.mod"]


def _problem(resp, status: int) -> dict:
    body = is_problem(resp, status)
    assert int(resp.headers["content-length"]) == len(resp.content)  # rewritten, so the length must follow
    return body


def test_a_range_past_the_end_is_416_problem_json(client, download):
    size = len(client.get(download).content)
    resp = client.get(download, headers={"Range": f"bytes={size + 10}-"})
    problem = _problem(resp, 416)
    assert problem["title"] == "Range not satisfiable"
    assert resp.headers["content-range"] == f"bytes */{size}"
    assert str(size) in problem["detail"]


def test_a_range_past_the_end_of_a_static_file_is_416_problem_json(client):
    resp = client.get("/static/app.js", headers={"Range": "bytes=99999999-"})
    _problem(resp, 416)
    assert resp.headers["content-range"].startswith("bytes */")


def test_head_with_a_bad_range_is_416_like_get(client, download):
    got = client.get(download, headers={"Range": "bytes=99999-"})
    head = client.head(download, headers={"Range": "bytes=99999-"})
    assert head.status_code == 416 and dict(head.headers) == dict(got.headers)


@pytest.mark.parametrize("value", ["bytes=5-2", "items=0-1", "bytes", "bytes=-"])
def test_a_malformed_range_is_400_problem_json(client, download, value):
    problem = _problem(client.get(download, headers={"Range": value}), 400)
    assert problem["title"] == "Bad request"
    assert "range" in problem["detail"].lower()


def test_a_good_range_is_still_served(client, download):
    whole = client.get(download).content
    part = client.get(download, headers={"Range": "bytes=1-3"})
    assert part.status_code == 206 and part.content == whole[1:4]
    assert part.headers["content-range"] == f"bytes 1-3/{len(whole)}"
