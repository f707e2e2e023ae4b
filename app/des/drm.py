"""Dependency relation matrix (DRM): the matrix, its closure rules, f(DRM), the task planner's error and monitor.

Stage-independent: the scene layout (dissertation section 4.4.2, eq. 4.1-4.4, :mod:`app.layout.drm`) and the
workcell's task planner (section 2.4.3, eq. 2.3-2.9, :mod:`app.workcell.planner`) both build on these functions.
It lives in ``app/des`` because the task planner is a discrete-event system whose states are DRMs (a Moore
automaton, section 2.4.3) and ``app/des`` is the one package every stage may import; the layout stage and the
workcell stand side by side and must not import each other.

- The matrix (eq. 2.3 / 4.1): one row and column per object; ``0`` on the diagonal, ``1`` when two objects are
  not directly dependent, ``2 (-2)`` when the row object is on (under) the column object, ``3 (-3)`` in
  (around) it.
- :func:`close_drm`: symmetry (eq. 2.5 / 4.2) and transitivity (eq. 2.6 / 4.3) until no element changes, a
  contradiction surfacing as :class:`DRMConflict`.
- f(DRM), the row sums (eq. 2.8 / 4.4), ordered ascending: the placement / manipulation order.
- Task planner: ``DRM_error = DRM_goal - DRM_temp`` (eq. 2.7), the subtask order from f(DRM_error) (eq. 2.8) and
  the Lyapunov-like monitor ``V(k) = ||DRM_goal - DRM_temp||^2`` (eq. 2.9) with a replanning flag when
  ``Delta V > 0``.

Sign convention: the dissertation's text ("the more items on which an object's position is dependent, the
more positive numbers in the corresponding row") and its castle example (On(W4, W1) gives
``[DRM_goal]_41 = 2``) both read ``+2`` as "row object depends on (is on) column object"; we follow them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "DEPENDENT",
    "NOT_DEPENDENT",
    "SELF",
    "TASK_RELATION_VALUES",
    "DRMConflict",
    "DRMMonitor",
    "MonitorStep",
    "close_drm",
    "drm_error",
    "drm_order",
    "f_drm",
    "initial_drm",
    "lyapunov",
    "subtask_order",
    "task_drm",
]

#: Element values of eq. 4.1 / 2.3.
SELF = 0
NOT_DEPENDENT = 1
DEPENDENT = 2

#: Eq. 2.3 values of the task planner: i on (under) j = 2 (-2); i in (surrounding) j = 3 (-3).
TASK_RELATION_VALUES: dict[str, int] = {"on": 2, "under": -2, "in": 3, "around": -3}


class DRMConflict(ValueError):
    """The rules of eq. 4.2 / 4.3 demand two different values for one element (a contradiction).

    ``i``, ``j`` is the element; ``cycle`` is True when transitivity closed a cycle (it would set a
    diagonal element, i.e. an object depending on itself).
    """

    def __init__(self, i: int, j: int, wanted: int, found: int, *, cycle: bool = False) -> None:
        super().__init__(f"DRM element ({i}, {j}) must be {wanted} but is {found}" + (" (cycle)" if cycle else ""))
        self.i = i
        self.j = j
        self.wanted = wanted
        self.found = found
        self.cycle = cycle


def initial_drm(n: int) -> np.ndarray:
    """The DRM of n mutually independent objects: 1 everywhere, 0 on the diagonal (DRM_init of 2.5.2.2)."""
    d = np.ones((n, n), dtype=np.int8)
    np.fill_diagonal(d, SELF)
    return d


def close_drm(drm: np.ndarray, *, max_rounds: int = 64) -> np.ndarray:
    """Apply the symmetry rule (eq. 4.2 / 2.5) and transitivity (eq. 4.3 / 2.6) until no element changes.

    Symmetry: ``[DRM]_ij = r != 1  =>  [DRM]_ji = -r``; an element equal to 1 whose mirror is not 1 takes
    minus the mirror. Transitivity: ``[DRM]_ij = r and [DRM]_jk = r  =>  [DRM]_ik = r`` for every relation
    value r other than 0 (self) and 1 (not dependent: "not dependent" is not transitive).

    Each round is vectorised: a boolean matrix product per relation value. Raises :class:`DRMConflict` when
    an element is asked to take two different relation values, or when transitivity would make an object
    depend on itself (a cycle). Returns a new int8 matrix; the input is not changed.
    """
    d = np.array(drm, dtype=np.int8, copy=True)
    n = d.shape[0]
    if d.shape != (n, n):
        raise ValueError(f"a DRM is square, got shape {d.shape}")
    off = ~np.eye(n, dtype=bool)
    for _ in range(max_rounds):
        before = d.copy()
        # eq. 4.2, symmetry
        rel = off & (d != NOT_DEPENDENT)
        mirror = d.T
        bad = rel & rel.T & (d != -mirror)
        if bad.any():
            i, j = map(int, np.argwhere(bad)[0])
            raise DRMConflict(j, i, -int(d[i, j]), int(d[j, i]))
        fill = off & (d == NOT_DEPENDENT) & rel.T
        d[fill] = -mirror[fill]
        # eq. 4.3, transitivity, one relation value at a time
        for r in np.unique(d[off]):
            if r in (SELF, NOT_DEPENDENT):
                continue
            a = (d == r).astype(np.int32)
            reach = (a @ a) > 0
            new = reach & (d != r)
            if not new.any():
                continue
            diag = np.diagonal(new)
            if diag.any():
                i = int(np.flatnonzero(diag)[0])
                raise DRMConflict(i, i, int(r), SELF, cycle=True)
            clash = new & (d != NOT_DEPENDENT)
            if clash.any():
                i, j = map(int, np.argwhere(clash)[0])
                raise DRMConflict(i, j, int(r), int(d[i, j]))
            d[new] = r
        if np.array_equal(before, d):
            return d
    raise RuntimeError("DRM rules did not converge")  # cannot happen: each round only fills 1-elements


def f_drm(drm: np.ndarray) -> np.ndarray:
    """Row sums of the DRM, eq. 4.4 / 2.8: a larger value means more objects this one depends on."""
    return np.asarray(drm, dtype=np.int64).sum(axis=1)


def drm_order(drm: np.ndarray) -> list[int]:
    """Indices sorted by f(DRM) ascending; ties keep index order (order of mention). Eq. 4.4 / 2.8."""
    return [int(i) for i in np.argsort(f_drm(drm), kind="stable")]


# --- task planner (section 2.4.3) -------------------------------------------------------------------------


def task_drm(n: int, states: Sequence[tuple[str, int, int]]) -> np.ndarray:
    """DRM_goal from goal states such as ``("on", 3, 0)`` for On(W4, W1) (eq. 2.3, closed by 2.5 / 2.6).

    ``states`` are (relation, i, j) with 0-based object indices and relation one of
    :data:`TASK_RELATION_VALUES`. Raises :class:`DRMConflict` for contradictory goals.
    """
    d = initial_drm(n)
    for rel, i, j in states:
        if rel not in TASK_RELATION_VALUES:
            raise ValueError(f"unknown task relation {rel!r}; expected one of {sorted(TASK_RELATION_VALUES)}")
        if not (0 <= i < n and 0 <= j < n) or i == j:
            raise ValueError(f"bad object pair ({i}, {j}) for {n} objects")
        v = TASK_RELATION_VALUES[rel]
        if d[i, j] not in (NOT_DEPENDENT, v):
            raise DRMConflict(i, j, v, int(d[i, j]))
        d[i, j] = v
    return close_drm(d)


def drm_error(goal: np.ndarray, temp: np.ndarray) -> np.ndarray:
    """``DRM_error = DRM_goal - DRM_temp`` (eq. 2.7)."""
    g = np.asarray(goal, dtype=np.int64)
    t = np.asarray(temp, dtype=np.int64)
    if g.shape != t.shape:
        raise ValueError(f"DRM_goal {g.shape} and DRM_temp {t.shape} differ in shape")
    return g - t


def subtask_order(goal: np.ndarray, temp: np.ndarray) -> list[int]:
    """Manipulation order: f(DRM_error) ascending (eq. 2.8), ties by object index."""
    return drm_order(drm_error(goal, temp))


def lyapunov(goal: np.ndarray, temp: np.ndarray) -> float:
    """``V(k) = ||DRM_goal - DRM_temp||^2 = sum_ij |g_ij - t_ij|^2`` (eq. 2.9)."""
    e = drm_error(goal, temp)
    return float(np.sum(e * e))


@dataclass(frozen=True)
class MonitorStep:
    """One observation of the task monitor: step k, V(k), Delta V = V(k) - V(k-1) and the replan flag."""

    k: int
    v: float
    delta_v: float
    replan: bool


@dataclass
class DRMMonitor:
    """Task execution monitor of section 2.4.3: after each subtask DRM_temp should converge to DRM_goal.

    ``observe(drm_temp)`` computes V(k) (eq. 2.9); ``replan`` is set when ``Delta V > 0`` (an abrupt event
    moved the configuration away from the goal: stop for replanning or diagnosis). ``order()`` is the
    subtask order from the last observation.
    """

    goal: np.ndarray
    history: list[MonitorStep] = field(default_factory=list)
    _temp: np.ndarray | None = None

    def observe(self, temp: np.ndarray) -> MonitorStep:
        v = lyapunov(self.goal, temp)
        prev = self.history[-1].v if self.history else None
        dv = 0.0 if prev is None else v - prev
        step = MonitorStep(k=len(self.history), v=v, delta_v=dv, replan=dv > 0)
        self.history.append(step)
        self._temp = np.asarray(temp).copy()
        return step

    @property
    def done(self) -> bool:
        return bool(self.history) and self.history[-1].v == 0.0

    def order(self) -> list[int]:
        if self._temp is None:
            raise ValueError("observe a DRM_temp first")
        return subtask_order(self.goal, self._temp)
