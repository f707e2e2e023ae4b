"""Shared fixtures and the declared test tools.

``shared_dir`` is the read-only ../shared folder beside the checkout (CI lays a copy there); set
SKETCHBOT_SHARED_DIR to point elsewhere.

Declared test tools (``TEST_TOOLS``) are what some tests need beyond the package: Debian's chromium and the
reference tools of the dev extra. Tests get them with :func:`require_tool`: on a developer's machine a
missing tool skips the test; under ``CI=true`` (CI runs the suite as root on a clean clone) it is a failure,
so that a broken install cannot pass as green. Independently, the session guard below turns any skip whose
reason names a declared tool into a failing exit status under CI, whoever wrote the skip.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import pytest

ROOT = Path(__file__).resolve().parent.parent
SHARED_DIR = Path(os.environ.get("SKETCHBOT_SHARED_DIR", ROOT.parent / "shared"))


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    if not (SHARED_DIR / "data").is_dir():
        pytest.fail(f"shared data not found at {SHARED_DIR}; set SKETCHBOT_SHARED_DIR")
    return SHARED_DIR


# ---------------------------------------------------------------------------------------------- test tools
@dataclass(frozen=True)
class Tool:
    """How to find a declared tool. ``module``: imported, the module is returned. ``program``: an absolute
    path, or a name looked up on PATH and beside the running interpreter; the path is returned.
    ``python -m``: a module run as a separate program, never imported here; ``[python, -m, name]`` is returned."""

    kind: Literal["module", "program", "python -m"]
    target: str
    install: str


#: The declared test tools. Add a tool here before a test asks for it.
TEST_TOOLS: dict[str, Tool] = {
    "chromium": Tool("program", "/usr/bin/chromium", "apt-get install chromium (dev.py test does it as root)"),
    "faudes": Tool("module", "faudes", "the dev extra: pip install -e '.[dev]'"),
    "vpype": Tool("module", "vpype", "the dev extra: pip install -e '.[dev]'"),
    # AGPL: only ever run as a separate program, so it is looked up, not imported.
    "rapidchecker": Tool("python -m", "rapidchecker", "the dev extra: pip install -e '.[dev]'"),
    "fast_tsp": Tool("module", "fast_tsp", "pip install -e ."),
    "networkx": Tool("module", "networkx", "the dev extra: pip install -e '.[dev]'"),
    "torchvision": Tool("module", "torchvision", "the torch extra: pip install -e '.[torch]' (dev.py test does it)"),
}


def in_ci() -> bool:
    return os.environ.get("CI") == "true"


def skip_or_fail(reason: str) -> None:
    """Skip on a developer's machine; under CI=true the same reason is a failure. Usable at module level."""
    if in_ci():
        pytest.fail(f"{reason} (CI=true: a missing requirement is a failure, not a skip)", pytrace=False)
    pytest.skip(reason, allow_module_level=True)


def _find(tool: Tool) -> tuple[Any, str]:
    """(what was found or None, why not)."""
    if tool.kind == "module":
        try:
            return importlib.import_module(tool.target), ""
        except ImportError as exc:
            return None, str(exc)
    if tool.kind == "python -m":
        if importlib.util.find_spec(tool.target) is None:
            return None, f"no module named {tool.target!r}"
        return [sys.executable, "-m", tool.target], ""
    path = Path(tool.target)
    if path.is_absolute():
        return (path, "") if path.is_file() and os.access(path, os.X_OK) else (None, f"no program {path}")
    here = Path(sys.executable).parent / tool.target  # a virtualenv's bin/ need not be on PATH
    found = shutil.which(tool.target) or (str(here) if os.access(here, os.X_OK) else None)
    return (Path(found), "") if found else (None, f"{tool.target} is not on PATH")


def require_tool(name: str) -> Any:
    """The declared test tool ``name`` (the module, the program's path, or the command that runs it).

    Missing: the test is skipped, or failed under CI=true. Works in a test, a fixture or at module level."""
    tool = TEST_TOOLS.get(name)
    if tool is None:
        raise KeyError(f"{name!r} is not a declared test tool; add it to TEST_TOOLS in tests/conftest.py")
    found, why = _find(tool)
    if found is None:
        skip_or_fail(f"test tool {name} is not installed ({why}); install: {tool.install}")
    return found


# ---------------------------------------------------------------------------------------------- CI guard
#: Skips seen in this session whose reason names a declared tool ("nodeid: reason").
TOOL_SKIPS: list[str] = []


def names_a_tool(reason: str) -> bool:
    text = reason.lower().replace("-", "_")  # fast-tsp is fast_tsp
    return any(name in text for name in TEST_TOOLS)


def _note(report: pytest.CollectReport | pytest.TestReport) -> None:
    if not report.skipped or hasattr(report, "wasxfail"):
        return
    longrepr = report.longrepr
    reason = longrepr[2] if isinstance(longrepr, tuple) else str(longrepr)
    if names_a_tool(reason):
        TOOL_SKIPS.append(f"{report.nodeid}: {reason}")


def pytest_sessionstart(session: pytest.Session) -> None:
    TOOL_SKIPS.clear()


def pytest_collectreport(report: pytest.CollectReport) -> None:
    _note(report)


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    _note(report)


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    # a whole module skipped for a tool can leave nothing collected (5): that is a failure as well
    if in_ci() and TOOL_SKIPS and session.exitstatus in (pytest.ExitCode.OK, pytest.ExitCode.NO_TESTS_COLLECTED):
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


def pytest_terminal_summary(terminalreporter: Any) -> None:
    if in_ci() and TOOL_SKIPS:
        terminalreporter.section("declared test tools skipped under CI=true: a failure", red=True)
        for line in TOOL_SKIPS:
            terminalreporter.line(line)
