"""The library's caches are bounded: a long-running server that sees many distinct queries and assets keeps a
fixed amount of them, not everything it ever looked up."""

from __future__ import annotations

from app.scene import library as library_module
from app.scene.library import DEFAULT_ROOT, EmbeddedLibrary


def test_many_distinct_queries_keep_the_resolve_cache_bounded():
    lib = EmbeddedLibrary(DEFAULT_ROOT, resolve_cache_size=50)
    for i in range(500):
        lib.resolve(f"unknown thing {i}")
    assert lib.resolve("settee") == "sofa" and lib.resolve("puppies") == "dog"
    assert lib.cache_sizes()["resolve"] <= 50


def test_resolving_again_is_a_cache_hit():
    lib = EmbeddedLibrary(DEFAULT_ROOT)
    lib.resolve("couch")
    before = lib.cache_sizes()["resolve"]
    assert lib.resolve("Couch ") == "sofa"  # the same query once normalised
    assert lib.cache_sizes()["resolve"] == before


def test_many_distinct_assets_keep_the_fetch_cache_bounded():
    lib = EmbeddedLibrary(DEFAULT_ROOT, fetch_cache_size=10)
    ids = list(lib.assets)[:40]
    for asset_id in ids:
        assert lib._fetch(asset_id).data
    assert lib.cache_sizes()["fetch"] <= 10
    assert lib._fetch(ids[-1]) is lib._fetch(ids[-1])  # the most recent ones are kept


def test_two_libraries_do_not_share_or_pin_each_other():
    a, b = EmbeddedLibrary(DEFAULT_ROOT), EmbeddedLibrary(DEFAULT_ROOT)
    asset_id = next(iter(a.assets))
    a._fetch(asset_id)
    assert a.cache_sizes()["fetch"] == 1 and b.cache_sizes()["fetch"] == 0


def test_the_background_cache_is_bounded():
    info = library_module._background_fetched.cache_info()
    assert info.maxsize is not None and info.maxsize <= 64
