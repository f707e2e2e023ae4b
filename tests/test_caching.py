"""The byte-bounded LRU the service (revision states) and the compositor (cut-outs) share."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.caching import ByteBoundedLRU, footprint


@dataclass
class Holder:
    image: np.ndarray
    parts: list[np.ndarray]


def test_footprint_counts_arrays_once_through_containers_and_dataclasses() -> None:
    shared = np.zeros((100, 100), np.uint8)
    holder = Holder(np.zeros((10, 10, 3), np.float64), [shared, shared, np.ones(1000, np.uint8)])
    size = footprint({"a": holder, "b": (holder,)})
    assert 2400 + 10_000 + 1000 <= size < 2400 + 10_000 + 1000 + 4000


def test_lru_keeps_the_recent_entries_within_the_byte_bound() -> None:
    cache: ByteBoundedLRU[int, np.ndarray] = ByteBoundedLRU(max_bytes=10_000)
    for k in range(10):
        cache.put(k, np.zeros(3000, np.uint8))
    assert cache.bytes <= 10_000 and len(cache) == 3
    assert cache.get(9) is not None and cache.get(0) is None
    cache.get(7)  # used: kept over 8 when 10 arrives
    cache.put(10, np.zeros(3000, np.uint8))
    assert cache.get(7) is not None and cache.get(8) is None


def test_an_entry_larger_than_the_bound_is_not_kept_and_evicts_nothing() -> None:
    cache: ByteBoundedLRU[str, np.ndarray] = ByteBoundedLRU(max_bytes=10_000)
    cache.put("small", np.zeros(100, np.uint8))
    cache.put("huge", np.zeros(20_000, np.uint8))
    assert cache.get("huge") is None and cache.get("small") is not None


def test_the_count_bound_holds_too() -> None:
    cache: ByteBoundedLRU[int, int] = ByteBoundedLRU(max_bytes=10**9, max_items=2)
    for k in range(5):
        cache.put(k, k, size=1)
    assert len(cache) == 2 and cache.get(4) == 4
