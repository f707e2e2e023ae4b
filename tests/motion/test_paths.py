from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.spatial import cKDTree

from app.motion.model import Drawing
from app.motion.paths import PathParams, TimeModel, drawing_stats, merge_strokes, node_crossings, plan_paths
from app.motion.paths.matching import min_matching, pen_up_pairs
from app.motion.paths.tour import Tour, rotate_loop
from app.motion.paths.tsp import tsp_order, tsp_patch, tsp_segment
from tests.conftest import require_tool


def random_segments(n: int, seed: int = 0, length: float = 8.0) -> Drawing:
    rng = np.random.default_rng(seed)
    a = rng.uniform([10, 10], [287, 200], size=(n, 2))
    b = np.clip(a + rng.normal(size=(n, 2)) * length, 0, [297, 210])
    return Drawing(297, 210, [np.stack([p, q]) for p, q in zip(a, b, strict=True)])


def circles(n: int, seed: int = 1) -> Drawing:
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, 33)
    out = []
    for c in rng.uniform([20, 20], [277, 190], size=(n, 2)):
        r = rng.uniform(2, 8)
        loop = np.stack([c[0] + r * np.cos(t), c[1] + r * np.sin(t)], axis=1)
        loop[-1] = loop[0]
        out.append(loop)
    return Drawing(297, 210, out)


def covers(a: Drawing, b: Drawing) -> bool:
    """Every point of a's strokes appears in b (up to float noise)."""
    tree = cKDTree(np.concatenate(b.strokes))
    d, _ = tree.query(np.concatenate(a.strokes))
    return bool(d.max() < 1e-9)


@pytest.mark.parametrize("make", [random_segments, circles])
def test_keeps_every_stroke_and_cuts_pen_up(make):
    d = make(400)
    out = plan_paths(d, PathParams(time_budget_s=0.5))
    assert out.pen_down_length() == pytest.approx(d.pen_down_length(), rel=0.005)
    assert covers(d, out)
    assert out.pen_up_length() < 0.3 * d.pen_up_length()


def planned_strokes(d: Drawing, params: PathParams | None = None) -> list[np.ndarray]:
    """The strokes plan_paths orders when it does not plan pen-up moves: crossings noded, ends joined, merged."""
    p = params or PathParams()
    noded = node_crossings(list(d.strokes), p.join_tolerance_mm, p.max_crossings)
    return merge_strokes(noded, p.join_tolerance_mm)


def greedy_tour(strokes: list[np.ndarray]) -> Tour:
    tour = Tour(strokes, np.zeros(len(strokes), bool), True)
    tour.greedy(np.zeros(2))
    return tour


def test_local_search_beats_greedy():
    # deterministic: the local search runs to its optimum, then a fixed number of kicks, whatever the machine
    d = random_segments(600, seed=3)
    greedy = Drawing(297, 210, greedy_tour(planned_strokes(d)).result()).pen_up_length()
    plain = dict(deterministic=True, tsp_solver=False, plan_pen_up=False)
    local_optimum = plan_paths(d, PathParams(**plain, kicks_per_stroke=0))
    kicked = plan_paths(d, PathParams(**plain, kicks_per_stroke=1))
    assert local_optimum.pen_up_length() < 0.9 * greedy
    assert kicked.pen_up_length() < 0.97 * local_optimum.pen_up_length()  # iterated local search pays
    assert covers(d, kicked)


def test_planned_pen_up_moves_start_far_better_than_greedy():
    d = random_segments(600, seed=3)
    greedy = plan_paths(d, PathParams(time_budget_s=0.0, tsp_solver=False, plan_pen_up=False))
    planned = plan_paths(d, PathParams(time_budget_s=0.0, tsp_solver=False))
    assert planned.pen_up_length() < 0.9 * greedy.pen_up_length()
    assert abs(planned.pen_down_length() - d.pen_down_length()) < 1e-3 * d.pen_down_length()


