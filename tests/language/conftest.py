"""Shared fixtures: the spaCy pipeline is loaded once per test session (load_nlp is cached per process)."""

from __future__ import annotations

import pytest

from app.language import load_nlp


@pytest.fixture(scope="session", autouse=True)
def nlp():
    return load_nlp()
