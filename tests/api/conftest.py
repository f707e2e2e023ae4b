"""Clients of the app over the stand-in pipeline, and over the real one, shared by the API tests."""

from __future__ import annotations

from collections.abc import Callable, Iterator

import pytest
from fastapi.testclient import TestClient

from app.api import create_app
from app.settings import Settings
from tests.api.fakes import FakePipeline


@pytest.fixture()
def make_client(tmp_path) -> Iterator[Callable[..., TestClient]]:
    """make(pipeline=None, data_dir=None, **settings): a started client; all are closed after the test."""
    clients: list[TestClient] = []

    def make(pipeline=None, data_dir=None, **settings) -> TestClient:
        app = create_app(Settings(data_dir=data_dir or tmp_path / "data", **settings),
                         pipeline=pipeline or FakePipeline())
        client = TestClient(app)
        client.__enter__()
        clients.append(client)
        return client

    yield make
    for c in clients:
        c.__exit__(None, None, None)


@pytest.fixture()
def client(make_client) -> TestClient:
    return make_client()


@pytest.fixture(scope="module")
def real_client(tmp_path_factory) -> Iterator[TestClient]:
    """A started client over the real pipeline, one per test module (its data in a folder of its own)."""
    from app.pipeline import Pipeline

    data = tmp_path_factory.mktemp("data")
    with TestClient(create_app(Settings(data_dir=data), pipeline=Pipeline(data_dir=data))) as c:
        yield c