@pytest.mark.parametrize("seed", range(6))
def test_min_matching_is_exact_on_small_sets(seed):
    nx = require_tool("networkx")
    rng = np.random.default_rng(seed)
    pos = rng.uniform(0, 50, size=(14, 2))
    comp = np.arange(14) // 2
    mate = min_matching(pos, comp, 0.0, k=13)
    assert (mate[mate] == np.arange(14)).all() and (mate != np.arange(14)).all()
    g = nx.complete_graph(14)
    for u, v in g.edges:
        g[u][v]["weight"] = -float(np.hypot(*(pos[u] - pos[v])))
    exact = sum(np.hypot(*(pos[u] - pos[v])) for u, v in nx.max_weight_matching(g, maxcardinality=True))
    assert np.hypot(*(pos - pos[mate]).T).sum() / 2 == pytest.approx(exact, rel=1e-9)


def test_tiled_matching_is_perfect_and_close():
    rng = np.random.default_rng(1)
    pos = rng.uniform(0, 200, size=(3000, 2))
    comp = np.arange(3000)
    whole = min_matching(pos, comp, 0.0)
    tiled = min_matching(pos, comp, 0.0, tile=500)
    assert (tiled[tiled] == np.arange(3000)).all() and (tiled != np.arange(3000)).all()
    cost = [np.hypot(*(pos - pos[m]).T).sum() / 2 for m in (whole, tiled)]
    assert cost[0] <= cost[1] < 1.02 * cost[0]


def test_planned_pen_up_moves_join_every_network_once():
    from scipy import sparse
    from scipy.sparse import csgraph


    # odd nodes of three open networks (two ends each) and one closed network drawn through node 6
    pos = np.array([[0, 0], [10, 0], [12, 0], [22, 0], [50, 50], [60, 50], [30, 30.0]])
    comp = np.array([0, 0, 1, 1, 2, 2, 3])
    pairs = pen_up_pairs(np.arange(6), comp, pos, np.array([6]), deadline=float("inf"))
    ends = [u for pair in pairs for u in pair]
    assert sorted(ends) == [0, 1, 2, 3, 4, 5, 6, 6]  # each odd node once, the loop's node twice
    g = sparse.coo_matrix((np.ones(len(pairs)), ([comp[u] for u, _ in pairs], [comp[v] for _, v in pairs])),
                          shape=(4, 4))
    assert csgraph.connected_components(g, directed=False)[0] == 1


def test_the_pen_turns_at_crossings_when_that_saves_travel():
    # a ruler: one line crossed by nine ticks. Drawn as straight strokes, the pen travels ~10 mm from tick to
    # tick; turning at each crossing (along the line, up the tick, one 4 mm hop to its other end, back down)
    # it only hops across the ticks
    strokes = [np.array([[0.0, 0.0], [100.0, 0.0]])]
    strokes += [np.array([[x, -2.0], [x, 2.0]]) for x in range(10, 100, 10)]
    d = Drawing(297, 210, strokes)
    turned = plan_paths(d, PathParams(deterministic=True))
    straight = plan_paths(d, PathParams(deterministic=True, split_crossings=False))
    assert turned.pen_up_length() == pytest.approx(9 * 4.0)
    assert plan_paths(d).pen_up_length() == pytest.approx(9 * 4.0)
    assert straight.pen_up_length() > 80.0
    assert turned.pen_down_length() == pytest.approx(d.pen_down_length(), rel=1e-9)
    assert covers(d, turned)


def test_tsp_solver_start():
    # the same deterministic local search (to its optimum, no kicks) from greedy and from the TSP solver's tour.
    # fast_tsp has only a wall-clock budget (its convergence test takes far longer than a test may), so that side
    # keeps one, sized so that a 50 times slower machine still passes: 0.02 s already gives a 4 % shorter path
    d = random_segments(600, seed=4)
    ls_only = plan_paths(d, PathParams(deterministic=True, plan_pen_up=False, kicks_per_stroke=0))
    tour = greedy_tour(planned_strokes(d))
    assert tsp_order(tour, 1.0, 4000)
    tour.improve(float("inf"), PathParams().neighbours, kicks=False)
    with_tsp = Drawing(297, 210, tour.result())
    assert with_tsp.pen_up_length() < 0.97 * ls_only.pen_up_length()
    assert covers(d, with_tsp)


