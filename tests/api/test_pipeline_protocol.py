"""The real pipeline and the tests' stand-in both satisfy the service's ScenePipeline protocol, method by method:
isinstance on a runtime_checkable Protocol only checks that the names exist, so the parameters are compared
too (names, kinds, defaults); a stand-in that drifted from the contract would test a service that is not ours."""

from __future__ import annotations

import inspect

import pytest

from app.api.service import ScenePipeline
from app.pipeline import Pipeline
from tests.api.fakes import FakePipeline

PROTOCOL_METHODS = sorted(name for name, value in vars(ScenePipeline).items()
                          if callable(value) and not name.startswith("_"))


def parameters(function) -> list[tuple[str, object, object]]:
    return [(p.name, p.kind, p.default) for p in inspect.signature(function).parameters.values()]


def test_the_protocol_is_what_the_service_calls():
    assert PROTOCOL_METHODS == ["create", "edit", "export", "replay", "warm_up"]


@pytest.mark.parametrize("implementation", [Pipeline, FakePipeline], ids=["Pipeline", "FakePipeline"])
def test_satisfies_scene_pipeline(implementation):
    assert isinstance(implementation(), ScenePipeline)
    for name in PROTOCOL_METHODS:
        method = inspect.getattr_static(implementation, name)
        assert inspect.isfunction(method), f"{implementation.__name__}.{name} is not a plain method"
        assert parameters(method) == parameters(getattr(ScenePipeline, name)), name
