#!/usr/bin/env python3
"""Set up this checkout and run sketchbot, with nothing but Python 3.11 on the machine.

    python3 dev.py serve [--host H] [--port P]   virtualenv + install, then the web service on the embedded defaults
    python3 dev.py test [PYTEST ARGS]            virtualenv + install with the test extras, then the whole test suite

The test command also provides the services the scaled deployment's tests use: PostgreSQL and Redis. It uses the
machine's (127.0.0.1:5432 and :6379) when they answer; otherwise, as root with apt-get, it installs Debian's
packages when missing, starts a server of its own on a free loopback port in a temporary folder and removes it
after the suite. The tests find them in SKETCHBOT_TEST_PG_DSN and SKETCHBOT_TEST_REDIS_URL. Under CI=true a
service that cannot be had is a failure here, before the suite runs.

The virtual environment lives in .venv/ inside the checkout; it is created when missing and
(re)installed when pyproject.toml changed since the last install.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import shutil
import subprocess
import sys
import venv
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TypeVar

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PYTHON = BIN / ("python.exe" if os.name == "nt" else "python")
STAMP = VENV / ".sketchbot-installed"
T = TypeVar("T")
CHROMIUM = Path("/usr/bin/chromium")  # what tests/test_browser.py drives


def say(message: str) -> None:
    print(f"[dev.py] {message}", file=sys.stderr, flush=True)


def run(*cmd: str | Path, **kwargs: object) -> None:
    result = subprocess.run([str(c) for c in cmd], cwd=ROOT, **kwargs)  # noqa: S603 - our own commands
    if result.returncode != 0:
        sys.exit(result.returncode)


def ensure_environment(extras: str) -> None:
    if sys.version_info < (3, 11):  # noqa: UP036 - dev.py runs under whatever python3 the machine has
        sys.exit(f"sketchbot needs Python 3.11 or newer; this is {sys.version.split()[0]}")
    if not PYTHON.exists():
        say(f"creating the virtual environment in {VENV}")
        venv.create(VENV, with_pip=True)
    key = hashlib.sha256((ROOT / "pyproject.toml").read_bytes() + extras.encode()).hexdigest()
    done = STAMP.read_text().split() if STAMP.exists() else []
    if key in done:
        return
    target = f".[{extras}]" if extras else "."
    say(f"installing sketchbot{target[1:]} and its pinned dependencies (first time: a few minutes)")
    run(PYTHON, "-m", "pip", "install", "--disable-pip-version-check", "-q", "-e", target)
    STAMP.write_text("\n".join([*done, key]) + "\n")


def ensure_chromium() -> None:
    """The browser tests drive Debian's chromium (/usr/bin/chromium); install it when it is missing and we may.

    Without it the browser tests are skipped on a developer's machine; under CI=true a chromium that cannot be
    installed is a failure here, before the suite runs (the tests would fail on it too)."""
    if CHROMIUM.exists():
        return
    if os.geteuid() == 0 and shutil.which("apt-get"):
        say("installing Debian's chromium for the browser tests")
        env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
        run("apt-get", "update", "-qq", env=env, stdout=subprocess.DEVNULL)
        run("apt-get", "install", "-y", "-qq", "chromium", env=env, stdout=subprocess.DEVNULL)
        if CHROMIUM.exists():
            return
        why = f"apt-get installed chromium, yet there is no {CHROMIUM}"
    else:
        why = f"{CHROMIUM} is not installed and cannot be (needs root and apt-get: apt-get install chromium)"
    _unavailable(why, "the browser tests")


def _unavailable(why: str, tests: str) -> None:
    """A test tool that is missing: under CI=true a failure now, before the suite runs; elsewhere its tests skip."""
    if os.environ.get("CI") == "true":
        say(f"CI=true: {why}; {tests} need it")
        sys.exit(1)
    say(f"{why}; {tests} will be skipped")


def _installed(find: Callable[[], T | None], package: str, tests: str) -> T | None:
    """``find()``; when it finds nothing, Debian's ``package`` installed with apt (as root) and ``find()`` again;
    still nothing is :func:`_unavailable`."""
    from tests import services

    found = find()
    if found is None:
        say(f"installing Debian's {package} for {tests}")
        _, why = services.apt_install(package)
        found = find()
        if found is None:
            _unavailable(why or f"apt-get installed {package}, yet it is not there", tests)
    return found


@contextlib.contextmanager
def services_for_tests() -> Iterator[dict[str, str]]:
    """The environment naming the PostgreSQL and Redis servers of the suite; servers started here stop after it."""
    sys.path.insert(0, str(ROOT))  # tests/services.py: standard library only, usable before the venv
    from tests import services

    env: dict[str, str] = {}
    # asked before any install: Debian's package starts a cluster of its own on 5432 (password authentication,
    # not the trust the tests assume of a developer's server), which the tests must not take for the machine's
    machine_pg, machine_redis = services.port_open(5432), services.redis_ping(6379)
    with contextlib.ExitStack() as stack:
        # PostgreSQL's programs are needed even when the machine's server runs: the restart tests start their own
        bin_dir = _installed(services.postgres_bin_dir, "postgresql", "the PostgreSQL tests")
        if os.environ.get("SKETCHBOT_TEST_PG_DSN"):
            pass  # given: used as it is
        elif machine_pg:
            env["SKETCHBOT_TEST_PG_DSN"] = "postgresql://postgres@127.0.0.1:5432/postgres"
        elif bin_dir is not None:
            pg = services.LocalPostgres.create(bin_dir)
            stack.callback(pg.destroy)
            pg.start()
            say(f"started PostgreSQL on 127.0.0.1:{pg.port} in {pg.root} (removed after the tests)")
            env["SKETCHBOT_TEST_PG_DSN"] = pg.dsn

        if os.environ.get("SKETCHBOT_TEST_REDIS_URL"):
            pass
        elif machine_redis:
            env["SKETCHBOT_TEST_REDIS_URL"] = "redis://127.0.0.1:6379/0"
        else:
            program = _installed(services.redis_server_program, "redis-server", "the Redis tests")
            if program is not None:
                redis = services.LocalRedis(program)
                stack.callback(redis.stop)
                redis.start()
                say(f"started Redis on 127.0.0.1:{redis.port} (stopped after the tests)")
                env["SKETCHBOT_TEST_REDIS_URL"] = redis.url
        yield env


def main(argv: list[str]) -> None:
    if not argv or argv[0] not in ("serve", "test"):
        sys.exit(__doc__)
    command, rest = argv[0], argv[1:]
    if command == "serve":
        ensure_environment("")
        os.execv(BIN / "sketchbot", [str(BIN / "sketchbot"), "serve", *rest])
    ensure_environment("dev,torch")
    ensure_chromium()
    # The suite writes the pictures it checks (scenes, drawings, page screenshots) to tests/artifacts/ to be looked at.
    env = {**os.environ, "SKETCHBOT_TEST_ARTIFACTS": os.environ.get("SKETCHBOT_TEST_ARTIFACTS", "1")}
    with services_for_tests() as service_env:
        result = subprocess.run([str(PYTHON), "-m", "pytest", *rest], cwd=ROOT, env={**env, **service_env})  # noqa: S603
    if result.returncode == 5:
        say("pytest collected no test: that is a failure")
        sys.exit(1)
    sys.exit(result.returncode)


if __name__ == "__main__":
    main(sys.argv[1:])