def test_tsp_on_a_piece_with_anchors():
    d = random_segments(300, seed=6)
    strokes = [s for s in d.strokes]
    tour = Tour(strokes, np.zeros(len(strokes), bool), True)
    tour.greedy(np.zeros(2))
    before = tour.cost()
    head, tail = tour.order[:100], tour.order[200:]
    # a budget far above the solve's need: the solver stops once converged, and a tight wall-clock budget made
    # this fail under load (the tour not taking every free edge in time is the product's kept-tour case)
    assert tsp_segment(tour, 100, 200, 20.0, 4000)
    assert tour.order[:100] == head and tour.order[200:] == tail  # only the piece moved
    assert sorted(tour.order) == list(range(300))
    assert tour.cost() < before


def test_crossings_become_network_nodes():
    # two overlapping rings cross twice: all four nodes even -> drawn as one closed stroke without a lift
    t = np.linspace(0, 2 * np.pi, 49)
    r1 = np.stack([50 + 10 * np.cos(t), 50 + 10 * np.sin(t)], axis=1)
    r2 = np.stack([62 + 10 * np.cos(t), 50 + 10 * np.sin(t)], axis=1)
    r1[-1], r2[-1] = r1[0], r2[0]
    d = Drawing(297, 210, [r1, r2])
    out = plan_paths(d)
    assert len(out.strokes) == 1
    assert out.pen_down_length() == pytest.approx(d.pen_down_length())
    assert covers(d, out)
    apart = plan_paths(d, PathParams(split_crossings=False))
    assert len(apart.strokes) == 2
    # an X: four ends of degree one -> two strokes at least, either way
    x = np.array([[0.0, 0.0], [20.0, 20.0]])
    y = np.array([[0.0, 20.0], [20.0, 0.0]])
    assert len(plan_paths(Drawing(297, 210, [x, y])).strokes) == 2


def test_joins_do_not_chain():
    # ends 0.08 mm apart in a row: a 0.1 mm tolerance must not merge the whole row into one node
    row = [np.array([[i * 0.08, 0.0], [i * 0.08, 10.0 + i]]) for i in range(20)]
    out = plan_paths(Drawing(297, 210, row), PathParams(split_crossings=False))
    assert out.pen_down_length() == pytest.approx(Drawing(297, 210, row).pen_down_length(), rel=0.005)


def test_seams_move_to_the_neighbours():
    # two rings side by side: the best tour leaves ring 1 where ring 2 is nearest
    t = np.linspace(0, 2 * np.pi, 65)
    ring1 = np.stack([50 + 10 * np.cos(t), 100 + 10 * np.sin(t)], axis=1)
    ring2 = np.stack([90 + 10 * np.cos(t + 1), 100 + 10 * np.sin(t + 1)], axis=1)
    ring1[-1], ring2[-1] = ring1[0], ring2[0]
    d = Drawing(297, 210, [ring1, ring2])
    out = plan_paths(d)
    assert out.pen_up_length() < 20.5  # the gap between the rings is 20 mm
    no_seams = plan_paths(d, PathParams(seams=False))
    assert no_seams.pen_up_length() > out.pen_up_length()


def test_rotate_loop_keeps_length():
    t = np.linspace(0, 2 * np.pi, 9)
    loop = np.stack([np.cos(t), np.sin(t)], axis=1)
    loop[-1] = loop[0]
    r = rotate_loop(loop, np.array([0.5, 0.7]))
    L = lambda s: np.hypot(*np.diff(s, axis=0).T).sum()  # noqa: E731
    assert L(r) == pytest.approx(L(loop))
    assert np.allclose(r[0], r[-1])


