"""The DRM matrix code (app.des.drm): eq. 2.3-2.9 with the castle of section 2.5.2.2, closure rules, monitor."""

from __future__ import annotations

import numpy as np
import pytest

from app.des.drm import (
    DRMConflict,
    DRMMonitor,
    close_drm,
    drm_error,
    drm_order,
    f_drm,
    initial_drm,
    lyapunov,
    subtask_order,
    task_drm,
)

# Section 2.5.2.2: On(W4, W1) ^ On(W3, W5) ^ On(W2, W5) ^ On(W1, W3) ^ On(W1, W2), 0-based indices.
CASTLE = [("on", 3, 0), ("on", 2, 4), ("on", 1, 4), ("on", 0, 2), ("on", 0, 1)]
CASTLE_GOAL = np.array([[0, 2, 2, -2, 2], [-2, 0, 1, -2, 2], [-2, 1, 0, -2, 2], [2, 2, 2, 0, 2], [-2, -2, -2, -2, 0]])
CASTLE_ERROR = np.array([[0, 1, 1, -3, 1], [-3, 0, 0, -3, 1], [-3, 0, 0, -3, 1], [1, 1, 1, 0, 1], [-3, -3, -3, -3, 0]])


def test_castle_goal_error_and_order_as_printed() -> None:
    goal = task_drm(5, CASTLE)
    np.testing.assert_array_equal(goal, CASTLE_GOAL)
    init = initial_drm(5)
    np.testing.assert_array_equal(drm_error(goal, init), CASTLE_ERROR)
    np.testing.assert_array_equal(f_drm(drm_error(goal, init)), [0, -5, -5, 4, -12])
    # W5 => W2 => W3 => W1 => W4; W2 / W3 tie, broken by index
    assert subtask_order(goal, init) == [4, 1, 2, 0, 3]


def test_castle_goal_does_not_depend_on_the_order_of_the_states() -> None:
    for perm in ([4, 3, 2, 1, 0], [2, 0, 4, 1, 3]):
        np.testing.assert_array_equal(task_drm(5, [CASTLE[i] for i in perm]), CASTLE_GOAL)


def test_symmetry_rule_mirrors_values_and_leaves_not_dependent_alone() -> None:
    d = initial_drm(3)
    d[0, 1] = 3  # 0 in 1
    closed = close_drm(d)
    assert closed[1, 0] == -3
    assert closed[0, 2] == 1 and closed[2, 0] == 1
    # a 1 whose mirror is set takes minus the mirror (third case of eq. 4.2)
    d = initial_drm(2)
    d[1, 0] = -2
    assert close_drm(d)[0, 1] == 2


def test_transitivity_runs_until_nothing_changes() -> None:
    d = initial_drm(5)
    for i in range(4):
        d[i, i + 1] = 2  # chain 0 on 1 on 2 on 3 on 4
    closed = close_drm(d)
    assert (closed[np.triu_indices(5, 1)] == 2).all()
    assert (closed[np.tril_indices(5, -1)] == -2).all()
    assert drm_order(closed) == [4, 3, 2, 1, 0]


def test_conflicts_are_reported() -> None:
    d = initial_drm(2)
    d[0, 1] = 2
    d[1, 0] = 2  # on each other
    with pytest.raises(DRMConflict):
        close_drm(d)
    d = initial_drm(3)
    d[0, 1] = d[1, 2] = d[2, 0] = 2  # cycle through transitivity
    with pytest.raises(DRMConflict):
        close_drm(d)
    with pytest.raises(DRMConflict):
        task_drm(2, [("on", 0, 1), ("in", 0, 1)])
    with pytest.raises(ValueError, match="unknown task relation"):
        task_drm(2, [("beside", 0, 1)])


def test_monitor_tracks_lyapunov_and_flags_an_increase() -> None:
    goal = task_drm(5, CASTLE)
    temp = initial_drm(5)
    mon = DRMMonitor(goal)
    v0 = mon.observe(temp)
    assert v0.v == lyapunov(goal, temp) == float((CASTLE_ERROR**2).sum())
    assert not v0.replan
    assert mon.order() == [4, 1, 2, 0, 3]
    # W2 and W3 put on W5: the configuration moves toward the goal
    step = temp.copy()
    for i in (1, 2):
        step[i, 4], step[4, i] = 2, -2
    s1 = mon.observe(step)
    assert s1.delta_v < 0 and not s1.replan
    # an abrupt event undoes it: V grows, the monitor asks for replanning
    s2 = mon.observe(temp)
    assert s2.delta_v > 0 and s2.replan
    assert not mon.done
    assert mon.observe(goal).v == 0.0 and mon.done
