"""A distributed deployment of the test's own on the real services: PostgreSQL (a database of its own, ``pg_dsn``),
Redis (a key prefix of its own, ``redis_prefix``), Celery worker nodes as ``sketchbot worker`` processes over the
stand-in pipeline (:mod:`tests.distributed.fakes`), and API nodes as live servers."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import httpx
import pytest

from tests.live_server import live_server

ROOT = Path(__file__).resolve().parents[2]


@dataclass
class Node:
    name: str
    process: subprocess.Popen[bytes]
    log: Path

    def kill(self) -> None:
        """kill -9 of the whole node: its Celery parent and its worker processes (its own process group)."""
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.process.pid, signal.SIGKILL)
        self.process.wait(10)


@dataclass
class Cluster:
    store: str
    broker: str
    prefix: str
    root: Path
    stack: contextlib.ExitStack
    nodes: list[Node] = field(default_factory=list)
    visibility_timeout_s: float = 600.0
    factory: str = "tests.distributed.fakes:pipeline"

    @property
    def worker_dir(self) -> Path:
        """The worker nodes' data directory (where the stand-in's hold file lives)."""
        return self.root / "workers"

    def settings(self) -> dict[str, object]:
        return {"store": self.store, "broker": self.broker, "redis_prefix": self.prefix,
                "broker_visibility_timeout_s": self.visibility_timeout_s,
                "pipeline_factory": self.factory}

    def worker(self, name: str, concurrency: int = 1, wait_s: float = 60.0) -> Node:
        """Start ``sketchbot worker`` (a process group of its own) and wait until Celery says it is ready."""
        self.worker_dir.mkdir(parents=True, exist_ok=True)
        env = self.env(self.worker_dir)
        log = self.root / f"{name}.log"
        with open(log, "wb") as out:
            process = subprocess.Popen(  # noqa: S603 - our own command
                [sys.executable, "-m", "app.cli", "worker", "--concurrency", str(concurrency), "--name",
                 f"{name}@test", "--loglevel", "INFO"],
                cwd=ROOT, env=env, stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
            )
        node = Node(name, process, log)
        self.nodes.append(node)
        deadline = time.monotonic() + wait_s
        while b" ready." not in log.read_bytes():
            if process.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"worker {name} did not start:\n{log.read_text(errors='replace')}")
            time.sleep(0.1)
        return node

    def env(self, data_dir: Path) -> dict[str, str]:
        env = {**os.environ, "PYTHONPATH": str(ROOT), "SKETCHBOT_DATA_DIR": str(data_dir)}
        env.update({f"SKETCHBOT_{k.upper()}": str(v) for k, v in self.settings().items()})
        return env

    def api_process(self, name: str, port: int, wait_s: float = 60.0) -> Node:
        """An API node as a `sketchbot serve` process of its own (to kill -9 and start again)."""
        log = self.root / f"{name}.log"
        with open(log, "ab") as out:
            process = subprocess.Popen(  # noqa: S603 - our own command
                [sys.executable, "-m", "app.cli", "serve", "--port", str(port)],
                cwd=ROOT, env=self.env(self.root / name), stdout=out, stderr=subprocess.STDOUT,
                start_new_session=True,
            )
        node = Node(name, process, log)
        self.nodes.append(node)
        deadline = time.monotonic() + wait_s
        while True:
            with contextlib.suppress(httpx.HTTPError):
                if httpx.get(f"http://127.0.0.1:{port}/api/health", timeout=1).status_code == 200:
                    return node
            if process.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"API node {name} did not start:\n{log.read_text(errors='replace')}")
            time.sleep(0.1)

    def api(self, name: str) -> httpx.Client:
        """An API node (a live server of its own, its own data directory) and a client of it."""
        url = self.stack.enter_context(live_server(self.root / name, **self.settings()))
        return self.stack.enter_context(httpx.Client(base_url=url, timeout=60))

    def close(self) -> None:
        for node in self.nodes:
            if node.process.poll() is None:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(node.process.pid, signal.SIGTERM)
                try:
                    node.process.wait(10)
                except subprocess.TimeoutExpired:
                    node.kill()


@pytest.fixture()
def cluster(pg_dsn: str, redis_url: str, redis_prefix: str, tmp_path: Path) -> Iterator[Cluster]:
    with contextlib.ExitStack() as stack:
        made = Cluster(pg_dsn, redis_url, redis_prefix, tmp_path, stack)
        try:
            yield made
        finally:
            stack.close()  # API nodes first: they stop sending
            made.close()
