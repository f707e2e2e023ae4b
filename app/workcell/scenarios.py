"""Named workcell scenarios: the seed's experiments (section 2.5.2) and seeded random tasks for the bench.

A :class:`Task` is a tabletop (:class:`~app.workcell.world.Scenario`), the command a person gives for it and the
disturbances the experiment makes happen (times in simulated seconds *after the command starts*, or after the K-th
DES event of the command). Named tasks:

- ``pick_big_brown``: Fig. 2.8, "pick up the big brown block on the table"; the big brown and the orange block
  change places while the arm approaches.
- ``grasp_orange``: Fig. 2.9, "grasp the orange block"; a co-worker's forearm blocks the arm on its way and is
  taken away 2.6 s later.
- ``castle``: section 2.5.2.2, the seed's sentence; W1 green, W2 grey, W3 yellow, W4 blue, W5 red scattered on the
  table (the grey and the yellow are small: they stand side by side on the red one, the green bridges them).
- ``castle_stacked``: the same goal from a stacked start (W1 on W4 on W5, W2 on W3): phase I unstacks first.
- ``random_pick`` (seed): 3-5 blocks of random colour and size, "pick up the <words that single one out> block".
- ``random_stack`` (seed): 4-6 blocks, a random goal of towers (2-4 high) said as sentences ("The red block is on
  the blue block."), from a flat or partly stacked random start.

Random tasks draw everything from ``numpy.random.default_rng(seed)``: a seed is the whole episode.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from app.errors import SketchbotInputError
from app.workcell.world import (
    REACH,
    WORKSPACE_X,
    WORKSPACE_Y,
    Disturbance,
    Scenario,
    ScenarioBuilder,
    within_reach,
)

CASTLE_SENTENCE = (
    "A blue workpiece is on top of the green one. The grey and yellow parts are on the red workpiece. "
    "The green workpiece is above the grey and yellow parts."
)
#: The seven workpiece colours of section 2.5 (the table is white).
BLOCK_COLOURS = ("brown", "orange", "blue", "green", "grey", "yellow", "red")
#: Centre-to-centre distance of random starts: a 5 cm block plus the open hand's fingers on either side.
START_CLEARANCE = 0.11
#: Simulated seconds a pick / a pick-and-place takes without disturbances (measured: 2.0 s / about 4 s), the
#: window random disturbances are drawn from.
PICK_SECONDS = 2.0
PLACE_SECONDS = 4.0


@dataclass(frozen=True)
class ScheduledDisturbance:
    """A disturbance and when: ``after`` simulated seconds into the command, or after its ``at_event``-th DES event
    (counted from 1), or ``now`` (before the command starts) when both are None."""

    disturbance: Disturbance
    after: float | None = None
    at_event: int | None = None
    trigger: str = ""

    def describe(self) -> str:
        if self.at_event is not None:
            return f"event {self.at_event}"
        if self.after is not None:
            return f"time +{self.after:g}"
        return "now"


@dataclass(frozen=True)
class Task:
    """A tabletop, the command for it and the experiment's disturbances."""

    name: str
    scenario: Scenario
    command: str
    disturbances: tuple[ScheduledDisturbance, ...] = ()
    #: simulated seconds the task takes undisturbed (window of random disturbances)
    nominal_seconds: float = PICK_SECONDS
    summary: str = ""


def seed_tabletop(name: str = "tabletop") -> Scenario:
    """Fig. 2.8's table: the big brown block, the orange one, a small brown and a small blue."""
    return (
        ScenarioBuilder(name)
        .block("brown_big", "brown", "big", at=(0.50, 0.15))
        .block("orange", "orange", "big", at=(0.55, -0.15))
        .block("brown_small", "brown", "small", at=(0.62, 0.02))
        .block("blue", "blue", "small", at=(0.40, -0.02))
        .build()
    )


def pick_big_brown() -> Task:
    return Task(
        "pick_big_brown",
        seed_tabletop("pick_big_brown"),
        "pick up the big brown block on the table",
        # the first move (to above the target) runs about 0.0-0.66 s into the command
        (ScheduledDisturbance(Disturbance("swap", ("brown_big", "orange")), after=0.3),),
        summary="Fig. 2.8: the target and the orange block change places during the approach",
    )


def grasp_orange() -> Task:
    return Task(
        "grasp_orange",
        seed_tabletop("grasp_orange"),
        "grasp the orange block",
        (
            # a forearm across the straight line from the start pose to above the orange block, at transit height
            ScheduledDisturbance(Disturbance("push_obstacle", (0.52, -0.11, 0.24, 0.55, -0.15)), after=0.1),
            ScheduledDisturbance(Disturbance("remove_obstacle"), after=2.7),
        ),
        summary="Fig. 2.9: a co-worker blocks the arm; it backs off, waits, resumes",
    )


