"""``sketchbot workcell run | list | teach | skills``: a workcell scenario from the shell (issues 13, 14).

``run`` builds the scenario's physics world, gives the command (the scenario's own unless ``--command``) with the
scenario's disturbances (or those of ``--disturb``), and prints the trace: plans, every DES event with the
supervisor state before and after, V(k) after every subtask, what people did. ``--json`` prints the run record
instead. Exit codes: 0 the goal was reached; 2 bad input (unknown scenario, bad disturbance, a command that is
refused or needs an answer: the question is the message); 1 the robot tried and failed (the reason is printed).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from app.cli._app import cli, fail, guarded, load_settings

#: Disturbances whose text arguments are ids of the tabletop's objects (world.World.swap / move / knock_off).
OBJECT_DISTURBANCES = ("swap", "move", "knock_off")

workcell = typer.Typer(help="The robot workcell of chapter 2: commands under a discrete-event supervisor.",
                       no_args_is_help=True)  # fmt: skip
cli.add_typer(workcell, name="workcell")


def trace_lines(rec) -> list[str]:  # type: ignore[no-untyped-def] # noqa: ANN001 - a RunRecord, imported lazily
    """The run as lines in the order things happened: plans, operations, DES events, V(k), disturbances.

    Sorted by simulated time, then by the operation a line belongs to (the last event of one operation and the
    start of the next share a time step), then by its place in an operation.
    """
    rows: list[tuple[float, float, float, str]] = []  # (time, operation, place in it, line)
    before = {p.index: sum(o.plan < p.index for o in rec.operations) for p in rec.plans}
    for p in rec.plans:
        ops = "; ".join(o.text for o in p.operations) or "nothing to do"
        at = before[p.index] - 0.5
        rows.append((p.time, at, 0, f"{p.time:8.3f}s PLAN {p.index} ({p.reason}): {' '.join(p.order)} -> {ops}"))
        if p.index == 0 and p.objects:
            rows.append((p.time, at, 0.1, f"{'':9} f(DRM_error) = {p.f} over {' '.join(p.objects)}"))
    for m in rec.monitor:
        if m.k == 0:
            rows.append((m.time, before.get(m.plan, 0) - 0.5, 0.5, f"{m.time:8.3f}s V(0) = {m.v:g} (plan {m.plan})"))
        elif m.replan:
            line = f"{m.time:8.3f}s   replan: V({m.k}) = {m.v:g}, Delta V = {m.delta_v:+g}"
            rows.append((m.time, before.get(m.plan, 0) + m.k - 1, 3.5, line))
    for o in rec.operations:
        rows.append(
            (
                o.start_time,
                o.index,
                1,
                f"{o.start_time:8.3f}s OPERATION {o.index}: {o.operation.text if o.operation else o.steps[0].call}",
            )
        )
        status = "done" if o.success else f"failed: {o.reason}"
        v = "" if o.v is None else f", V = {o.v:g}"
        rows.append((o.end_time, o.index, 3, f"{o.end_time:8.3f}s   -> {status}{v}"))
    op_of = []
    current = -1.0
    for e in rec.events:
        current = float(e.operation) if e.operation is not None else current
        op_of.append(current)
        ok = "" if e.enabled or rec.mode != "supervised" else "  [NOT ENABLED IN S]"
        detail = f" {e.detail}" if e.detail else ""
        rows.append((e.time, current, 2, f"{e.time:8.3f}s   {e.source} --{e.event}{detail}--> {e.target}{ok}"))
    for d in rec.disturbances:
        at = max((op_of[k] for k, e in enumerate(rec.events) if e.time <= d.time), default=-1.0)
        rows.append((d.time, at, 2, f"{d.time:8.3f}s DISTURBANCE ({d.trigger}) {d.kind}: {d.note}"))
    for s in rec.snapshots:
        at = op_of[s.event_index] if s.event_index is not None and s.event_index < len(op_of) else -1.0
        rows.append(
            (s.time, at if s.moment != "end" else float("inf"), 6, f"{s.time:8.3f}s   snapshot {s.moment}: {s.path}")
        )
    rows.sort(key=lambda r: (round(r[0], 6), r[1], r[2]))
    return [r[3] for r in rows]


@workcell.command("run")
@guarded
def run(
    scenario: Annotated[
        str, typer.Argument(help="pick_big_brown, grasp_orange, castle, castle_stacked, random_pick, random_stack")
    ],  # fmt: skip
    command: Annotated[
        str | None, typer.Option("--command", "-c", help="the command (default: the scenario's)")
    ] = None,
    disturb: Annotated[
        list[str] | None,
        typer.Option(
            "--disturb",
            "-d",
            help="KIND(ARGS)@WHEN, e.g. 'swap(brown_big,orange)@0.3' (s after the "
            "command starts) or '...@e5' (after the 5th event), or 'random:N'; replaces the scenario's own",
        ),
    ] = None,  # fmt: skip
    calm: Annotated[bool, typer.Option("--calm", help="no disturbances at all")] = False,
    seed: Annotated[int, typer.Option("--seed", min=0, help="world seed (and the random scenarios' draw)")] = 0,
    snapshots: Annotated[Path | None, typer.Option("--snapshots", help="write camera PNGs of key moments here")] = None,
    open_loop: Annotated[bool, typer.Option("--open-loop", help="the baseline: first plan, no supervisor")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="print the run record as JSON")] = False,
) -> None:
    """Run a command on a workcell scenario and print its event trace."""
    from app.workcell.scenarios import task
    from app.workcell.session import RANDOM_SPEC, ScheduledDisturbance, Session, parse_disturbance

    t = task(scenario, seed)
    specs: list[ScheduledDisturbance] = []
    random_count = 0
    for d in disturb or []:
        m = RANDOM_SPEC.match(d)
        if m:
            random_count += int(m["n"])
        else:
            specs.append(parse_disturbance(d))
    if random_count > 20:
        raise fail("random:N takes at most 20 disturbances")
    # a disturbance that names an object the tabletop lacks is a typo, known before anything moves: refused
    # here rather than reported as 'refused' in the middle of the trace of a run that then goes on undisturbed
    ids = [o.id for o in t.scenario.objects]
    for s in specs:
        named = s.disturbance.args if s.disturbance.kind in OBJECT_DISTURBANCES else ()
        unknown = [a for a in named if isinstance(a, str) and a not in ids]
        if unknown:
            raise fail(
                f"{s.disturbance.kind}: no object {unknown[0]!r} on the {t.name} tabletop (objects: {', '.join(ids)})"
            )
    chosen = [] if calm else (specs if disturb else list(t.disturbances))
    session = Session(t, seed=seed, snapshot_dir=snapshots, mode="open_loop" if open_loop else "supervised")
    try:
        rec = session.run(command, chosen, random_count=0 if calm else random_count)
    finally:
        session.close()
    if as_json:
        typer.echo(rec.model_dump_json(indent=2))
    else:
        typer.echo(f"scenario {t.name} (seed {seed}), {rec.mode}: {rec.command!r}")
        for line in trace_lines(rec):
            typer.echo(line)
        typer.echo(
            f"{rec.status}: {rec.message}  [{len(rec.events)} events, {rec.exceptions} exception(s), "
            f"{len(rec.plans)} plan(s), {rec.sim_seconds:.2f} s simulated, {rec.wall_seconds:.2f} s wall]"
        )
    if rec.status in ("refused", "question", "busy"):
        raise fail(rec.message, 2)
    if rec.status == "failed":
        raise fail(rec.message, 1)


@workcell.command("list")
@guarded
def list_scenarios() -> None:
    """The named scenarios and what they do."""
    from app.workcell.scenarios import GENERATORS, TASKS

    for name, make in TASKS.items():
        t = make()
        typer.echo(f"{name:16} {t.summary}\n{'':16} command: {t.command!r}")
    for name, gen in GENERATORS.items():
        typer.echo(f"{name:16} seeded (--seed N), e.g. seed 0: {gen(0).command!r}")


@workcell.command("teach")
@guarded
def teach(
    lesson: Annotated[Path, typer.Argument(help="a text file: one utterance a line (blank lines, # comments skipped)")],
    scenario: Annotated[str, typer.Option("--scenario", "-s", help="the tabletop of the lesson")] = "sort_lesson",
    seed: Annotated[int, typer.Option("--seed", min=0, help="world seed")] = 0,
    snapshots: Annotated[Path | None, typer.Option("--snapshots", help="write camera PNGs of key moments here")] = None,
) -> None:
    """A scripted conversation (chapter 3): commands, "yes", the lesson's steps, "done"; what the robot learns is
    kept in the knowledge base under SKETCHBOT_DATA_DIR and used by later runs. Exit 2 when a lesson ends without
    a skill learned (refused, cancelled) or a command fails."""
    from app.store import SkillStore
    from app.workcell.scenarios import task
    from app.workcell.session import Session
    from app.workcell.teaching import InteractionManager, SessionWorkcell

    utterances = [u.strip() for u in lesson.read_text(encoding="utf-8").splitlines()]
    utterances = [u for u in utterances if u and not u.startswith("#")]
    if not utterances:
        raise fail(f"{lesson}: no utterance in it (one a line)")
    t = task(scenario, seed)
    store = SkillStore(load_settings().data_dir)
    session = Session(t, seed=seed, snapshot_dir=snapshots)
    worst = 0
    try:
        manager = InteractionManager(SessionWorkcell(session), store)
        for u in utterances:
            reply = manager.say(u)
            typer.echo(f"> {u}\n< [{reply.mode}] {reply.text}")
            if reply.status in ("failed", "refused", "cancelled"):
                worst = 2
        if manager.mode != "action execution":
            typer.echo(f"(the conversation ends in {manager.mode} mode: nothing more is learned)")
            worst = 2
    finally:
        session.close()
        store.close()
    if worst:
        raise typer.Exit(worst)


@workcell.command("skills")
@guarded
def skills(
    export: Annotated[Path | None, typer.Option("--export", help="write every taught skill to this JSON file")] = None,
    load: Annotated[Path | None, typer.Option("--import", help="add the skills of this JSON file (a list)")] = None,
    replace: Annotated[bool, typer.Option("--replace", help="with --import: replace skills of the same name")] = False,
    delete: Annotated[str | None, typer.Option("--delete", help="forget the skill of this name")] = None,
) -> None:
    """The knowledge base: the primitive skills and the taught ones (precondition → postcondition); export, import
    and delete taught ones."""
    import json

    from pydantic import ValidationError

    from app.store import SkillStore
    from app.workcell.primitives import PRIMITIVE_SKILLS
    from app.workcell.skills import SkillRecord
    from app.workcell.teaching import command_key

    store = SkillStore(load_settings().data_dir)
    try:
        if delete is not None:
            store.delete(command_key(delete))
            typer.echo(f"forgot {delete!r}")
        if load is not None:
            try:
                records = [SkillRecord.model_validate(r) for r in json.loads(load.read_text(encoding="utf-8"))]
            except (json.JSONDecodeError, TypeError, ValidationError) as err:
                raise fail(f"{load}: not a list of skill records ({str(err).splitlines()[0]})") from None
            for r in records:
                r.skill()  # every state is Table 2.2 over the skill's variables, before anything is stored
            for r in records:
                store.put(command_key(r.name), {**r.model_dump(), "source": "imported"}, replace=replace)
            typer.echo(f"imported {len(records)} skill(s)")
        rows = store.all()
        if export is not None:
            export.write_text(json.dumps([row.record for row in rows], indent=2, ensure_ascii=False), encoding="utf-8")
            typer.echo(f"wrote {len(rows)} skill(s) to {export}")
        for primitive in PRIMITIVE_SKILLS:
            typer.echo(f"{primitive.name}: {primitive.describe()}  [primitive]")
        for row in rows:
            skill = SkillRecord.model_validate(row.record).skill()
            asked = f" (asked for as {row.name!r})" if row.name != skill.name.lower() else ""
            typer.echo(f"{skill.name}{asked}: {skill.describe()}  [{skill.source}, {len(skill.steps)} step(s)]")
    finally:
        store.close()
