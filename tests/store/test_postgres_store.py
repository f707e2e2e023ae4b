"""What only the PostgreSQL store has: its migrations, and a server that goes away and comes back (on a server
of the test's own, so that the machine's shared server is never stopped)."""

from __future__ import annotations

import threading
from pathlib import Path

import psycopg
import pytest

from app.errors import StorageUnavailableError
from app.store.postgres import PostgresSceneStore, migrate, migrations
from tests import services

FILES = {"scene.png": b"png-1", "drawing.svg": b"<svg>1</svg>"}


def test_the_migrations_are_numbered_without_gaps(tmp_path):
    assert [m.version for m in migrations()] == list(range(1, len(migrations()) + 1))
    (tmp_path / "0001_a.sql").write_text("SELECT 1;")
    (tmp_path / "0003_c.sql").write_text("SELECT 1;")
    with pytest.raises(ValueError, match="without gaps"):
        migrations(tmp_path)
    (tmp_path / "2_b.sql").write_text("SELECT 1;")
    with pytest.raises(ValueError, match="NNNN_name"):
        migrations(tmp_path)


def test_migrations_apply_once(pg_dsn, tmp_path):
    store = PostgresSceneStore(pg_dsn, tmp_path)
    assert store.schema_versions() == [m.version for m in migrations()]
    store.close()
    with psycopg.connect(pg_dsn, autocommit=True) as conn:
        assert migrate(conn) == []  # nothing left to apply
        token = conn.execute("SELECT token FROM store_identity").fetchall()
    again = PostgresSceneStore(pg_dsn, tmp_path)
    assert again.schema_versions() == [m.version for m in migrations()]
    assert len(token) == 1 and again.cache_root == tmp_path / str(token[0][0])
    again.close()


def test_a_later_migration_is_applied_to_a_database_at_an_earlier_version(pg_dsn, tmp_path):
    known = migrations()
    extra = (tmp_path / "m")
    extra.mkdir()
    for m in known:
        (extra / f"{m.version:04d}_{m.name}.sql").write_text(m.sql)
    nxt = len(known) + 1
    (extra / f"{nxt:04d}_probe.sql").write_text("CREATE TABLE probe (x integer); INSERT INTO probe VALUES (7);")
    with psycopg.connect(pg_dsn, autocommit=True) as conn:
        assert migrate(conn, known) == [m.version for m in known]
        assert migrate(conn, migrations(extra)) == [nxt]
        assert conn.execute("SELECT x FROM probe").fetchall() == [(7,)]
        assert migrate(conn, migrations(extra)) == []