def test_networks_merge_into_few_strokes():
    # a 5 x 5 grid of unit segments (a lattice): many pieces, few odd nodes
    segs = []
    for i in range(6):
        for j in range(5):
            segs.append(np.array([[10.0 + 10 * j, 10.0 + 10 * i], [20.0 + 10 * j, 10.0 + 10 * i]]))
            segs.append(np.array([[10.0 + 10 * i, 10.0 + 10 * j], [10.0 + 10 * i, 20.0 + 10 * j]]))
    d = Drawing(297, 210, segs)
    merged = merge_strokes(d.strokes, 0.1)
    # odd-degree nodes: the 16 non-corner boundary nodes -> 8 trails
    assert len(merged) == 8
    assert sum(np.hypot(*np.diff(s, axis=0).T).sum() for s in merged) == pytest.approx(d.pen_down_length())
    chained = merge_strokes(d.strokes, 0.1, networks=False)
    assert len(chained) > len(merged)


def test_gaps_narrower_than_the_pen_are_drawn_through():
    a = np.array([[0.0, 0.0], [10.0, 0.0]])
    b = np.array([[10.2, 0.0], [20.0, 0.0]])
    out = plan_paths(Drawing(297, 210, [b, a]), PathParams(join_tolerance_mm=0.3))
    assert len(out.strokes) == 1
    assert out.pen_down_length() == pytest.approx(20.0)
    out2 = plan_paths(Drawing(297, 210, [b, a]), PathParams(join_tolerance_mm=0.1))
    assert len(out2.strokes) == 2


def test_deterministic_and_no_reverse_option():
    d = random_segments(120, seed=5)
    a = plan_paths(d, PathParams(deterministic=True, seed=3))
    b = plan_paths(d, PathParams(deterministic=True, seed=3))
    assert len(a.strokes) == len(b.strokes)
    assert all(np.array_equal(x, y) for x, y in zip(a.strokes, b.strokes, strict=True))
    assert a.pen_up_length() < 0.3 * d.pen_up_length()
    fixed = plan_paths(d, PathParams(reverse=False, join_tolerance_mm=0.0, merge_networks=False,
                                     time_budget_s=0.2))
    starts = {tuple(s[0]) for s in d.strokes}
    assert all(tuple(s[0]) in starts for s in fixed.strokes)


def test_stats():
    d = Drawing(100, 100, [np.array([[0.0, 0.0], [3.0, 4.0]]), np.array([[3.0, 0.0], [3.0, 1.0]])])
    s = drawing_stats(d)
    assert s["strokes"] == 2 and s["pen_lifts"] == 1
    assert s["pen_down_mm"] == pytest.approx(6.0) and s["pen_up_mm"] == pytest.approx(4.0)
    assert s["time_s"] == pytest.approx(sum(s["time_parts_s"].values()), abs=1e-3)


def test_repeated_points_are_dropped_before_planning():
    stroke = np.array([[0.0, 0.0], [0.0, 0.0], [5.0, 0.0], [5.0, 0.0], [5.0, 5.0]])
    other = np.array([[20.0, 20.0], [20.0, 20.0]])  # a dot drawn as two equal points
    out = plan_paths(Drawing(297, 210, [stroke, other]), PathParams(deterministic=True))
    assert all(np.any(np.diff(s, axis=0) != 0, axis=1).all() for s in out.strokes)
    assert out.pen_down_length() == pytest.approx(10.0)
    assert sorted(len(s) for s in out.strokes) == [1, 3]


def test_dots_are_kept():
    d = Drawing(297, 210, [np.array([[10.0, 10.0]]), np.array([[20.0, 20.0], [30.0, 20.0]]),
                           np.array([[25.0, 15.0], [25.0, 25.0]]), np.array([[100.0, 100.0]])])
    out = plan_paths(d)
    assert covers(d, out)
    assert out.pen_down_length() == pytest.approx(d.pen_down_length())


def test_empty_and_single():
    assert plan_paths(Drawing(10, 10, [])).strokes == []
    one = plan_paths(Drawing(10, 10, [np.array([[0.0, 0.0], [1.0, 1.0]])]))
    assert len(one.strokes) == 1


