"""Parameters of pen-path planning, the drawing-time model it minimises, and the statistics of a drawing."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.motion.model import Drawing


@dataclass(frozen=True)
class TimeModel:
    """The drawing time the planner minimises, per pen-up run (stroke end to next stroke start, lifts included).

    A pen-up run of pen-tip distance d takes ``lift_s`` (the pen leaving and meeting the paper, and the part of
    the travel hidden in it) plus the rest-to-rest time of a move of d under an acceleration and a speed limit:
    ``2 sqrt(d / a)`` below the knee d = v^2 / a (the arm never reaches cruise speed), ``d / v + v / a`` above.
    Concave in d and 0 at d = 0, so it is a metric on the page like length (the TSP's triangle inequality holds).
    The defaults are :func:`app.motion.robot.fit_time_model` for the default :class:`RobotConfig`: a least-squares
    fit of this form to TOPP-RA's times (:mod:`app.motion.timing`, the same joint limits and caps, lifts blended)
    of pen-up runs of 0.5-200 mm in three directions at five places on the page (rms error 26 ms over 109 runs,
    most of it where on the page the run is; a test keeps the two in step). ``draw_speed_mm_s`` only serves
    :func:`drawing_stats`' pen-down estimate: pen-down time does not depend on the order.

    ``length_s_per_mm`` adds the move's length at the cruise pace (1 / v) to its cost: most alternatives the
    search weighs differ by less than the model's error, and the sqrt below the knee alone would buy a few
    milliseconds with a lot of pen-up length (OpenMoji scene 0: pen-up 0.914 x vpype's best by length without
    the term, 0.900 with it, the same modelled time to 0.1 %); 0 = time alone.
    """

    draw_speed_mm_s: float = 100.0
    lift_s: float = 0.170
    travel_accel_mm_s2: float = 34150.0
    travel_speed_mm_s: float = 510.0
    length_s_per_mm: float = 1.0 / 510.0

    @property
    def knee_mm(self) -> float:
        return self.travel_speed_mm_s**2 / self.travel_accel_mm_s2

    def travel_s(self, d: float) -> float:
        """Pen-up travel time (s) over ``d`` mm, the lift not included."""
        if d < self.knee_mm:
            return 2.0 * math.sqrt(d / self.travel_accel_mm_s2)
        return d / self.travel_speed_mm_s + self.travel_speed_mm_s / self.travel_accel_mm_s2

    def travel_s_array(self, d: np.ndarray) -> np.ndarray:
        d = np.maximum(np.asarray(d, float), 0.0)
        return np.where(d < self.knee_mm, 2.0 * np.sqrt(d / self.travel_accel_mm_s2),
                        d / self.travel_speed_mm_s + self.travel_speed_mm_s / self.travel_accel_mm_s2)

    def cost_array(self, d: np.ndarray, *, inplace: bool = False) -> np.ndarray:
        """What the planner minimises per pen-up move of ``d`` mm: travel time + the length term. Without
        branches and (``inplace``: into ``d``, a float array of lengths >= 0) with one temporary, for the TSP's
        dense matrices of up to 16 million entries: d / v + v / a minus (sqrt(v / a) - sqrt(d / v))^2 below
        the knee is 2 sqrt(d / a)."""
        iv = 1.0 / self.travel_speed_mm_s
        d = d if inplace else np.maximum(np.asarray(d, float), 0.0)
        gap = np.multiply(d, iv)
        np.sqrt(gap, out=gap)
        np.subtract(math.sqrt(self.travel_speed_mm_s / self.travel_accel_mm_s2), gap, out=gap)
        np.maximum(gap, 0.0, out=gap)
        np.square(gap, out=gap)
        np.multiply(d, iv + self.length_s_per_mm, out=d)
        d += self.travel_speed_mm_s / self.travel_accel_mm_s2
        d -= gap
        return d

    def pen_up_s(self, strokes: list[np.ndarray], *, cost: bool = False) -> float:
        """Time (s) of the pen-up runs between consecutive strokes: lifts + travel (``cost``: + the length
        term, the planner's objective)."""
        if len(strokes) < 2:
            return 0.0
        ends = np.array([s[-1] for s in strokes[:-1]])
        starts = np.array([s[0] for s in strokes[1:]])
        d = np.hypot(*(starts - ends).T)
        per_move = self.cost_array(d) if cost else self.travel_s_array(d)
        return float(per_move.sum()) + (len(strokes) - 1) * self.lift_s


@dataclass(frozen=True)
class PathParams:
    """Parameters of :func:`plan_paths`.

    - ``join_tolerance_mm``: stroke ends this close meet (the gap is drawn through); 0 disables joining.
    - ``merge_networks``: Euler-merge connected line networks (else only end-to-end chaining at degree-2 nodes).
    - ``plan_pen_up``: choose the pen-up moves of the whole drawing before ordering (a minimum perfect matching
      of the networks' odd nodes, patched into one pen path: :func:`pen_up_pairs`, with at most
      ``pen_up_share`` of the budget), so networks pair their odd nodes the way the path needs; the order
      search then starts from that circuit or from greedy nearest neighbour, whichever is shorter. The
      per-network greedy pairing runs too, each with half the budget (or half the kicks), and the faster
      drawing wins.
    - ``split_crossings``: strokes that cross (or whose end touches another within the tolerance) are split
      there first, so crossings are nodes of the network and the pen can turn at them (skipped above
      ``max_crossings``: a dense hatch of long lines would become a huge graph).
    - ``reverse``: strokes may be drawn backwards; ``seams``: closed loops may start anywhere.
    - ``time_budget_s``: the search's budget; ``None`` scales with the input: ``budget_base_s`` +
      ``budget_per_stroke_s`` x strokes x (1 + strokes / ``budget_growth_strokes``), at most ``budget_max_s``
      (1.2 ms a stroke for small drawings, 2.4 ms at 20,000 strokes: vpype's 2-opt grows quadratically).
    - ``neighbours``: kd-tree neighbour list length of the local search.
    - ``deterministic``: the same output for the same input and ``seed`` on any machine: no clock-bound TSP
      solver, no deadline, ``kicks_per_stroke`` x strokes (at most ``max_kicks``) kicks of iterated local search.
    - ``tsp_solver``: start the local search from a ``fast_tsp`` tour, with ``tsp_share`` of the
      budget: the whole tour up to ``tsp_max_nodes`` nodes, else ``tsp_passes`` passes over patches of about
      ``tsp_patch_items`` strokes.
    - ``time_model``: what a pen-up move costs: its travel time under this model (the drawing-time objective),
      or, ``None``, its length.
    - ``seed``: the iterated local search's random kicks (deterministic for a given seed and budget... up to the
      wall clock: a slower machine makes fewer kicks).
    """

    join_tolerance_mm: float = 0.1
    merge_networks: bool = True
    plan_pen_up: bool = True
    pen_up_share: float = 0.15
    split_crossings: bool = True
    max_crossings: int = 50_000
    reverse: bool = True
    seams: bool = True
    time_budget_s: float | None = None
    budget_base_s: float = 0.05
    budget_per_stroke_s: float = 1.2e-3
    budget_max_s: float = 60.0
    budget_growth_strokes: float = 20_000.0
    neighbours: int = 8
    seed: int = 0
    deterministic: bool = False
    kicks_per_stroke: int = 5
    max_kicks: int = 5000
    tsp_solver: bool = True
    tsp_share: float = 0.8
    tsp_max_nodes: int = 4000
    tsp_patch_items: int = 600
    tsp_passes: int = 2
    time_model: TimeModel | None = TimeModel()


# --------------------------------------------------------------------------------------------- statistics


def drawing_stats(drawing: Drawing, time_model: TimeModel | None = None) -> dict:
    """Strokes, pen-down / pen-up length (mm), pen lifts (pen-up moves between strokes) and estimated time (s)."""
    tm = time_model or TimeModel()
    down = drawing.pen_down_length()
    up = drawing.pen_up_length()
    n = len(drawing.strokes)
    lifts = max(0, n - 1)
    t_down = down / tm.draw_speed_mm_s
    t_lift = lifts * tm.lift_s
    t_up = tm.pen_up_s(list(drawing.strokes)) - t_lift
    return {
        "strokes": n,
        "pen_down_mm": round(down, 3),
        "pen_up_mm": round(up, 3),
        "pen_lifts": lifts,
        "time_s": round(t_down + t_up + t_lift, 3),
        "time_parts_s": {"pen_down": round(t_down, 3), "pen_up": round(t_up, 3), "lifts": round(t_lift, 3)},
    }


def search_budget_s(params: PathParams, n_strokes: int) -> float:
    """The search's time budget in seconds (see :class:`PathParams`)."""
    if params.time_budget_s is not None:
        return params.time_budget_s
    return min(params.budget_max_s, params.budget_base_s
               + params.budget_per_stroke_s * n_strokes * (1 + n_strokes / params.budget_growth_strokes))

