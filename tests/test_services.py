"""The test services themselves: Redis and PostgreSQL fixtures work, and dev.py starts (then removes) servers of its
own when the machine runs none."""

from __future__ import annotations

import importlib.util
import threading

import psycopg
import pytest

from tests import services
from tests.conftest import ROOT, require_tool

#: Before any test patches it.
_real_open = services.port_open


def test_redis_fixture_keys_and_pubsub(redis_url, redis_prefix):
    redis = require_tool("redis_client")
    client = redis.Redis.from_url(redis_url)
    try:
        client.set(redis_prefix + "k", b"v", ex=60)
        assert client.get(redis_prefix + "k") == b"v"
        channel = redis_prefix + "events"
        pubsub = client.pubsub()
        pubsub.subscribe(channel)
        assert pubsub.get_message(timeout=5)["type"] == "subscribe"
        receivers: list[int] = []
        publisher = threading.Thread(target=lambda: receivers.append(client.publish(channel, b"progress")))
        publisher.start()  # from another thread, as another process's worker would
        message = pubsub.get_message(timeout=5)
        publisher.join(5)
        assert message is not None and message["data"] == b"progress" and receivers == [1]
        pubsub.close()
    finally:
        client.close()


def test_pg_dsn_is_a_database_of_the_tests_own(pg_dsn):
    with psycopg.connect(pg_dsn, autocommit=True) as conn:
        name = conn.execute("SELECT current_database()").fetchone()[0]
        assert name.startswith("sketchbot_test_")
        assert conn.execute("SELECT count(*) FROM pg_tables WHERE schemaname = 'public'").fetchone() == (0,)


def test_own_postgres_stops_and_starts(own_postgres):
    server: services.LocalPostgres = own_postgres
    assert server.running()
    server.stop("fast")
    assert not server.running()
    with pytest.raises(psycopg.OperationalError):
        psycopg.connect(server.dsn, connect_timeout=2)
    server.start()
    with psycopg.connect(server.dsn) as conn:
        assert conn.execute("SELECT 1").fetchone() == (1,)


def _dev() -> object:
    spec = importlib.util.spec_from_file_location("sketchbot_dev", ROOT / "dev.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_dev_py_starts_and_removes_servers_when_the_machine_has_none(monkeypatch):
    require_tool("postgresql")
    require_tool("redis")
    dev = _dev()
    monkeypatch.setattr(services, "port_open", lambda port, *a, **k: False if port == 5432 else _real_open(port))
    real_ping = services.redis_ping
    monkeypatch.setattr(services, "redis_ping", lambda port, *a, **k: False if port == 6379 else real_ping(port))
    monkeypatch.delenv("SKETCHBOT_TEST_PG_DSN", raising=False)
    monkeypatch.delenv("SKETCHBOT_TEST_REDIS_URL", raising=False)
    with dev.services_for_tests() as env:  # type: ignore[attr-defined]
        pg_port = int(env["SKETCHBOT_TEST_PG_DSN"].split(":")[2].split("/")[0])
        redis_port = int(env["SKETCHBOT_TEST_REDIS_URL"].split(":")[2].split("/")[0])
        assert pg_port != 5432 and redis_port != 6379
        with psycopg.connect(env["SKETCHBOT_TEST_PG_DSN"]) as conn:
            assert conn.execute("SELECT 1").fetchone() == (1,)
        assert real_ping(redis_port)
    assert not _real_open(pg_port) and not real_ping(redis_port)

