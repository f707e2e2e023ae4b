"""Union-find over the integers 0..n-1, for joining stroke ends into nodes and networks into one pen path."""

from __future__ import annotations

import numpy as np


class DisjointSet:
    """Disjoint sets of 0..n-1 with path halving; :meth:`union` hangs the second set under the first one's root.

    Our own rather than ``scipy.cluster.hierarchy.DisjointSet``: (1) callers use roots as ids (the node ids of
    :func:`app.motion.paths.merging.merge_strokes`, whose order shapes the plan), and scipy's union by size
    picks other roots, so plans would change unless every caller kept a second map from its roots to ours;
    (2) scipy's is slower here. On the inputs of the bench's two 20,000-stroke drawings (random segments /
    ``vpype random``, best of 5 runs): the union-find part of joining their 40,000 stroke ends took 37 / 58 ms
    with scipy's against 8 / 13 ms with this class; Karp patching of their 19,500 networks 1,049 / 358 ms
    against 758 / 229 ms with the two hand-written union-finds this class replaces, which it matches (the
    whole functions: 59 / 57 ms and 679 / 277 ms against 63 / 55 ms and 671 / 264 ms before).
    """

    def __init__(self, n: int) -> None:
        self._parent = list(range(n))
        self.sets = n  # how many disjoint sets there are now

    def find(self, x: int) -> int:
        """The root of ``x``'s set."""
        parent = self._parent
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    def union(self, keep: int, other: int) -> bool:
        """Join the sets of ``keep`` and ``other`` under ``keep``'s root; False if they were one set already."""
        root_keep, root_other = self.find(keep), self.find(other)
        if root_keep == root_other:
            return False
        self._parent[root_other] = root_keep
        self.sets -= 1
        return True

    def roots(self) -> np.ndarray:
        """The root of every element at once (pointer jumping: a few vectorised passes instead of n finds)."""
        parent = np.asarray(self._parent, dtype=np.int64)
        while True:
            grand = parent[parent]
            if np.array_equal(grand, parent):
                return parent
            parent = grand
