"""sketchbot serve | draw | layout: the whole pipeline from a shell."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import typer

from app.cli._app import cli, fail, guarded, load_settings
from app.errors import SketchbotInputError, StorageUnavailableError

# Limits of `sketchbot serve` against slow and idle clients (uvicorn's defaults leave them unbounded). They
# belong in app.settings.Settings (SKETCHBOT_*) once that file is free to change; until then, named here.
#: Connections and requests at once; beyond it uvicorn answers 503 instead of queueing without end.
LIMIT_CONCURRENCY = 512
#: Seconds an idle kept-alive connection stays open between requests.
TIMEOUT_KEEP_ALIVE_S = 5
#: Seconds for a request line and headers to arrive (app.api.server; uvicorn with h11 has no such limit).
HEADER_TIMEOUT_S = 10.0
#: Bytes of request line and headers; h11 answers 400 beyond it (browsers send about 1-2 KiB).
MAX_HEAD_BYTES = 8 * 1024
#: Seconds a shutdown waits for open requests (event streams may never end) before it cancels them.
TIMEOUT_GRACEFUL_SHUTDOWN_S = 10


def _pipeline():  # noqa: ANN202 - imported lazily so `--help` stays fast
    from app.pipeline import Pipeline

    return Pipeline.from_settings(load_settings())  # as the server builds it: same library, data folder, canvas


@cli.command()
@guarded
def serve(
    host: str = typer.Option("127.0.0.1", help="Address to listen on."),
    port: int = typer.Option(8000, min=1, max=65535, help="Port to listen on."),
) -> None:
    """Run the web service and its page (SKETCHBOT_DATA_DIR holds the database and files)."""
    import uvicorn

    from app.api import create_app
    from app.api.server import h11_with_header_timeout
    from app.store import check_writable, open_scene_store

    settings = load_settings()
    try:  # one clear line, exit 2, instead of a traceback from the server's start-up
        check_writable(settings.data_dir)
        if settings.store_is_postgresql:  # reachable (and migrated) before the server says it serves
            open_scene_store(settings.store, settings.data_dir, pool_size=1).close()
    except StorageUnavailableError as exc:
        raise fail(exc.detail, 2) from None
    if settings.broker is not None:  # the distributed deployment: the broker too, in one line
        from app.api.celery_app import redis_client

        try:
            redis_client(settings.broker, timeout_s=3.0).ping()
        except Exception as exc:  # noqa: BLE001 - redis raises several kinds; each means "not reachable"
            raise fail(f"the broker {settings.broker} cannot be reached: {exc}", 2) from None
    typer.echo(f"sketchbot: serving http://{host}:{port}/", err=True)
    uvicorn.run(
        create_app(settings), host=host, port=port, log_level="info",
        http=h11_with_header_timeout(HEADER_TIMEOUT_S),
        limit_concurrency=LIMIT_CONCURRENCY,
        timeout_keep_alive=TIMEOUT_KEEP_ALIVE_S,
        h11_max_incomplete_event_size=MAX_HEAD_BYTES,
        timeout_graceful_shutdown=TIMEOUT_GRACEFUL_SHUTDOWN_S,
    )


@cli.command()
@guarded
def draw(
    text: str = typer.Argument(..., help="The scene, in plain English."),
    edit: list[str] = typer.Option([], "--edit", help="An edit in words, applied in order (repeatable)."),
    seed: int = typer.Option(0, min=0, help="Seed of every random choice."),
    out: Path = typer.Option(..., "--out", help="Folder to write the files into (created if missing)."),
) -> None:
    """Draw a description: writes scene.png, preview.png, drawing.svg, trajectory.json/.csv, program.mod,
    drawing.gcode and scene.json into OUT."""
    pipeline = _pipeline()
    state = pipeline.replay(text, seed, edit)  # the revision the server would store for these words
    out.mkdir(parents=True, exist_ok=True)
    record, files = pipeline.export(state)
    for name, data in files.items():
        (out / name).write_bytes(data)
    for warning in state.warnings:
        typer.echo(f"warning: {warning}", err=True)
    stats = record["drawing"]
    typer.echo(f"wrote {out}/ ({len(state.scene.instances)} objects, {stats.get('strokes', '?')} strokes)")


@cli.command()
@guarded
def layout(
    text: str | None = typer.Argument(None, help="One description (or use --batch)."),
    batch: Path | None = typer.Option(None, "--batch", help="File of descriptions, one per line: JSON Lines out."),
    seed: int = typer.Option(0, min=0, help="Seed of every random choice."),
) -> None:
    """Print the layout object as JSON (one description) or JSON Lines (--batch, one line per input line)."""
    if (text is None) == (batch is None):
        raise fail("give either TEXT or --batch FILE")
    pipeline = _pipeline()
    if text is not None:
        _, lay = pipeline.plan(text, seed)
        typer.echo(json.dumps(lay.to_dict()))
        return
    assert batch is not None
    lines = batch.read_text(encoding="utf-8").splitlines()
    for line, result in zip(lines, pipeline.plan_many(lines, seed), strict=True):
        if isinstance(result, SketchbotInputError):
            sys.stdout.write(json.dumps({"text": line, "error": result.detail}) + "\n")
        else:
            sys.stdout.write(json.dumps(result.to_dict()) + "\n")
    sys.stdout.flush()


models_cli = typer.Typer(help="The optional segmentation model (the torch extra).", no_args_is_help=True)
cli.add_typer(models_cli, name="models")


@models_cli.command("fetch")
@guarded
def models_fetch() -> None:
    """Download the DeepLabV3-MobileNetV3 weights once into TORCH_HOME (needs the network and the torch extra)."""
    from app.scene.segment import DeepLabSegmenter

    try:
        path = DeepLabSegmenter.fetch_weights()
    except RuntimeError as exc:  # the torch extra is missing
        raise fail(str(exc), 2) from None
    except OSError as exc:  # no network, no disk
        raise fail(f"could not download the weights: {exc}", 1) from None
    typer.echo(f"weights cached at {path}")


@models_cli.command("status")
@guarded
def models_status() -> None:
    """Say whether segmentation runs with DeepLabV3 or falls back to GrabCut."""
    from app.scene.segment import DeepLabSegmenter

    if DeepLabSegmenter.available():
        typer.echo(f"DeepLabV3 weights cached at {DeepLabSegmenter.weights_path()}")
    else:
        typer.echo("DeepLabV3 weights are not cached: pictures from outside the library are cut out with GrabCut "
                   "and marked unverified (run 'sketchbot models fetch' once online)")
