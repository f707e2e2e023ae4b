"""``sketchbot tactile detect``: slip occurrence, displacement and velocity of a recorded tactile array (issue 15).

FRAMES is a ``.npy`` of shape (T, M, N) or a CSV with a time column and M·N values per row (``--shape``, 14x6
by default). Prints the onset and the final displacement; ``--json`` writes the per-frame record (DESIGN.md),
``--plot`` a PNG like Fig. 5.6-5.17. Exit 2 on bad input (unreadable file, wrong shape, NaN, a rate <= 0, K < 2).
"""

from __future__ import annotations

import json
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from app.cli._app import cli, guarded

tactile = typer.Typer(help="Slip detection and slip velocity from tactile arrays (chapter 5).", no_args_is_help=True)
cli.add_typer(tactile, name="tactile")


class Method(StrEnum):
    correlation = "correlation"  # eq. 5.1-5.6 with sub-taxel refinement and key frames
    integer = "integer"  # the seed's exact method: integer peak against the first frame
    force = "force"  # baseline: change of the total force
    flow = "flow"  # baseline: Farneback optical flow


def run_detect(
    frames_path: Path, rate: float | None, taxel_mm: float, k: int, eps: float, shape: str, method: Method,
    max_bytes: int, noise: float | None = None,
):  # type: ignore[no-untyped-def] # noqa: ANN201 - a SlipTrack (imported lazily: --help stays fast)
    from app.tactile.recording import load_recording, parse_shape
    from app.tactile.slip import SlipParams, detect_with

    params = SlipParams(k=k, eps=eps, taxel_mm=taxel_mm, noise=noise)
    rec = load_recording(frames_path, rate_hz=rate, shape=parse_shape(shape), max_bytes=max_bytes)
    return detect_with(method.value, rec.frames, rec.rate_hz, params, time_s=rec.time_s), rec


@tactile.command("detect")
@guarded
def detect_cmd(
    frames: Annotated[Path, typer.Argument(help="The recording: .npy (T, M, N) or .csv (time, M·N values per row).")],
    rate: Annotated[
        float | None, typer.Option("--rate", help="Sampling rate in Hz (a CSV's time column gives it if omitted).")
    ] = None,
    taxel_mm: Annotated[float, typer.Option("--taxel-mm", help="Taxel pitch d_taxel in mm (eq. 5.4).")] = 3.4,
    k: Annotated[int, typer.Option("--k", help="Coefficients per FFT, K (eq. 5.2).")] = 4,
    eps: Annotated[float, typer.Option("--eps", help="Threshold on |F[1]| (eq. 5.2).")] = 5e-3,
    shape: Annotated[str, typer.Option("--shape", help="Pad shape MxN of a CSV's frames (M: the long side).")] = "14x6",
    method: Annotated[
        Method, typer.Option("--method", help="Our method, the seed's (integer), or a baseline.")
    ] = Method.correlation,
    json_out: Annotated[
        Path | None, typer.Option("--json", help="Write the per-frame record here ('-': stdout).")
    ] = None,
    plot: Annotated[Path | None, typer.Option("--plot", help="Write a PNG of the plots here.")] = None,
    truth: Annotated[
        Path | None, typer.Option("--truth", help="JSON with time_s, displacement_mm, velocity_mm_s, onset_s to plot.")
    ] = None,
    max_mb: Annotated[float, typer.Option("--max-mb", help="Largest recording read, in MB.")] = 1024.0,
    noise: Annotated[
        float | None,
        typer.Option("--noise", help="The sensor's noise per taxel, in the signal's unit (default: estimated)."),
    ] = None,
) -> None:
    """Detect slip (eq. 5.1-5.2), slip displacement and velocity (eq. 5.3-5.6) in a tactile recording."""
    track, rec = run_detect(frames, rate, taxel_mm, k, eps, shape, method, int(max_mb * 1e6), noise)
    doc = track.to_json()
    doc["rate_hz"] = rec.rate_hz
    doc["shape"] = list(rec.frames.shape[1:])  # as the API's answer
    if json_out is not None:
        text = json.dumps(doc)
        if str(json_out) == "-":
            typer.echo(text)
        else:
            json_out.write_text(text)
    if plot is not None:
        from app.tactile.plots import Truth, plot_track

        t = None
        if truth is not None:
            try:
                t = Truth.from_json(json.loads(truth.read_text()))
            except json.JSONDecodeError as exc:
                from app.errors import SketchbotInputError

                raise SketchbotInputError(f"{truth}: not JSON ({exc})") from None
        plot.write_bytes(plot_track(track, t, title=f"{frames.name} ({track.method})"))
    if str(json_out) != "-":
        t_, m, n = rec.frames.shape
        d = track.displacement_mm[-1]
        speed = float(abs(track.velocity_mm_s).max())
        onset = "no slip" if track.onset_s is None else f"slip onset at {track.onset_s:.3f} s"
        typer.echo(f"{frames.name}: {t_} frames of {m}x{n} at {rec.rate_hz:g} Hz ({track.method}): {onset}; "
                   f"{int(track.slip.sum())} frames flagged; final displacement [v, h] = [{d[0]:.2f}, {d[1]:.2f}] "
                   f"mm; peak speed {speed:.2f} mm/s")
