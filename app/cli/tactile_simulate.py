"""``sketchbot tactile simulate SCENARIO --out DIR``: a slip experiment of chapter 5 in the physics workcell.

Writes into DIR: ``frames.npy`` (T, 14, 6) and ``frames.csv`` (a ``time_s`` column, then the 84 taxels row by row)
of the left pad, in kPa, at the sensor rate; ``frames_right.npy`` of the right pad; ``truth.json``, the ground truth
from the simulator (per frame: displacement [vertical, horizontal] mm, velocity mm/s, rotation, the slip flag; the
onset and end times, whether the cylinder dropped) with the run's parameters. ``--pictures`` adds camera pictures
of the gripper (start, mid-slide, mid-motion, end) and ``pressure.png``, a strip of pressure images over the run.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from app.cli._app import guarded
from app.cli.tactile import tactile


def pressure_strip(frames: np.ndarray, times: np.ndarray, count: int = 12, scale: int = 14) -> np.ndarray:
    """RGB picture of ``count`` frames spread over the run, side by side (long side vertical, row 0 on top;
    black = no pressure, through red to yellow-white at the run's largest reading)."""
    t = len(frames)
    idx = np.unique(np.linspace(0, t - 1, min(count, t)).round().astype(int))
    top = float(frames.max()) or 1.0
    tiles = []
    for i in idx:
        x = np.clip(frames[i] / top, 0.0, 1.0)
        rgb = np.stack([np.clip(3 * x, 0, 1), np.clip(3 * x - 1, 0, 1), np.clip(3 * x - 2, 0, 1)], axis=-1)
        tile = np.kron(rgb, np.ones((scale, scale, 1)))
        tiles.append(np.pad(tile, ((0, 0), (0, 4), (0, 0)), constant_values=0.35))
    return (np.concatenate(tiles, axis=1) * 255).astype(np.uint8)


@tactile.command("simulate")
@guarded
def simulate(
    scenario: Annotated[
        str,
        typer.Argument(
            help="static, translational, rotational, combined, horizontal, "
            "rotation_I_static|_slip, rotation_II_…, rotation_III_…, "
            "translation_static|_slip"
        ),
    ],  # fmt: skip
    out: Annotated[Path, typer.Option("--out", help="Folder to write into (created if missing).")],
    seed: Annotated[int, typer.Option(min=0, help="Seed of the run's variation and the sensor noise.")] = 0,
    rate: Annotated[float, typer.Option("--rate", help="Sensor sample rate, Hz (the seed: 20 and 47).")] = 20.0,
    noise: Annotated[float, typer.Option("--noise", help="Sensor noise, kPa (standard deviation).")] = 0.5,
    pictures: Annotated[bool, typer.Option("--pictures", help="Also write camera and pressure PNGs.")] = False,
) -> None:
    """Simulate a slip scenario: tactile frames (.npy, .csv) and the simulator's ground truth (truth.json)."""
    from PIL import Image

    from app.tactile.recording import Recording, save_csv, save_npy
    from app.workcell.slip_scenarios import simulate as run_scenario

    run = run_scenario(scenario, seed=seed, rate_hz=rate, noise_kpa=noise, picture_view="gripper" if pictures else None)
    out.mkdir(parents=True, exist_ok=True)
    for pad, name in (("left", "frames"), ("right", "frames_right")):
        rec = Recording(frames=run.frames[pad], rate_hz=run.rate_hz, time_s=run.time_s)
        save_npy(out / f"{name}.npy", rec)
        if pad == "left":
            save_csv(out / f"{name}.csv", rec)  # the format `tactile detect` reads
    (out / "truth.json").write_text(json.dumps(run.truth_json(), indent=1), encoding="utf-8")
    if pictures:
        for moment, rgb in run.pictures.items():
            Image.fromarray(rgb).save(out / f"camera_{moment}.png")
        Image.fromarray(pressure_strip(run.frames["left"], run.time_s)).save(out / "pressure.png")
    tr = run.truth
    onset = "no slip" if tr.onset_s is None else f"slip from {tr.onset_s:.3f} s"
    d = tr.displacement_mm[-1]
    typer.echo(
        f"wrote {out}/ ({len(run.time_s)} frames at {rate:g} Hz; {onset}; final displacement "
        f"[{d[0]:.2f}, {d[1]:.2f}] mm{'; dropped' if tr.dropped else ''})"
    )