def exact_pen_up(strokes: list[np.ndarray], tm: TimeModel | None = None) -> float:
    """Held-Karp dynamic programme over (strokes drawn, end the pen left at): the optimal open pen-up path
    through reversible strokes, free start (no home move, as Drawing.pen_up_length counts it); by length, or
    with ``tm`` by travel time."""
    n = len(strokes)
    pts = np.array([[s[0], s[-1]] for s in strokes]).reshape(-1, 2)  # node 2k = start of k, 2k + 1 = its end
    d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
    if tm is not None:
        d = tm.cost_array(d)
    dp = np.full((1 << n, 2 * n), np.inf)
    for k in range(n):
        dp[1 << k, 2 * k] = dp[1 << k, 2 * k + 1] = 0.0  # left at node e: entered at e ^ 1
    for mask in range(1, 1 << n):
        row = dp[mask]
        if not np.isfinite(row).any():
            continue
        for k in range(n):
            if not mask >> k & 1:
                for left_at in (2 * k, 2 * k + 1):
                    c = (row + d[:, left_at ^ 1]).min()
                    dp[mask | 1 << k, left_at] = min(dp[mask | 1 << k, left_at], c)
    return float(dp[-1].min())


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_optimal_on_small_instances(seed):
    # the formulation (order and directions together, free start) against an exact solver
    rng = np.random.default_rng(seed)
    a = rng.uniform(0, 100, (9, 2))
    b = a + rng.normal(size=(9, 2)) * 15
    d = Drawing(297, 210, [np.stack([p, q]) for p, q in zip(a, b, strict=True)])
    opt = exact_pen_up(d.strokes)
    tm = TimeModel()
    opt_s = exact_pen_up(d.strokes, tm)
    plain = dict(join_tolerance_mm=0.0, split_crossings=False)
    for params in (PathParams(**plain), PathParams(deterministic=True, **plain),
                   PathParams(tsp_solver=False, **plain)):
        out = plan_paths(d, params)  # the default objective: drawing time
        assert tm.pen_up_s(out.strokes, cost=True) - 8 * tm.lift_s == pytest.approx(opt_s, abs=1e-6)
        assert covers(d, out)
        by_length = plan_paths(d, dataclasses.replace(params, time_model=None))
        assert by_length.pen_up_length() == pytest.approx(opt, abs=1e-6)
    # a fixed-direction tour cannot do as well in general: reversals matter
    fixed = plan_paths(d, PathParams(reverse=False, time_model=None, **plain)).pen_up_length()
    assert fixed >= opt - 1e-9


def test_tsp_segment_is_exact_with_anchors():
    import itertools

    rng = np.random.default_rng(11)
    a = rng.uniform(0, 100, (7, 2))
    b = a + rng.normal(size=(7, 2)) * 10
    strokes = [np.stack([p, q]) for p, q in zip(a, b, strict=True)]
    closed = np.zeros(7, bool)
    tour = Tour(strokes, closed, True)
    tour.order, tour.flip = list(range(7)), [False] * 7
    best = np.inf
    for perm in itertools.permutations(range(1, 6)):
        for flips in itertools.product([False, True], repeat=5):
            t = Tour(strokes, closed, True)
            t.order, t.flip = [0, *perm, 6], [False] * 7
            for k, f in zip(perm, flips, strict=True):
                t.flip[k] = f
            best = min(best, t.cost())
    tsp_segment(tour, 1, 6, 0.1, 4000)
    assert tour.order[0] == 0 and tour.order[-1] == 6 and not tour.flip[0] and not tour.flip[6]
    assert tour.cost() == pytest.approx(best, abs=1e-6)


