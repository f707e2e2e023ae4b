"""Dependency relation matrix (DRM): subtask / placement order and the task monitor.

Two uses of the same matrix (dissertation sections 2.4.3 and 4.4.2):

- **Scene layout** (eq. 4.1-4.4): one row and column per object, plus the context as object 0.
  ``[DRM]_ij = 2`` when object i depends on object j (i is an agent of a relation frame whose theme is j;
  every object depends on the context), ``-2`` for the converse, ``1`` when they are not dependent and ``0``
  on the diagonal. The symmetry rule (eq. 4.2) and transitivity (eq. 4.3) are applied until no element
  changes; the row sums f(DRM) (eq. 4.4) ordered ascending give the placement order. Ties are broken by the
  matrix index, which is the order of mention (the context first, then the entities as the language stage
  lists them, in order of first mention).
- **Task planner** (eq. 2.3-2.9): values ``on/under = +-2`` and ``in/around = +-3`` (eq. 2.3),
  ``DRM_error = DRM_goal - DRM_temp`` (eq. 2.7), the subtask order from f(DRM_error) (eq. 2.8) and the
  Lyapunov-like monitor ``V(k) = ||DRM_goal - DRM_temp||^2`` (eq. 2.9) with a replanning flag when
  ``Delta V > 0``.

Sign convention: the dissertation's text ("the more items on which an object's position is dependent, the
more positive numbers in the corresponding row") and its castle example (On(W4, W1) gives
``[DRM_goal]_41 = 2``) both read ``+2`` as "row object depends on (is on) column object"; we follow them.

Contradictions surface as :class:`DRMConflict` from :func:`close_drm`; the scene side turns them into a
:class:`app.errors.SketchbotInputError` that names the sentences involved (see
:func:`app.layout.dependencies.resolve_dependencies`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from graphlib import CycleError, TopologicalSorter
from itertools import pairwise

import numpy as np

from app.errors import SketchbotInputError
from app.language.model import Description, Relation, RelationFrame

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


# --- scene side (section 4.4.2) ---------------------------------------------------------------------------

#: DRM node id of the context (row / column 0 of a scene DRM); never an entity id.
CONTEXT_NODE = "@context"

#: The relation with agent and theme swapped ("A left of B" == "B right of A").
INVERSE: dict[Relation, Relation] = {
    Relation.LEFT_OF: Relation.RIGHT_OF,
    Relation.RIGHT_OF: Relation.LEFT_OF,
    Relation.ABOVE: Relation.BELOW,
    Relation.BELOW: Relation.ABOVE,
    Relation.ON: Relation.UNDER,
    Relation.UNDER: Relation.ON,
    Relation.IN_FRONT_OF: Relation.BEHIND,
    Relation.BEHIND: Relation.IN_FRONT_OF,
    Relation.IN: Relation.AROUND,
    Relation.AROUND: Relation.IN,
    Relation.NEXT_TO: Relation.NEXT_TO,
    Relation.NEAR: Relation.NEAR,
}

#: Strict orders a relation states between agent and theme, per axis: (axis, agent_first).
#: "A left of B" puts A before B on the horizontal axis; a cycle on one axis is a contradiction.
_AXIS: dict[Relation, tuple[str, bool]] = {
    Relation.LEFT_OF: ("horizontal", True),
    Relation.RIGHT_OF: ("horizontal", False),
    Relation.ABOVE: ("vertical", True),
    Relation.ON: ("vertical", True),
    Relation.BELOW: ("vertical", False),
    Relation.UNDER: ("vertical", False),
    Relation.IN_FRONT_OF: ("depth", True),
    Relation.BEHIND: ("depth", False),
    Relation.IN: ("containment", True),
    Relation.AROUND: ("containment", False),
}


@dataclass(frozen=True)
class Constraint:
    """A placement constraint: ``agent`` is placed relative to ``themes`` by ``relation``.

    Usually one relation frame as written; when the frame would close a dependency cycle it is restated
    from the other side (``reversed`` is True, relation inverted) so that the DRM stays acyclic.
    """

    agent: str
    relation: Relation
    themes: tuple[str, ...]
    frame: int  # index into Description.frames
    reversed: bool = False


@dataclass(frozen=True)
class SceneDRM:
    """The scene DRM (eq. 4.1-4.4): node 0 is the context, then the entities in order of mention."""

    nodes: tuple[str, ...]
    drm: np.ndarray
    order: tuple[str, ...]  # node ids, f(DRM) ascending, context first
    constraints: tuple[Constraint, ...]

    @property
    def f(self) -> np.ndarray:
        return f_drm(self.drm)


def _sentence_of(description: Description, frame: RelationFrame) -> str:
    k = frame.sentence
    if 0 <= k < len(description.sentences):
        return f"sentence {k + 1} ({description.sentences[k].strip()!r})"
    return f"sentence {k + 1}"


def _cycle_frames(n: int, edges: list[tuple[int, int, int]]) -> list[int]:
    """Frame indices of one directed cycle in the edge list (a, b, frame); [] when acyclic.

    graphlib's depth-first search visits the nodes in index order and each node's edges in list order, so
    the cycle named is the first one met in that order; between two nodes the first frame that relates
    them stands for the edge.
    """
    sorter: TopologicalSorter[int] = TopologicalSorter()
    for node in range(n):
        sorter.add(node)
    for a, b, _ in edges:
        sorter.add(b, a)  # b after a: the search follows a -> b
    try:
        sorter.prepare()
    except CycleError as err:
        nodes: list[int] = err.args[1]
    else:
        return []
    first: dict[tuple[int, int], int] = {}
    for a, b, frame in edges:
        first.setdefault((a, b), frame)
    return [first[edge] for edge in pairwise(nodes)]


def _contradiction(description: Description, frames: list[int], what: str) -> SketchbotInputError:
    parts = []
    for fi in sorted(set(frames)):
        fr = description.frames[fi]
        a = description.entity(fr.agent).text or fr.agent
        t = " and ".join(description.entity(t).text or t for t in fr.themes)
        parts.append(f"{a} {fr.relation.value.replace('_', ' ')} {t} in {_sentence_of(description, fr)}")
    sentences = sorted({description.frames[fi].sentence + 1 for fi in frames})
    return SketchbotInputError(
        f"contradictory relations ({what}): " + "; ".join(parts) + ". Change one of them.",
        sentences=sentences,
    )


def check_consistency(description: Description) -> None:
    """Reject descriptions whose relations contradict each other (section 4.4.2, eq. 4.2-4.3).

    Per axis (horizontal, vertical, depth, containment) the relations state strict orders; a DRM of each
    order is closed with the symmetry and transitivity rules, and a conflict (A on B and B on A, or a cycle
    A left of B left of C left of A) raises :class:`SketchbotInputError` naming the sentences involved.
    """
    index = {e.id: k for k, e in enumerate(description.entities)}
    n = len(index)
    axes: dict[str, list[tuple[int, int, int]]] = {}
    for fi, fr in enumerate(description.frames):
        if fr.relation not in _AXIS or len(fr.themes) != 1:
            continue
        if fr.agent not in index or fr.theme not in index:
            continue
        a, b = index[fr.agent], index[fr.theme]
        if a == b:
            raise _contradiction(description, [fi], "an object related to itself")
        axis, first = _AXIS[fr.relation]
        axes.setdefault(axis, []).append((a, b, fi) if first else (b, a, fi))
    for axis, edges in axes.items():
        d = initial_drm(n)
        for a, b, _ in edges:
            d[a, b] = DEPENDENT
        try:
            close_drm(d)
        except DRMConflict:
            cyc = _cycle_frames(n, edges)
            raise _contradiction(description, cyc or [e[2] for e in edges], f"{axis} order") from None


def scene_drm(description: Description) -> SceneDRM:
    """Build, close and order the scene DRM of a description (eq. 4.1-4.4).

    Every entity depends on the context (node 0). Each relation frame makes its agent depend on its themes,
    in order of mention; a frame whose theme already depends (transitively) on its agent is restated from
    the theme's side with the inverse relation (e.g. "B is right of A" after "A is left of B" adds nothing
    new and must not close a cycle). Geometric contradictions are rejected first by
    :func:`check_consistency`. Frames naming unknown entities raise :class:`SketchbotInputError`.
    """
    ids = [e.id for e in description.entities]
    if len(set(ids)) != len(ids):
        raise SketchbotInputError("duplicate entity ids in the description")
    index = {e: k + 1 for k, e in enumerate(ids)}
    for fr in description.frames:
        for x in (fr.agent, *fr.themes):
            if x not in index:
                raise SketchbotInputError(f"relation frame names an unknown object {x!r}")
        if len(fr.themes) != (2 if fr.relation == Relation.BETWEEN else 1):
            raise SketchbotInputError(f"relation {fr.relation.value!r} needs "
                                      f"{'two themes' if fr.relation == Relation.BETWEEN else 'one theme'}")
    check_consistency(description)
    n = len(ids) + 1
    reach = np.zeros((n, n), dtype=bool)  # reach[i, j]: i depends (transitively) on j

    def add(a: int, b: int) -> None:  # a depends on b: so does everything that depends on a, on all b needs
        src = reach[:, a].copy()
        src[a] = True
        dst = reach[b, :].copy()
        dst[b] = True
        np.logical_or(reach, np.outer(src, dst), out=reach)

    reach[1:, 0] = True  # every object depends on the context
    constraints: list[Constraint] = []
    for fi, fr in enumerate(description.frames):
        a = index[fr.agent]
        ts = [index[t] for t in fr.themes]
        if any(t == a for t in ts):
            raise _contradiction(description, [fi], "an object related to itself")
        if not any(reach[t, a] for t in ts):
            for t in ts:
                add(a, t)
            constraints.append(Constraint(fr.agent, fr.relation, fr.themes, fi))
        elif len(ts) == 1:
            add(ts[0], a)
            constraints.append(Constraint(fr.theme, INVERSE[fr.relation], (fr.agent,), fi, reversed=True))
        # a "between" frame whose agent already carries a theme is only checked, not used for placement
    d = initial_drm(n)
    d[reach] = DEPENDENT
    closed = close_drm(d)
    nodes = (CONTEXT_NODE, *ids)
    order = tuple(nodes[i] for i in drm_order(closed))
    return SceneDRM(nodes=nodes, drm=closed, order=order, constraints=tuple(constraints))
