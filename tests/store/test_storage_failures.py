"""Storage that fails under the store: a full disk and a read-only data directory, on real file systems.

As root (CI) the tests mount a small tmpfs of their own; elsewhere the read-only case uses file
modes, and the full-disk case needs root (skipped on a developer's machine, a failure under CI)."""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from app.errors import StorageUnavailableError
from app.store import SceneStore, check_writable
from tests.conftest import skip_or_fail

ROOT = Path(__file__).resolve().parents[2]


@contextlib.contextmanager
def tmpfs(where: Path, size: str) -> Iterator[Path]:
    where.mkdir(parents=True, exist_ok=True)
    if os.geteuid() != 0 or shutil.which("mount") is None:
        skip_or_fail("mounting a small file system needs root (CI runs as root)")
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(where)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        skip_or_fail(f"cannot mount a tmpfs: {done.stderr.strip()}")
    try:
        yield where
    finally:
        subprocess.run(["umount", "-l", str(where)], check=False)


def fill(folder: Path) -> Path:
    """Take every free byte of the file system that holds ``folder``."""
    filler = folder / "filler"
    with open(filler, "wb") as fh, contextlib.suppress(OSError):
        while True:
            fh.write(b"\0" * 65536)
            fh.flush()
    with contextlib.suppress(OSError), open(folder / "filler-2", "wb") as fh:  # the last partial block
        while True:
            fh.write(b"\0" * 512)
            fh.flush()
    return filler


def test_a_full_disk_is_reported_with_its_cause_and_recovers_when_space_returns(tmp_path):
    with tmpfs(tmp_path / "small", "4m") as mnt:
        store = SceneStore(mnt / "data")
        scene_id, _ = store.create_scene("a dog", 0, {"r": 1}, {"scene.png": b"x" * 1000})
        fill(mnt)
        messages = []
        for i in range(3):  # every write fails with the real cause, never a masked rollback error
            with pytest.raises(StorageUnavailableError) as caught:
                store.add_revision(scene_id, action="edit", edit_text="e", edits=["e"], record={"r": i},
                                   artefacts={"scene.png": b"y" * 200_000}, expected_latest=1)
            messages.append(caught.value.detail)
        for message in messages:
            assert "rollback" not in message
            assert "space" in message.lower() or "full" in message.lower(), message
        assert store.get_scene(scene_id).latest == 1  # reads still work
        (mnt / "filler").unlink()
        (mnt / "filler-2").unlink(missing_ok=True)
        n = store.add_revision(scene_id, action="edit", edit_text="e", edits=["e"], record={"r": 2},
                               artefacts={"scene.png": b"y" * 200_000}, expected_latest=1)
        assert n == 2 and store.artefact_path(scene_id, 2, "scene.png").read_bytes() == b"y" * 200_000
        assert store.integrity_check() == "ok"
        assert store.sweep() == []  # the failed writes left nothing behind
        store.close()


def test_the_sqlite_write_itself_failing_is_reported_and_recovers(tmp_path):
    """Files fit, the database cannot grow: the store's error names the database, then recovers."""
    with tmpfs(tmp_path / "small", "4m") as mnt:
        store = SceneStore(mnt / "data")
        scene_id, _ = store.create_scene("a dog", 0, {}, {"a": b""})
        fill(mnt)
        with pytest.raises(StorageUnavailableError) as caught:
            for i in range(50):  # records big enough that the WAL must grow
                store.add_job("edit", scene_id, text="make the dog bigger " * 2000 + str(i))
        assert "database" in caught.value.detail and "rollback" not in caught.value.detail
        (mnt / "filler").unlink()
        (mnt / "filler-2").unlink(missing_ok=True)
        job = store.add_job("edit", scene_id, text="make the dog smaller")
        assert store.get_job(job.id).text == "make the dog smaller"  # the write after recovery landed
        assert store.integrity_check() == "ok"
        store.close()


@contextlib.contextmanager
def read_only(folder: Path) -> Iterator[Path]:
    if os.geteuid() == 0:
        with tmpfs(folder, "1m"):
            (folder / "data").mkdir()
            subprocess.run(["mount", "-o", "remount,ro", str(folder)], check=True)
            yield folder / "data"
    else:
        (folder / "data").mkdir(parents=True)
        (folder / "data").chmod(0o555)
        try:
            yield folder / "data"
        finally:
            (folder / "data").chmod(0o755)


def test_a_read_only_data_directory_is_refused_in_one_line(tmp_path):
    with read_only(tmp_path / "ro") as data:
        with pytest.raises(StorageUnavailableError, match="not writable"):
            check_writable(data)
        with pytest.raises(StorageUnavailableError, match="not writable"):
            SceneStore(data)
        env = {**os.environ, "SKETCHBOT_DATA_DIR": str(data)}
        done = subprocess.run([sys.executable, "-m", "app.cli", "serve", "--port", "1"], cwd=ROOT, env=env,
                              capture_output=True, text=True, timeout=60)
        assert done.returncode == 2, done.stderr
        lines = [line for line in done.stderr.splitlines() if line.strip()]
        assert len(lines) == 1 and "not writable" in lines[0] and "Traceback" not in done.stderr, done.stderr
