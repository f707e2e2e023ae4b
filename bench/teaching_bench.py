"""Benchmark: a taught skill in new setups (issue 14), the state-based skill vs a macro that replays the lesson.

The skill is taught once, as a person would, on the physics world and from the bottom of the hierarchy
(app.workcell.teaching, section 3.4.2): with the gripper moved to the red bottle, "pick up" is unknown, "yes",
"close the gripper", "lift", "done"; "put" likewise ("lower it", "open the gripper", "retract"); then "Sort the
beer bottles by colour" is unknown, "yes", and the steps of Fig. 3.5 using the taught "pick up" and "put" (move to
the red bottle, pick it up, put it in the red tray; the same for green), "done". Then, on each seeded new setup
(app.workcell.scenarios.random_sort: 1-6 pairs of distinct colours at random places within the arm's reach, 0-1
distractor, 0-2 disturbances while it runs: swapped bottles, bottles arriving):

- **state-based**: the learned skill instantiated in the world and run by the supervised controller
  (Session.achieve), instantiated again after every subtask;
- **macro**: the lesson's instructions replayed as they were said, the objects re-bound by their names ("the red
  bottle", "the red tray"), each on the same supervised controller; the disturbances during the first.

Success, judged from the final perception: every tray whose colour some bottle on the table has holds one bottle of
its colour, and no bottle is in a tray of another colour. Printed: success per method, its failures by class, wall
time. Target (issue 14): state-based >= 95 %.

    .venv/bin/python bench/teaching_bench.py --setups 100
    .venv/bin/python bench/teaching_bench.py --setups 10 --out teaching.json
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.store import SkillStore  # noqa: E402
from app.workcell.scenarios import SORT_COMMAND, random_sort, task  # noqa: E402
from app.workcell.session import Session, vision  # noqa: E402
from app.workcell.skills import Skill  # noqa: E402
from app.workcell.teaching import InteractionManager, SessionWorkcell  # noqa: E402

TARGET = 0.95


#: The conversation that teaches "pick up" from the primitive skills, then the sort with it.
LESSONS = (
    "move to the red bottle", "pick up", "yes", "close the gripper", "lift", "done",
    "put", "yes", "lower it", "open the gripper", "retract", "done",
    SORT_COMMAND, "yes",
    "move to the red bottle", "pick it up", "put it in the red tray",
    "move to the green bottle", "pick it up", "put it in the green tray",
    "done",
)  # fmt: skip


def teach() -> Skill:
    with tempfile.TemporaryDirectory() as kb:
        store = SkillStore(Path(kb))
        session = Session(task("sort_lesson"), seed=0)
        try:
            manager = InteractionManager(SessionWorkcell(session), store)
            replies = [manager.say(u) for u in LESSONS]
            failed = [(u, r.text) for u, r in zip(LESSONS, replies, strict=True) if r.status in ("failed", "refused")]
            if failed:
                raise SystemExit(f"the lesson went wrong: {failed}")
        finally:
            session.close()
            store.close()
    if replies[-1].skill is None or replies[-1].skill.uses != ("pick up", "put"):
        raise SystemExit(f"the lesson did not teach the sort with pick up and put: {replies[-1].text}")
    return replies[-1].skill


def sorted_right(session: Session) -> tuple[bool, str]:
    """(success, why not): the final perception against the colours on the table."""
    seen = vision(session.world)
    attrs = {o.id: o.attributes for o in seen.objects.values()}
    bottles = [o for o, a in attrs.items() if a.shape == "bottle"]
    trays = [o for o, a in attrs.items() if a.shape == "tray"]
    inside = {t: [b for b in bottles if seen.holds(f"In({b},{t})")] for t in trays}
    for t, held in inside.items():
        wrong = [b for b in held if attrs[b].colour != attrs[t].colour]
        if wrong:
            return False, "a bottle in a tray of another colour"
        if any(attrs[b].colour == attrs[t].colour for b in bottles) and len(held) != 1:
            return False, "a tray with a bottle of its colour on the table left empty" if not held else "two in one"
    return True, ""


def episode(skill: Skill, seed: int, method: str) -> dict:
    t = random_sort(seed)
    session = Session(t, seed=seed)
    wall0 = time.perf_counter()
    try:
        if method == "state-based":
            rec = session.achieve(skill, disturbances=t.disturbances)
            messages = [rec.message]
        else:
            messages = []
            for k, step in enumerate(skill.steps):
                rec = session.run(step, t.disturbances if k == 0 else ())
                messages.append(f"{step}: {rec.status} {rec.message}")
        ok, why = sorted_right(session)
    finally:
        session.close()
    return {
        "seed": seed,
        "method": method,
        "summary": t.summary,
        "success": ok,
        "why": why or "",
        "messages": messages,
        "wall_s": time.perf_counter() - wall0,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--setups", type=int, default=100)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    skill = teach()
    print(f"taught: {skill.name}: {skill.describe()}")
    rows = []
    for seed in range(args.first_seed, args.first_seed + args.setups):
        for method in ("state-based", "macro"):
            rows.append(episode(skill, seed, method))
    print(f"\n{args.setups} new setups (seeds {args.first_seed}-{args.first_seed + args.setups - 1})")
    print(f"{'method':12} {'success':>8} {'wall mean s':>12} {'wall max s':>11}  failures")
    for method in ("state-based", "macro"):
        mine = [r for r in rows if r["method"] == method]
        share = sum(r["success"] for r in mine) / len(mine)
        walls = [r["wall_s"] for r in mine]
        causes = Counter(r["why"] for r in mine if not r["success"])
        print(f"{method:12} {share:8.1%} {sum(walls) / len(walls):12.1f} {max(walls):11.1f}  {dict(causes)}")
    state = [r for r in rows if r["method"] == "state-based"]
    for r in state:
        if not r["success"]:
            print(f"  state-based seed {r['seed']} ({r['summary']}): {r['why']}; {r['messages'][-1][:160]}")
    share = sum(r["success"] for r in state) / len(state)
    print(f"target: state-based >= {TARGET:.0%}: {'met' if share >= TARGET else 'NOT met'}")
    if args.out:
        args.out.write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
