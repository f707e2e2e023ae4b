"""Shared fixtures and the declared test tools.

``shared_dir`` is the read-only ../shared folder beside the checkout (CI lays a copy there); set
SKETCHBOT_SHARED_DIR to point elsewhere.

Declared test tools (``TEST_TOOLS``) are what some tests need beyond the package: Debian's chromium and the
reference tools of the dev extra. Tests get them with :func:`require_tool`: on a developer's machine a
missing tool skips the test; under ``CI=true`` (CI runs the suite as root on a clean clone) it is a failure,
so that a broken install cannot pass as green. Independently, the session guard below turns any skip whose
reason names a declared tool into a failing exit status under CI, whoever wrote the skip.

Services: ``pg_dsn`` is a PostgreSQL database of the test's own (created on a server, dropped after), and
``redis_url`` with ``redis_prefix`` a Redis server and a key prefix of the test's own (its keys deleted after).
The server is the one ``dev.py test`` names in SKETCHBOT_TEST_PG_DSN / SKETCHBOT_TEST_REDIS_URL (the machine's
on 127.0.0.1:5432 / :6379, or one it installed and started); without those, the machine's if it answers, else
one started here for the session (:mod:`tests.services`). ``own_postgres`` is a whole server of the test's own,
to stop and start (the machine's shared server is never restarted by a test).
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

from tests import services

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
    # The scaled deployment's services; dev.py test installs them as root and starts them when none runs.
    "postgresql": Tool(
        "program", str((services.postgres_bin_dir() or Path("/usr/lib/postgresql/15/bin")) / "initdb"),
        "apt-get install postgresql (dev.py test does it as root)",
    ),
    "redis": Tool("program", "redis-server", "apt-get install redis-server (dev.py test does it as root)"),
    "psycopg": Tool("module", "psycopg", "pip install -e ."),
    "redis_client": Tool("module", "redis", "a main dependency: pip install -e ."),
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


# ---------------------------------------------------------------------------------------------- services
#: What dev.py test passes: the servers it found or started.
PG_DSN_VAR = "SKETCHBOT_TEST_PG_DSN"
REDIS_URL_VAR = "SKETCHBOT_TEST_REDIS_URL"
MACHINE_PG = "postgresql://postgres@127.0.0.1:5432/postgres"
MACHINE_REDIS = "redis://127.0.0.1:6379/0"


@pytest.fixture(scope="session")
def pg_server() -> Any:
    """The DSN of a PostgreSQL server's ``postgres`` database, to create test databases on."""
    require_tool("psycopg")
    dsn = os.environ.get(PG_DSN_VAR)
    if dsn:
        yield dsn
        return
    if services.port_open(5432) and _can_connect(MACHINE_PG):
        yield MACHINE_PG
        return
    initdb = require_tool("postgresql")
    server = services.LocalPostgres.create(Path(initdb).parent)
    try:
        server.start()
        yield server.dsn
    finally:
        server.destroy()


def _can_connect(dsn: str) -> bool:
    """Does ``dsn`` let us in (a fresh Debian cluster on 5432 asks for a password: then we start our own)?"""
    import psycopg

    try:
        psycopg.connect(dsn, connect_timeout=3).close()
        return True
    except psycopg.Error:
        return False


def _with_database(dsn: str, database: str) -> str:
    """``dsn`` (a postgresql:// URL) naming ``database`` instead."""
    from urllib.parse import urlsplit, urlunsplit

    parts = urlsplit(dsn)
    return urlunsplit((parts.scheme, parts.netloc, "/" + database, parts.query, parts.fragment))


@pytest.fixture()
def pg_dsn(pg_server: str) -> Any:
    """A fresh database of this test's own on ``pg_server``; dropped after the test (its connections cut)."""
    import secrets

    import psycopg

    name = f"sketchbot_test_{secrets.token_hex(6)}"
    with psycopg.connect(pg_server, autocommit=True) as admin:
        admin.execute(f'CREATE DATABASE "{name}"')
    try:
        yield _with_database(pg_server, name)
    finally:
        with psycopg.connect(pg_server, autocommit=True) as admin:
            admin.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


@pytest.fixture()
def own_postgres() -> Any:
    """A PostgreSQL server of this test's own (started; :class:`tests.services.LocalPostgres`), to stop, start
    or crash; removed after the test."""
    initdb = require_tool("postgresql")
    server = services.LocalPostgres.create(Path(initdb).parent)
    try:
        server.start()
        yield server
    finally:
        server.destroy()


@pytest.fixture(scope="session")
def redis_url() -> Any:
    """The URL of a Redis server (dev.py's, the machine's on 6379, or one started here for the session)."""
    url = os.environ.get(REDIS_URL_VAR)
    if url:
        yield url
        return
    if services.redis_ping(6379):
        yield MACHINE_REDIS
        return
    program = require_tool("redis")
    server = services.LocalRedis(Path(program))
    try:
        server.start()
        yield server.url
    finally:
        server.stop()


@pytest.fixture()
def redis_prefix(redis_url: str) -> Any:
    """A key prefix of this test's own on ``redis_url``; every key under it is deleted after the test."""
    import secrets

    redis = require_tool("redis_client")
    prefix = f"sketchbot-test:{secrets.token_hex(6)}:"
    yield prefix
    client = redis.Redis.from_url(redis_url)
    try:
        keys = list(client.scan_iter(match=prefix + "*"))
        if keys:
            client.delete(*keys)
    finally:
        client.close()
