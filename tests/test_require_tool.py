"""The declared test tools: ``require_tool`` skips on a developer's machine and fails under CI=true, and the
session guard fails a CI run in which any skip names a declared tool (tests/conftest.py)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from tests.conftest import TEST_TOOLS, Tool, names_a_tool, require_tool

ROOT = Path(__file__).resolve().parent.parent
MADE_UP = "sketchbot_made_up_tool"


@pytest.fixture()
def table(monkeypatch):
    """Add made-up tools to the table for one test."""

    def add(name: str, kind: str, target: str) -> None:
        monkeypatch.setitem(TEST_TOOLS, name, Tool(kind, target, "nowhere"))

    return add


def test_a_present_tool_is_returned(table):
    table("made_up_module", "module", "json")
    table("made_up_absolute", "program", sys.executable)
    table("made_up_on_path", "program", "sh")
    import json

    assert require_tool("made_up_module") is json
    assert require_tool("made_up_absolute") == Path(sys.executable)
    assert require_tool("made_up_on_path") == Path(shutil.which("sh"))


def test_a_python_m_tool_is_found_but_never_imported(table, tmp_path, monkeypatch):
    (tmp_path / "sketchbot_probe_program.py").write_text("raise SystemExit('imported')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    table("probe", "python -m", "sketchbot_probe_program")
    assert require_tool("probe") == [sys.executable, "-m", "sketchbot_probe_program"]
    assert "sketchbot_probe_program" not in sys.modules


@pytest.mark.parametrize("kind", ["module", "program", "python -m"])
def test_a_missing_tool_skips_without_ci(table, monkeypatch, kind):
    table(MADE_UP, kind, MADE_UP if kind != "program" else f"/nonexistent/{MADE_UP}")
    for value in (None, "false", "1"):  # only CI=true is CI
        if value is None:
            monkeypatch.delenv("CI", raising=False)
        else:
            monkeypatch.setenv("CI", value)
        with pytest.raises(pytest.skip.Exception, match=f"test tool {MADE_UP} is not installed"):
            require_tool(MADE_UP)


@pytest.mark.parametrize("kind", ["module", "program", "python -m"])
def test_a_missing_tool_fails_under_ci(table, monkeypatch, kind):
    table(MADE_UP, kind, MADE_UP if kind != "program" else f"/nonexistent/{MADE_UP}")
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match=f"test tool {MADE_UP} is not installed.*CI=true"):
        require_tool(MADE_UP)


def test_an_undeclared_tool_is_a_mistake():
    with pytest.raises(KeyError, match="not a declared test tool"):
        require_tool(MADE_UP)


def test_the_declared_tools():
    assert set(TEST_TOOLS) == {
        "chromium", "faudes", "vpype", "rapidchecker", "fast_tsp", "networkx", "torchvision",
        "postgresql", "psycopg", "redis", "redis_client",  # the scaled deployment's services and their clients
    }  # fmt: skip
    assert TEST_TOOLS["chromium"].target == "/usr/bin/chromium"  # the browser tests drive Debian's chromium
    assert TEST_TOOLS["rapidchecker"].kind == "python -m"  # AGPL: a separate program, never imported
    assert names_a_tool("could not import 'networkx': No module named 'networkx'")
    assert names_a_tool("libFAUDES is missing") and names_a_tool("fast-tsp not available")
    assert not names_a_tool("mounting a small file system needs root")


# ---------------------------------------------------------------------------------------------- real sessions
def run_pytest(tmp_path: Path, source: str, *, ci: bool) -> tuple[int, str]:
    """Run pytest with tests/conftest.py as a plugin on one generated test file."""
    (tmp_path / "test_generated.py").write_text(textwrap.dedent(source))
    env = {k: v for k, v in os.environ.items() if k not in ("CI", "PYTEST_ADDOPTS")}
    env["PYTHONPATH"] = str(ROOT)
    env["PYTEST_DISABLE_PLUGIN_AUTOLOAD"] = "1"  # the installed plugins (hypothesis, schemathesis) take seconds
    if ci:
        env["CI"] = "true"
    proc = subprocess.run(
        [sys.executable, "-m", "pytest", "-p", "tests.conftest", "-p", "no:cacheprovider", "-rs", "-q",
         "--rootdir", str(tmp_path), "test_generated.py"],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120,
    )
    return proc.returncode, proc.stdout + proc.stderr


MISSING_TOOL = f"""
    from tests.conftest import TEST_TOOLS, Tool, require_tool

    TEST_TOOLS["{MADE_UP}"] = Tool("module", "{MADE_UP}", "nowhere")

    def test_needs_the_tool():
        require_tool("{MADE_UP}")

    def test_other():
        pass
"""


def test_a_session_with_a_missing_tool_fails_under_ci_and_skips_without(tmp_path):
    code, out = run_pytest(tmp_path, MISSING_TOOL, ci=True)
    assert code == pytest.ExitCode.TESTS_FAILED, out
    assert "1 failed, 1 passed" in out and f"test tool {MADE_UP} is not installed" in out
    code, out = run_pytest(tmp_path, MISSING_TOOL, ci=False)
    assert code == pytest.ExitCode.OK, out
    assert "1 passed, 1 skipped" in out and f"test tool {MADE_UP} is not installed" in out


SKIPS = """
    import pytest

    def test_hand_written_tool_skip():
        pytest.importorskip("networkx", minversion="999")  # a skip whose reason names networkx

    def test_root_skip():
        pytest.skip("mounting a small file system needs root")

    def test_passes():
        pass
"""


def test_the_guard_fails_a_ci_session_with_a_skip_naming_a_tool(tmp_path):
    code, out = run_pytest(tmp_path, SKIPS, ci=True)
    assert code == pytest.ExitCode.TESTS_FAILED, out
    assert "1 passed, 2 skipped" in out
    section = out.split("declared test tools skipped under CI=true", 1)[1]
    assert "test_hand_written_tool_skip" in section and "networkx" in section
    assert "test_root_skip" not in section.split("short test summary")[0]
    code, out = run_pytest(tmp_path, SKIPS, ci=False)
    assert code == pytest.ExitCode.OK, out
    assert "declared test tools skipped" not in out


def test_the_guard_lets_other_skips_pass_and_catches_a_module_level_skip(tmp_path):
    code, out = run_pytest(tmp_path, SKIPS.replace('"networkx", minversion="999"', '"os"'), ci=True)
    assert code == pytest.ExitCode.OK, out
    assert "2 passed, 1 skipped" in out
    # a whole module skipped leaves nothing collected (exit 5); under CI it is a plain failure
    module_skip = 'import pytest\npytest.skip("vpype is not installed", allow_module_level=True)\n'
    code, out = run_pytest(tmp_path, module_skip, ci=True)
    assert code == pytest.ExitCode.TESTS_FAILED, out
    assert "vpype is not installed" in out