def castle_scenario(name: str = "castle") -> Scenario:
    return (
        ScenarioBuilder(name)
        .block("W1", "green", at=(0.45, 0.20))
        .block("W2", "grey", "small", at=(0.60, 0.22))
        .block("W3", "yellow", "small", at=(0.62, -0.20))
        .block("W4", "blue", at=(0.42, -0.20))
        .block("W5", "red", at=(0.52, 0.0))
        .build(CASTLE_SENTENCE)
    )


def castle() -> Task:
    return Task(
        "castle",
        castle_scenario(),
        CASTLE_SENTENCE,
        nominal_seconds=4 * PLACE_SECONDS,
        summary="Section 2.5.2.2: the block castle from the seed's sentence, parts scattered",
    )


def castle_stacked() -> Task:
    scenario = (
        ScenarioBuilder("castle_stacked")
        .block("W5", "red", at=(0.52, 0.0))
        .block("W4", "blue", on="W5")
        .block("W1", "green", on="W4")
        .block("W3", "yellow", "small", at=(0.60, -0.20))
        .block("W2", "grey", "small", on="W3")
        .build(CASTLE_SENTENCE)
    )
    return Task(
        "castle_stacked",
        scenario,
        CASTLE_SENTENCE,
        nominal_seconds=7 * PLACE_SECONDS,
        summary="The castle from a stacked start (W1 on W4 on W5, W2 on W3): two phases",
    )


def _random_spots(rng: np.random.Generator, n: int, clearance: float = START_CLEARANCE) -> list[tuple[float, float]]:
    """``n`` table positions at least ``clearance`` apart, on a 1 cm grid inside the workspace (with a margin)."""
    xs = np.arange(WORKSPACE_X[0] + 0.02, WORKSPACE_X[1] - 0.05 + 1e-9, 0.01)
    ys = np.arange(WORKSPACE_Y[0] + 0.03, WORKSPACE_Y[1] - 0.03 + 1e-9, 0.01)
    for _ in range(200):
        spots: list[tuple[float, float]] = []
        for _ in range(50 * n):
            p = (float(rng.choice(xs)), float(rng.choice(ys)))
            if all(np.hypot(p[0] - q[0], p[1] - q[1]) >= clearance for q in spots):
                spots.append((round(p[0], 3), round(p[1], 3)))
                if len(spots) == n:
                    return spots
    raise SketchbotInputError(f"no room for {n} objects {clearance:.2f} m apart")  # pragma: no cover


def random_pick(seed: int) -> Task:
    """3-5 blocks; the target is named by the fewest words that single it out (colour, or size and colour)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 6))
    kinds: list[tuple[str, str]] = []
    while len(kinds) < n:  # distinct (colour, size); colours repeat often enough that size matters
        colour = BLOCK_COLOURS[int(rng.integers(0, 4))] if rng.random() < 0.5 else str(rng.choice(BLOCK_COLOURS))
        kind = (colour, "big" if rng.random() < 0.5 else "small")
        if kind not in kinds:
            kinds.append(kind)
    spots = _random_spots(rng, n)
    b = ScenarioBuilder(f"random_pick_{seed}")
    for k, ((colour, size), at) in enumerate(zip(kinds, spots, strict=True)):
        b.block(f"B{k + 1}", colour, size, at=at, yaw=float(rng.uniform(-0.5, 0.5)))
    target = int(rng.integers(n))
    colour, size = kinds[target]
    same_colour = sum(c == colour for c, _ in kinds)
    words = colour if same_colour == 1 else f"{size} {colour}"
    verb = str(rng.choice(["pick up the", "grasp the", "take the"]))
    return Task(
        f"random_pick_{seed}",
        b.build(),
        f"{verb} {words} block",
        summary=f"{n} blocks, pick B{target + 1}",
    )


def random_stack(seed: int) -> Task:
    """4-6 blocks of distinct colours; the goal is towers 2-4 high (a block left over stays where it is); the
    start is flat, or (half the episodes) has one or two blocks stacked on others."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(4, 7))
    colours = [str(c) for c in rng.choice(BLOCK_COLOURS, size=n, replace=False)]
    sizes = ["big" if rng.random() < 0.6 else "small" for _ in range(n)]
    ids = [f"B{k + 1}" for k in range(n)]
    # goal towers, bottom first
    order = [int(i) for i in rng.permutation(n)]
    towers: list[list[int]] = []
    while len(order) >= 2:
        h = int(rng.integers(2, min(4, len(order)) + 1))
        towers.append(order[:h])
        order = order[h:]
    goal = [(t[i + 1], t[i]) for t in towers for i in range(len(t) - 1)]
    # the start: flat, or some blocks on others (never the goal's own pairs: those would already hold)
    on: dict[int, int] = {}
    if rng.random() < 0.5:
        for _ in range(int(rng.integers(1, 3))):
            a, c = (int(v) for v in rng.choice(n, size=2, replace=False))
            if a in on or c in on or a in on.values() or (a, c) in goal:
                continue
            on[a] = c
    bases = [k for k in range(n) if k not in on]
    spots = dict(zip(bases, _random_spots(rng, len(bases)), strict=True))
    b = ScenarioBuilder(f"random_stack_{seed}")
    built: set[int] = set()
    while len(built) < n:  # a block is built after what it stands on
        for k in range(n):
            if k in built or (k in on and on[k] not in built):
                continue
            if k in on:
                b.block(ids[k], colours[k], sizes[k], on=ids[on[k]])
            else:
                b.block(ids[k], colours[k], sizes[k], at=spots[k])
            built.add(k)
    scenario = b.build()
    sentences = [f"The {colours[a]} block is on the {colours[c]} block." for a, c in goal]
    text = " ".join(sentences[i] for i in rng.permutation(len(sentences)))  # given in mixed order
    moves = len(goal) + len(on)
    return Task(
        f"random_stack_{seed}",
        scenario,
        text,
        nominal_seconds=moves * PLACE_SECONDS,
        summary=f"{n} blocks, towers {[[ids[i] for i in t] for t in towers]}, start stacks {len(on)}",
    )


