from __future__ import annotations

import numpy as np

from app.motion.paths.disjoint_set import DisjointSet


def test_disjoint_set_matches_a_brute_force_partition():
    rng = np.random.default_rng(0)
    n = 200
    sets = DisjointSet(n)
    label = list(range(n))  # brute force: every element carries its set's label, relabelled on each union
    for a, b in rng.integers(0, n, size=(150, 2)).tolist():
        joined = sets.union(a, b)
        assert joined == (label[a] != label[b])
        if joined:
            old = label[b]
            label = [label[a] if x == old else x for x in label]
    roots = sets.roots()
    assert roots.tolist() == [sets.find(x) for x in range(n)]
    assert sets.sets == len(set(label))
    for x in range(n):  # same root <=> same set
        assert ((roots == roots[x]) == (np.array(label) == label[x])).all()


def test_union_keeps_the_first_sets_root():
    sets = DisjointSet(5)
    assert sets.union(3, 1) and sets.union(3, 4)
    assert sets.union(0, 4)  # 4's set (root 3) goes under 0
    assert sets.roots().tolist() == [0, 0, 2, 0, 0]
    assert not sets.union(1, 0) and sets.sets == 2
