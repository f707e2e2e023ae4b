"""The persistent verified library (section 4.4.3) and the user folder source."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
import pytest

from app.scene import EmbeddedLibrary, FetchError, FolderSource, SceneGenerator, SqliteVerifiedLibrary
from app.scene.generator import image_sources
from app.scene.verified import VerifiedImage
from tests.scene.scene_inputs import make_scene_input


@pytest.fixture(params=["sqlite", "postgresql"])
def open_verified(request, tmp_path) -> Iterator[Callable[[], Any]]:
    """open() -> a persistent verified library on this test's storage (SQLite files, or a PostgreSQL database)."""
    opened: list[Any] = []
    if request.param == "sqlite":
        def make() -> Any:
            return SqliteVerifiedLibrary(tmp_path / "verified")
    else:
        from app.store.postgres_verified import PostgresVerifiedLibrary

        dsn = request.getfixturevalue("pg_dsn")

        def make() -> Any:
            return PostgresVerifiedLibrary(dsn)

    def open_() -> Any:
        opened.append(make())
        return opened[-1]

    yield open_
    for store in opened:
        store.close()


def test_persistent_verified_library_is_reused_across_generators(open_verified, dog_sofa) -> None:
    lib = EmbeddedLibrary.default()
    layout, desc = dog_sofa
    store = open_verified()
    first = SceneGenerator([lib], store, library=lib).generate(layout, desc, seed=4)
    assert len(store) == 3
    store.close()
    reopened = open_verified()  # another process, later
    second = SceneGenerator([lib], reopened, library=lib).generate(layout, desc, seed=4)
    assert [t for t in second.trace if t.startswith(("detect", "save"))] == []  # S2 only
    assert second.raster.tobytes() == first.raster.tobytes()
    img = reopened.images("dog")[0]
    assert img.candidate.provenance == first.instance("dog_1").asset and img.verified
    assert img.fetched == lib._fetch(img.key)  # bytes, line art, content box and stroke width round-trip
    assert reopened.find("dog", "no-such-key") is None


def test_two_threads_saving_one_picture_both_succeed(tmp_path) -> None:
    lib = EmbeddedLibrary.default()
    cand = lib.search("dog")[0]
    image = VerifiedImage("dog", cand, lib.fetch(cand))
    store = SqliteVerifiedLibrary(tmp_path / "verified")
    images = tmp_path / "verified" / "images"

    def save_again_and_again(_: int) -> None:
        for _ in range(100):
            for blob in images.iterdir():  # as if it were new: the race is in writing the file
                if blob.suffix != ".tmp":
                    blob.unlink(missing_ok=True)
            store.save(image)

    with ThreadPoolExecutor(2) as pool:
        list(pool.map(save_again_and_again, range(2)))  # re-raises a worker's error
    assert store.find("dog", cand.key) is not None and not list(images.glob("*.tmp"))


def test_folder_source(tmp_path) -> None:
    from PIL import Image

    lib = EmbeddedLibrary.default()
    img = np.full((60, 80, 3), 200, np.uint8)
    img[15:45, 20:60] = (180, 90, 30)
    Image.fromarray(img).save(tmp_path / "puppy.png")
    Image.fromarray(img).save(tmp_path / "dog-2.png")
    (tmp_path / "cat").mkdir()
    Image.fromarray(img).save(tmp_path / "cat" / "mine.png")
    (tmp_path / "notes.txt").write_text("not a picture")
    src = FolderSource(tmp_path, resolve=lib.resolve)
    dogs = src.search("dog")
    assert [c.key for c in dogs] == ["dog-2.png", "puppy.png"]
    assert [c.key for c in src.search("kitten")] == ["cat/mine.png"] and src.search("horse") == []
    assert src.fetch(dogs[0]).data[:4] == b"\x89PNG"
    from dataclasses import replace

    with pytest.raises(FetchError, match="outside"):
        src.fetch(replace(dogs[0], key="../../etc/passwd"))
    layout, desc = make_scene_input([("dog_1", "dog", (0.3, 0.3, 0.3, 0.4), 0)])
    scene = SceneGenerator([src, lib], library=lib).generate(layout, desc, seed=0)
    assert scene.instance("dog_1").asset.source == "folder" and not scene.instance("dog_1").verified
    with pytest.raises(FileNotFoundError):
        FolderSource(tmp_path / "missing")


def test_image_sources_follow_the_settings(tmp_path, monkeypatch) -> None:
    """Offline by default; SKETCHBOT_WEB_SEARCH and SKETCHBOT_IMAGE_DIR reach the generator through Settings."""
    from app.pipeline import Pipeline
    from app.settings import Settings

    def names(pipeline: Pipeline) -> list[str]:
        return [s.name for s in pipeline.generator.sources]

    assert names(Pipeline.from_settings(Settings(data_dir=tmp_path))) == ["library"]
    monkeypatch.setenv("SKETCHBOT_WEB_SEARCH", "1")
    monkeypatch.setenv("SKETCHBOT_IMAGE_DIR", str(tmp_path))
    settings = Settings(data_dir=tmp_path)
    assert names(Pipeline.from_settings(settings)) == ["openverse", "wikimedia", "folder", "library"]
    assert image_sources(EmbeddedLibrary.default(), None, None)[-1].name == "library"