#: The lesson of section 3.4.2 and Fig. 3.5: "sort the beer bottles by colour" shown with two bottles and two
#: containers of their colours. The seed's cylinder boxes are trays here: the workcell's container with walls
#: that perception states In(x, tray) for (a solid cylinder has no inside).
SORT_COMMAND = "Sort the beer bottles by colour"
SORT_LESSON = ("put the red bottle in the red tray", "put the green bottle in the green tray")


def sort_lesson() -> Task:
    scenario = (
        ScenarioBuilder("sort_lesson")
        .add("bottle_red", "bottle", "red", at=(0.45, 0.15))
        .add("bottle_green", "bottle", "green", at=(0.45, -0.15))
        .add("tray_red", "tray", "red", at=(0.62, -0.12))
        .add("tray_green", "tray", "green", at=(0.62, 0.14))
        .build()
    )
    return Task(
        "sort_lesson",
        scenario,
        SORT_COMMAND,
        nominal_seconds=2 * PLACE_SECONDS,
        summary="Fig. 3.5: teach 'sort the beer bottles by colour' with two bottles and two trays",
    )


def sort_new_setup() -> Task:
    """Section 3.4.3: two bottles, three trays (the yellow one has no bottle); while the robot sorts, a yellow
    and a red bottle arrive (event 25 and 26 of the command: during the second bottle's transfer)."""
    scenario = (
        ScenarioBuilder("sort_new_setup")
        .add("b1", "bottle", "red", at=(0.40, -0.18))
        .add("b2", "bottle", "green", at=(0.50, 0.0))
        .add("t_red", "tray", "red", "small", at=(0.62, 0.2))
        .add("t_green", "tray", "green", "small", at=(0.38, 0.2))
        .add("t_yellow", "tray", "yellow", "small", at=(0.62, -0.2))
        .build()
    )
    return Task(
        "sort_new_setup",
        scenario,
        SORT_COMMAND,
        (
            ScheduledDisturbance(Disturbance("arrive", ("b3", "bottle", "yellow")), at_event=25),
            ScheduledDisturbance(Disturbance("arrive", ("b4", "bottle", "red")), at_event=26),
        ),
        nominal_seconds=3 * PLACE_SECONDS,
        summary="Fig. 3.6: the taught sort in a new setup; two more bottles arrive while it runs",
    )


#: Colours the random sorting setups draw from (the bottles' and trays' colours of one setup are distinct).
SORT_COLOURS = ("red", "green", "blue", "yellow", "orange", "brown", "grey")
#: Half widths (m) of a small tray and a bottle, plus the gap kept between two footprints (trays are square: the
#: gap is kept along x or y, not along the line between centres).
_SORT_HALF = {"tray": 0.075, "bottle": 0.03}
_SORT_GAP = 0.02
#: The sorting setups use the whole table the arm reaches (world.REACH), not just the 40 × 60 cm workspace of
#: chapter 2: six 15 cm trays and seven bottles need about 2,300 cm² with their gaps.
SORT_X = (0.25, 0.76)
SORT_Y = (-0.46, 0.46)


def _reachable(p: tuple[float, float], half: float) -> bool:
    return p[0] - half >= REACH[0] and within_reach(*p)