def test_stores_opening_together_migrate_once(pg_dsn, tmp_path):
    """Nodes starting at the same time: the advisory lock makes one apply the migrations, the others wait."""
    barrier = threading.Barrier(5)
    stores: list[PostgresSceneStore] = []
    errors: list[BaseException] = []

    def open_() -> None:
        barrier.wait()
        try:
            stores.append(PostgresSceneStore(pg_dsn, tmp_path))
        except BaseException as exc:
            errors.append(exc)

    threads = [threading.Thread(target=open_) for _ in range(5)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    try:
        assert errors == [] and len(stores) == 5
        with psycopg.connect(pg_dsn, autocommit=True) as conn:
            assert conn.execute("SELECT count(*) FROM schema_migrations").fetchone() == (len(migrations()),)
            assert conn.execute("SELECT count(*) FROM store_identity").fetchone() == (1,)
    finally:
        for s in stores:
            s.close()


def test_a_database_of_a_newer_sketchbot_is_refused(pg_dsn, tmp_path):
    PostgresSceneStore(pg_dsn, tmp_path).close()
    with psycopg.connect(pg_dsn, autocommit=True) as conn:
        conn.execute("INSERT INTO schema_migrations (version, name) VALUES (999, 'future')")
    with pytest.raises(StorageUnavailableError, match="newer than this sketchbot"):
        PostgresSceneStore(pg_dsn, tmp_path)


def test_no_server_is_storage_unavailable(tmp_path):
    port = services.free_port()  # nothing listens there
    with pytest.raises(StorageUnavailableError, match="database cannot be used"):
        PostgresSceneStore(f"postgresql://postgres@127.0.0.1:{port}/postgres", tmp_path, connect_timeout_s=2)


def test_artefacts_are_downloaded_from_the_database_into_the_cache(pg_dsn, tmp_path):
    store = PostgresSceneStore(pg_dsn, tmp_path / "node-a")
    scene_id, _ = store.create_scene("a dog", 0, {}, FILES)
    path = store.artefact_path(scene_id, 1, "scene.png")
    assert path.is_relative_to(store.cache_root) and path.read_bytes() == b"png-1"
    # another node (its own cache) serves the same bytes, straight from the database
    other = PostgresSceneStore(pg_dsn, tmp_path / "node-b")
    assert other.artefact_path(scene_id, 1, "scene.png").read_bytes() == b"png-1"
    assert other.artefact_bytes(scene_id, 1, "drawing.svg") == b"<svg>1</svg>"
    for bad in ("../scene.png", ".hidden", "a/b"):
        with pytest.raises(Exception, match="no file"):
            store.artefact_path(scene_id, 1, bad)
    store.close()
    other.close()


def test_a_restarted_or_stopped_server_is_unavailable_then_recovered(own_postgres, tmp_path):
    """The store's side of an outage: calls fail with StorageUnavailableError while the server is down, the
    first call after it is back succeeds (the pool drops connections the restart closed), nothing is lost."""
    server: services.LocalPostgres = own_postgres
    store = PostgresSceneStore(server.dsn, tmp_path, connect_timeout_s=2)
    scene_id, _ = store.create_scene("a dog", 0, {"r": 1}, FILES)
    store.add_revision(scene_id, action="edit", edit_text="x", edits=["x"], record={"r": 2},
                       artefacts={"scene.png": b"png-2"}, expected_latest=1)
    # a restart between two calls: the pooled connection is dead, the call is served on a fresh one
    server.stop("fast")
    server.start()
    assert store.get_scene(scene_id).latest == 2
    # an outage: every call is a 503, then recovery without any step of ours
    server.stop("immediate")  # as a crash: no clean shutdown
    for call in (lambda: store.get_scene(scene_id), lambda: store.add_job("edit", scene_id, text="y"),
                 lambda: store.artefact_bytes(scene_id, 2, "scene.png")):
        with pytest.raises(StorageUnavailableError):
            call()
    server.start()
    assert store.get_scene(scene_id).latest == 2
    assert store.get_revision(scene_id, 2).record == {"r": 2}
    assert store.artefact_bytes(scene_id, 1, "scene.png") == b"png-1"
    assert store.artefact_bytes(scene_id, 2, "scene.png") == b"png-2"
    store.close()


def test_a_closed_store_does_not_reconnect(pg_dsn, tmp_path: Path):
    store = PostgresSceneStore(pg_dsn, tmp_path)
    store.close()
    with pytest.raises(StorageUnavailableError, match="closed"):
        store.count_scenes()


def test_the_verified_library_in_postgresql_takes_one_picture_saved_at_once_twice(pg_dsn):
    from concurrent.futures import ThreadPoolExecutor

    from app.scene import EmbeddedLibrary
    from app.scene.verified import VerifiedImage
    from app.store.postgres_verified import PostgresVerifiedLibrary

    lib = EmbeddedLibrary.default()
    cand = lib.search("dog")[0]
    image = VerifiedImage("dog", cand, lib.fetch(cand))
    stores = [PostgresVerifiedLibrary(pg_dsn) for _ in range(2)]  # two nodes
    try:
        with ThreadPoolExecutor(2) as pool:
            list(pool.map(lambda s: [s.save(image) for _ in range(20)], stores))  # re-raises a worker's error
        assert len(stores[0]) == 1
        found = stores[1].find("dog", cand.key)
        assert found is not None and found.fetched == image.fetched and found.candidate == image.candidate
        with psycopg.connect(pg_dsn) as conn:  # the picture and its line art, once each
            assert conn.execute("SELECT count(*) FROM verified_blobs").fetchone() == (
                1 + (image.fetched.line_data is not None),)
    finally:
        for s in stores:
            s.close()


def test_serve_refuses_an_unreachable_database_in_one_line(tmp_path):
    import os
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    dsn = f"postgresql://postgres@127.0.0.1:{services.free_port()}/postgres"  # nothing listens there
    env = {**os.environ, "SKETCHBOT_DATA_DIR": str(tmp_path / "data"), "SKETCHBOT_STORE": dsn}
    done = subprocess.run([sys.executable, "-m", "app.cli", "serve", "--port", "1"], cwd=root, env=env,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2, done.stderr
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "database cannot be used" in lines[0] and "Traceback" not in done.stderr, done.stderr


def test_serve_refuses_a_store_that_is_neither_sqlite_nor_postgresql(tmp_path):
    import os
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    env = {**os.environ, "SKETCHBOT_DATA_DIR": str(tmp_path / "data"), "SKETCHBOT_STORE": "mysql://db/x"}
    done = subprocess.run([sys.executable, "-m", "app.cli", "serve", "--port", "1"], cwd=root, env=env,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2, done.stderr
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "SKETCHBOT_STORE" in lines[0] and "Traceback" not in done.stderr, done.stderr


def _backend(store: PostgresSceneStore) -> int:
    """The server process that served this call (each connection has its own)."""
    return int(store._read("SELECT pg_backend_pid()")[0][0])


def _child_uses(store: PostgresSceneStore, scene_id: str, out) -> None:
    try:
        job = store.add_job("edit", scene_id, text="from the child")
        out.put((_backend(store), store.get_scene(scene_id).latest, job.id))
    except BaseException as exc:
        out.put(repr(exc))


def test_a_forked_worker_opens_its_own_connections_and_leaves_the_parents_alone(pg_dsn, tmp_path):
    """A generation worker forked from a process that used the store must not talk on the parent's connections
    (the same sockets: two processes' messages would interleave), and the parent's still work after."""
    import multiprocessing

    store = PostgresSceneStore(pg_dsn, tmp_path)
    scene_id, _ = store.create_scene("a dog", 0, {}, FILES)
    parent = _backend(store)  # the connection now idle in the pool, which the child inherits
    ctx = multiprocessing.get_context("fork")
    out = ctx.Queue()
    for _ in range(2):
        child = ctx.Process(target=_child_uses, args=(store, scene_id, out))
        child.start()
        got = out.get(timeout=30)
        child.join(30)
        assert isinstance(got, tuple), got
        backend, latest, job_id = got
        assert backend != parent and latest == 1
        assert store.get_job(job_id).text == "from the child"
    assert _backend(store) == parent  # the parent's session was neither used nor ended by the children
    store.close()
