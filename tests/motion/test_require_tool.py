from __future__ import annotations

import sys

import pytest

from tests.motion.conftest import require_tool

MISSING = "sketchbot_no_such_tool_for_tests"


@pytest.mark.parametrize("program", [False, True])
def test_a_missing_tool_fails_under_ci_and_skips_elsewhere(monkeypatch, program):
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match=f"{MISSING} is not installed.*CI=true"):
        require_tool(MISSING, program=program)
    monkeypatch.setenv("CI", "false")
    with pytest.raises(pytest.skip.Exception, match=f"{MISSING} is not installed"):
        require_tool(MISSING, program=program)
    monkeypatch.delenv("CI")
    with pytest.raises(pytest.skip.Exception):
        require_tool(MISSING, program=program)


def test_a_present_tool_is_a_module_or_a_command(monkeypatch):
    monkeypatch.setenv("CI", "true")
    assert require_tool("json") is sys.modules["json"]
    monkeypatch.setenv("PATH", "")  # not on PATH: a module with a __main__ runs as python -m
    assert require_tool("json.tool", program=True) == [sys.executable, "-m", "json.tool"]  # a module
    assert require_tool("venv", program=True) == [sys.executable, "-m", "venv"]  # a package with __main__
    with pytest.raises(pytest.fail.Exception):
        require_tool("json", program=True)  # a package without __main__ is no program
