"""Caches bounded by the bytes they hold rather than by their count (any stage may use them).

A revision state of a crowded scene holds tens of megabytes of images and masks while a small one
holds a few, and a cut-out of a large object is a hundred times one of a small one, so a count
bound either wastes memory or lets it grow with what users draw.
"""

from __future__ import annotations

import dataclasses
import sys
import threading
from collections import OrderedDict
from typing import Generic, TypeVar

import numpy as np

K = TypeVar("K")
V = TypeVar("V")


def footprint(obj: object) -> int:
    """Bytes held by ``obj``: its numpy arrays, byte strings and strings, and the containers and
    dataclasses that hold them (each object once). Other objects (a library, a model) are not
    walked into: a state refers to them, it does not own them."""
    seen: set[int] = set()
    total = 0
    stack: list[object] = [obj]
    while stack:
        item = stack.pop()
        if id(item) in seen:
            continue
        seen.add(id(item))
        if isinstance(item, np.ndarray):
            total += item.nbytes
        elif isinstance(item, bytes | bytearray | str):
            total += sys.getsizeof(item)
        elif isinstance(item, dict):
            total += sys.getsizeof(item)
            stack.extend(item.keys())
            stack.extend(item.values())
        elif isinstance(item, list | tuple | set | frozenset):
            total += sys.getsizeof(item)
            stack.extend(item)
        elif dataclasses.is_dataclass(item) and not isinstance(item, type):
            total += sys.getsizeof(item)
            stack.extend(getattr(item, f.name) for f in dataclasses.fields(item))
    return total


class ByteBoundedLRU(Generic[K, V]):
    """Thread-safe LRU whose entries' footprints add up to at most ``max_bytes``.

    An entry larger than the whole bound is not kept at all (it would only push out everything else)."""

    def __init__(self, max_bytes: int, max_items: int | None = None) -> None:
        self.max_bytes = max_bytes
        self.max_items = max_items
        self._entries: OrderedDict[K, tuple[V, int]] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()

    @property
    def bytes(self) -> int:
        return self._bytes

    def __len__(self) -> int:
        return len(self._entries)

    def get(self, key: K) -> V | None:
        with self._lock:
            entry = self._entries.get(key)
            if entry is None:
                return None
            self._entries.move_to_end(key)
            return entry[0]

    def put(self, key: K, value: V, size: int | None = None) -> None:
        size = footprint(value) if size is None else size
        with self._lock:
            old = self._entries.pop(key, None)
            if old is not None:
                self._bytes -= old[1]
            if size > self.max_bytes:
                return
            self._entries[key] = (value, size)
            self._bytes += size
            while self._bytes > self.max_bytes or (self.max_items is not None and len(self._entries) > self.max_items):
                _, (_, dropped) = self._entries.popitem(last=False)
                self._bytes -= dropped
