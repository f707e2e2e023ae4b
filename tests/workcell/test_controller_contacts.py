"""Contacts that are not obstacles, and backing off from those that are (bench castle seeds 8, 23, 34).

The fingers reaching down a small block's sides graze the big block it stands on; a hand next to a stack must
come down clear of it; an arm forced to the stationary state backs off up and away from what it touched, not
back along its last motion (which can be down onto the stack it has just built).
"""

from __future__ import annotations

import numpy as np

from app.workcell.controller import BACK_OFF, HAND_BOTTOM, HAND_HALF_DEPTH, Controller, _Interrupted
from app.workcell.world import ScenarioBuilder, World
from tests.workcell.test_controller import assert_supervised


def test_a_small_block_is_picked_off_a_big_one_without_a_blocked_exception() -> None:
    scenario = (
        ScenarioBuilder("small_on_big")
        .block("red", "red", "big", at=(0.52, 0.0))
        .block("grey", "grey", "small", on="red")
        .build()
    )
    w = World(scenario)
    c = Controller(w)
    assert c._support_of("grey") == {"red"}
    assert c._support_of("red") == set()  # the table is not an object; the fingers may always graze it
    out = c.pick("grey")
    assert out.success, out.reason
    assert not [e for e in out.exceptions if "blocked" in e], out.exceptions
    assert_supervised(c.trace)


def test_the_grasp_moves_the_hand_clear_of_a_taller_neighbour() -> None:
    # A big block lying beside a stack (the castle's red with the yellow on it): at yaw 90° the fingers close
    # along x, the hand's 3.5 cm half-depth reaches across y onto the yellow block standing taller than it.
    scenario = (
        ScenarioBuilder("beside_a_stack")
        .block("red", "red", "big", at=(0.52, 0.0))
        .block("yellow", "yellow", "small", on="red")
        .block("green", "green", "big", at=(0.52, 0.053))
        .build()
    )
    w = World(scenario)
    c = Controller(w)
    centre = w.position("green")
    grasp = c._grasp_point("green", np.pi / 2)
    assert grasp[1] > centre[1] + 0.003  # shifted across the finger axis, away from the stack
    assert abs(grasp[0] - centre[0]) < 1e-6  # not along it: the pads stay on the faces
    assert grasp[1] - centre[1] <= 0.025 - 0.0145  # within the object's face
    lo, hi = w.aabb("yellow")
    hand_clear = (grasp[1] - HAND_HALF_DEPTH) - hi[1] > 0 or grasp[2] + HAND_BOTTOM > hi[2]
    assert hand_clear or grasp[2] > centre[2]  # what the shift could not clear, a higher grasp does
    # with nothing near, the grasp point is the centre
    alone = World(ScenarioBuilder("alone").block("green", "green", "big", at=(0.5, 0.1)).build())
    assert np.allclose(Controller(alone)._grasp_point("green", 0.0), alone.position("green"))


def test_the_back_off_goes_up_and_away_from_a_touched_block_never_down() -> None:
    scenario = ScenarioBuilder("one").block("red", "red", "big", at=(0.52, 0.0)).build()
    w = World(scenario)
    c = Controller(w)
    tcp = np.asarray(w.arm.tcp()[0])
    goal = c._back_off_goal(_Interrupted("blocked", "finger touched red", blocker="red", link=9))
    step = goal - tcp
    assert step[2] > 0.8 * BACK_OFF * 0.89  # mostly up (up + half a unit away, normalised: z ≥ 0.89)
    assert np.linalg.norm(step) <= BACK_OFF + 1e-9
    # an unknown contact: straight up
    up = c._back_off_goal(_Interrupted("blocked", "touched something", blocker=None))
    assert np.allclose(up - tcp, (0.0, 0.0, BACK_OFF))
