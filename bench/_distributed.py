"""The distributed deployment for bench/load.py: a PostgreSQL database and a Redis key prefix of the run's own
(on the machine's servers, 127.0.0.1:5432 and :6379, or SKETCHBOT_BENCH_PG / SKETCHBOT_BENCH_REDIS), and ``nodes``
`sketchbot worker` nodes of one process each; the server it measures is the one API node."""

from __future__ import annotations

import contextlib
import os
import secrets
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path

from _server import ROOT

PG = os.environ.get("SKETCHBOT_BENCH_PG", "postgresql://postgres@127.0.0.1:5432/postgres")
REDIS = os.environ.get("SKETCHBOT_BENCH_REDIS", "redis://127.0.0.1:6379/0")


def _database(dsn: str, name: str) -> str:
    from urllib.parse import urlsplit, urlunsplit

    parts = urlsplit(dsn)
    return urlunsplit((parts.scheme, parts.netloc, "/" + name, parts.query, parts.fragment))


def celery_around(nodes: int) -> Callable[[], contextlib.AbstractContextManager[dict[str, str]]]:
    @contextlib.contextmanager
    def around() -> Iterator[dict[str, str]]:
        import psycopg
        import redis

        name = f"sketchbot_bench_{secrets.token_hex(4)}"
        prefix = f"sketchbot-bench:{secrets.token_hex(4)}:"
        with psycopg.connect(PG, autocommit=True) as admin:
            admin.execute(f'CREATE DATABASE "{name}"')
        env = {"SKETCHBOT_STORE": _database(PG, name), "SKETCHBOT_BROKER": REDIS, "SKETCHBOT_REDIS_PREFIX": prefix}
        workers: list[subprocess.Popen[bytes]] = []
        with tempfile.TemporaryDirectory(prefix="sketchbot-bench-workers-") as folder:
            try:
                for i in range(nodes):
                    log = Path(folder) / f"w{i}.log"
                    with open(log, "wb") as out:
                        workers.append(subprocess.Popen(  # noqa: S603 - our own command
                            [sys.executable, "-m", "app.cli", "worker", "-c", "1", "-n", f"bench{i}@%h"],
                            cwd=ROOT, env={**os.environ, **env, "SKETCHBOT_DATA_DIR": folder},
                            stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
                        ))
                    deadline = time.monotonic() + 180
                    # ready: Celery's consumer is up and the pool's process has warmed its pipeline
                    while b"generation worker process" not in log.read_bytes() or b" ready." not in log.read_bytes():
                        if workers[-1].poll() is not None or time.monotonic() > deadline:
                            raise RuntimeError(f"worker {i} did not start: {log.read_text(errors='replace')}")
                        time.sleep(0.2)
                yield env
            finally:
                for proc in workers:
                    with contextlib.suppress(ProcessLookupError):
                        os.killpg(proc.pid, signal.SIGTERM)
                for proc in workers:
                    try:
                        proc.wait(30)
                    except subprocess.TimeoutExpired:
                        os.killpg(proc.pid, signal.SIGKILL)
                with psycopg.connect(PG, autocommit=True) as admin:
                    admin.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')
                client = redis.Redis.from_url(REDIS)
                keys = list(client.scan_iter(match=prefix + "*"))
                if keys:
                    client.delete(*keys)
                client.close()

    return around