def test_tsp_patch_keeps_the_rest_of_the_tour():

    d = random_segments(1200, seed=8)
    strokes = list(d.strokes)
    tour = Tour(strokes, np.zeros(len(strokes), bool), True)
    tour.greedy(np.zeros(2))
    before_order, before_flip, before = list(tour.order), list(tour.flip), tour.cost()
    mid = np.array([(s[0] + s[-1]) / 2 for s in strokes])
    members = (mid[:, 0] < 100) & (mid[:, 1] < 100)
    assert tsp_patch(tour, members, 20.0, 4000)  # converges long before; see test_tsp_on_a_piece_with_anchors
    assert sorted(tour.order) == list(range(len(strokes)))
    assert tour.cost() < before
    # every stretch outside the patch is still drawn as before, in one piece (possibly reversed as a whole)
    pos = {k: i for i, k in enumerate(tour.order)}
    kept = 0
    for x, y in zip(before_order, before_order[1:], strict=False):
        if members[x] or members[y]:
            continue
        assert abs(pos[x] - pos[y]) == 1  # neighbours in a stretch stay neighbours
        same_way = pos[y] - pos[x] == 1
        assert tour.flip[x] == (before_flip[x] if same_way else not before_flip[x])
        kept += 1
    assert kept > 500


def test_patches_on_a_large_drawing():
    # above tsp_max_nodes the solver works patch by patch; from its tour the same deterministic local search
    # (to its optimum, no kicks) must end well below where it ends from greedy. The patches keep a clock budget
    # (see test_tsp_solver_start): 2 s gives 0.92 here, 0.5 s (a machine 4 times slower) 0.96
    d = random_segments(3000, seed=9)
    strokes = planned_strokes(d)
    ls_only = plan_paths(d, PathParams(deterministic=True, plan_pen_up=False, kicks_per_stroke=0))
    tour = greedy_tour(strokes)
    assert tsp_order(tour, 2.0, max_nodes=2000, patch_items=400)
    tour.improve(float("inf"), PathParams().neighbours, kicks=False)
    patches = Drawing(297, 210, tour.result())
    assert patches.pen_up_length() < 0.97 * ls_only.pen_up_length()
    assert patches.pen_down_length() == pytest.approx(d.pen_down_length(), rel=0.005)
    assert covers(d, patches)


def test_a_refusing_tsp_solver_is_logged_and_the_tour_kept(monkeypatch, caplog):
    import fast_tsp

    from app.motion.paths import tsp

    def refuse(*args, **kwargs):  # as fast_tsp.find_tour does for a matrix it cannot take
        raise ValueError("Need at least 2 nodes")

    d = random_segments(40, seed=2)
    tour = Tour(list(d.strokes), np.zeros(40, bool), True)
    tour.greedy(np.zeros(2))
    order, flip = list(tour.order), list(tour.flip)
    monkeypatch.setattr(fast_tsp, "find_tour", refuse)
    with caplog.at_level("WARNING", logger="sketchbot.motion"):
        assert not tsp_segment(tour, 0, 40, 0.1, 4000)
    assert tour.order == order and tour.flip == flip
    assert any("fast_tsp refused" in r.getMessage() and "Need at least 2 nodes" in r.getMessage()
               for r in caplog.records)

    def crash(*args, **kwargs):
        raise RuntimeError("a bug, not a refusal")

    monkeypatch.setattr(tsp.fast_tsp, "find_tour", crash)
    with pytest.raises(RuntimeError, match="a bug"):
        tsp_segment(tour, 0, 40, 0.1, 4000)