def _sort_spots(rng: np.random.Generator, kinds: list[str]) -> list[tuple[float, float]]:
    """Table positions for ``kinds`` ("tray" / "bottle") whose square footprints keep :data:`_SORT_GAP` apart, all
    within the arm's reach; the trays (the big footprints) are placed first, then the bottles in what is left."""
    xs = np.arange(SORT_X[0], SORT_X[1] + 1e-9, 0.01)
    ys = np.arange(SORT_Y[0], SORT_Y[1] + 1e-9, 0.01)
    grid = [(round(float(x), 3), round(float(y), 3)) for x in xs for y in ys]
    order = sorted(range(len(kinds)), key=lambda i: -_SORT_HALF[kinds[i]])
    for _ in range(200):
        spots: dict[int, tuple[float, float]] = {}
        for i in order:
            kind = kinds[i]
            free = [
                p
                for p in grid
                if _reachable(p, _SORT_HALF[kind])
                and all(
                    max(abs(p[0] - q[0]), abs(p[1] - q[1])) >= _SORT_HALF[kind] + _SORT_HALF[kinds[j]] + _SORT_GAP
                    for j, q in spots.items()
                )
            ]
            if not free:
                break
            spots[i] = free[int(rng.integers(len(free)))]
        if len(spots) == len(kinds):
            return [spots[i] for i in range(len(kinds))]
    raise SketchbotInputError(f"no room for {len(kinds)} trays and bottles")  # pragma: no cover


def random_sort(seed: int) -> Task:
    """A new setup for the taught "sort by colour" (section 3.4.3, randomised): 1-6 bottle/tray pairs of distinct
    colours at random places within the arm's reach, 0-1 distractor (a tray no bottle matches, or a bottle no tray
    matches), and 0-2 disturbances while it runs (two bottles swapped; a bottle of a tray's colour, or of no
    tray's, arriving)."""
    rng = np.random.default_rng([seed, 0x5047])
    n = int(rng.integers(1, 7))
    colours = [str(c) for c in rng.permutation(SORT_COLOURS)]
    pairs, spare = colours[:n], colours[n:]
    distractor = str(rng.choice(["none", "tray", "bottle"]))
    kinds = ["bottle", "tray"] * n + ([] if distractor == "none" else [distractor])
    spots = iter(_sort_spots(rng, kinds))
    b = ScenarioBuilder(f"random_sort_{seed}")
    for k, c in enumerate(pairs):
        b.add(f"bottle_{k + 1}", "bottle", c, at=next(spots))
        b.add(f"tray_{c}", "tray", c, "small", at=next(spots))
    if distractor == "tray":
        b.add(f"tray_{spare[0]}", "tray", spare[0], "small", at=next(spots))
    elif distractor == "bottle":
        b.add("bottle_x", "bottle", spare[0], at=next(spots))
    disturbances: list[ScheduledDisturbance] = []
    for k in range(int(rng.integers(0, 3))):
        at_event = int(rng.integers(5, 5 + 35 * n))  # during the run: a pair takes about 35 DES events
        if rng.random() < 0.5 and n >= 2:
            a, c = rng.choice(n, size=2, replace=False)
            d = Disturbance("swap", (f"bottle_{a + 1}", f"bottle_{c + 1}"))
        else:
            colour = str(rng.choice(pairs + spare[1:2]))  # one with a tray (if it is free then) or one without
            d = Disturbance("arrive", (f"arrival_{k + 1}", "bottle", colour))
        disturbances.append(ScheduledDisturbance(d, at_event=at_event))
    return Task(
        f"random_sort_{seed}",
        b.build(),
        SORT_COMMAND,
        tuple(disturbances),
        nominal_seconds=n * PLACE_SECONDS,
        summary=f"{n} pair(s) {pairs}, distractor {distractor}, {len(disturbances)} disturbance(s)",
    )


#: Named tasks without a seed.
TASKS: dict[str, Callable[[], Task]] = {
    "pick_big_brown": pick_big_brown,
    "grasp_orange": grasp_orange,
    "castle": castle,
    "castle_stacked": castle_stacked,
    "sort_lesson": sort_lesson,
    "sort_new_setup": sort_new_setup,
}
#: Seeded task generators.
GENERATORS: dict[str, Callable[[int], Task]] = {
    "random_pick": random_pick,
    "random_stack": random_stack,
    "random_sort": random_sort,
}


def task(name: str, seed: int = 0) -> Task:
    """The named task (a generator's with ``seed``); unknown names are an input error listing the known ones."""
    if name in TASKS:
        return TASKS[name]()
    if name in GENERATORS:
        return GENERATORS[name](seed)
    known = ", ".join([*TASKS, *GENERATORS])
    raise SketchbotInputError(f"unknown workcell scenario {name!r}; known: {known}")


__all__ = [
    "CASTLE_SENTENCE",
    "GENERATORS",
    "TASKS",
    "ScheduledDisturbance",
    "Task",
    "castle",
    "castle_stacked",
    "grasp_orange",
    "pick_big_brown",
    "random_pick",
    "random_stack",
    "seed_tabletop",
    "task",
]