def test_time_model_shape():
    tm = TimeModel()
    assert tm.travel_s(0.0) == 0.0
    knee = tm.knee_mm
    # accel-limited below the knee, cruise above, continuous at the knee
    assert tm.travel_s(0.25 * knee) == pytest.approx(2 * np.sqrt(0.25 * knee / tm.travel_accel_mm_s2))
    assert tm.travel_s(4 * knee) == pytest.approx(4 * knee / tm.travel_speed_mm_s
                                                  + tm.travel_speed_mm_s / tm.travel_accel_mm_s2)
    assert tm.travel_s(knee * (1 - 1e-9)) == pytest.approx(tm.travel_s(knee * (1 + 1e-9)), rel=1e-6)
    d = np.array([0.0, 1.0, 10.0, knee, 3 * knee])
    assert tm.travel_s_array(d) == pytest.approx([tm.travel_s(x) for x in d])
    # concave and increasing: a metric on the page, and one long move beats two half moves
    assert tm.travel_s(20.0) < 2 * tm.travel_s(10.0)
    assert np.all(np.diff(tm.travel_s_array(np.linspace(0, 500, 200))) > 0)
    two = [np.array([[0.0, 0.0], [1.0, 0.0]]), np.array([[4.0, 0.0], [5.0, 0.0]])]
    assert tm.pen_up_s(two) == pytest.approx(tm.lift_s + tm.travel_s(3.0))
    # the planner's cost: + the length at the cruise pace
    assert tm.pen_up_s(two, cost=True) == pytest.approx(tm.lift_s + tm.travel_s(3.0) + 3.0 / tm.travel_speed_mm_s)
    assert tm.length_s_per_mm == pytest.approx(1.0 / tm.travel_speed_mm_s, rel=1e-3)
    many = np.random.default_rng(0).uniform(0, 3 * knee, (50, 40))
    want = tm.travel_s_array(many) + many * tm.length_s_per_mm
    assert tm.cost_array(many) == pytest.approx(want, abs=1e-12)
    assert tm.cost_array(many.copy(), inplace=True) == pytest.approx(want, abs=1e-12)


def test_planner_prefers_lower_time_order_where_length_disagrees():
    # instances where the shortest pen-up path is not the fastest (travel time is concave in the length: a
    # very short move and a long one can beat two medium ones that are shorter in total); time alone
    tm = TimeModel(length_s_per_mm=0.0)
    plain = dict(join_tolerance_mm=0.0, split_crossings=False)
    found = 0
    for seed in range(40):
        rng = np.random.default_rng(seed)
        a = rng.uniform(0, 40, (6, 2))
        b = a + rng.normal(size=(6, 2)) * 6
        d = Drawing(297, 210, [np.stack([p, q]) for p, q in zip(a, b, strict=True)])
        opt_s, opt_len = exact_pen_up(d.strokes, tm), exact_pen_up(d.strokes)
        fast = plan_paths(d, PathParams(time_model=tm, **plain))
        short = plan_paths(d, PathParams(time_model=None, **plain))
        t_fast = tm.pen_up_s(fast.strokes) - 5 * tm.lift_s
        t_short = tm.pen_up_s(short.strokes) - 5 * tm.lift_s
        assert t_fast == pytest.approx(opt_s, abs=1e-9)
        assert short.pen_up_length() == pytest.approx(opt_len, abs=1e-9)
        if t_short > t_fast + 1e-6:  # they disagree: the time objective took the longer, faster order
            found += 1
            assert fast.pen_up_length() > short.pen_up_length() + 1e-9
    assert found >= 3


def test_time_model_defaults_are_the_fit_of_the_default_robot():
    from app.motion.robot import fit_time_model

    fit, default = fit_time_model(), TimeModel()
    assert fit.lift_s == pytest.approx(default.lift_s, rel=0.02)
    assert fit.travel_accel_mm_s2 == pytest.approx(default.travel_accel_mm_s2, rel=0.02)
    assert fit.travel_speed_mm_s == pytest.approx(default.travel_speed_mm_s, rel=0.02)
    assert fit.length_s_per_mm == pytest.approx(default.length_s_per_mm, rel=0.02)


def test_merged_networks_go_straight_through_crossings():
    # a plus and an X drawn as eight arms from their centres: the Euler trails could turn at the centre (a sharp
    # corner is a stop of the arm); they go straight on, each trail a straight line through the centre
    c = np.array([50.0, 50.0])
    arms = [np.stack([c, c + 20 * np.array([np.cos(a), np.sin(a)])]) for a in np.radians([90, 0, 180, 270])]
    x = np.array([120.0, 50.0])
    arms += [np.stack([x, x + 20 * np.array([np.cos(a), np.sin(a)])]) for a in np.radians([135, 45, 225, 315])]
    out = merge_strokes(arms, 0.1)
    assert len(out) == 4
    for st in out:
        d = np.diff(st, axis=0)
        u = d / np.linalg.norm(d, axis=1)[:, None]
        assert np.all((u[:-1] * u[1:]).sum(axis=1) > 0.999)  # no turn anywhere
