"""sketchbot worker: a Celery worker node of the distributed deployment (docs/deploy.md, app/api/celery_app.py)."""

from __future__ import annotations

import socket

import typer

from app.cli._app import cli, fail, guarded, load_settings


@cli.command()
@guarded
def worker(
    concurrency: int | None = typer.Option(
        None, "--concurrency", "-c", min=1, help="Worker processes, one generation each (default SKETCHBOT_WORKERS)."
    ),
    name: str | None = typer.Option(None, "--name", "-n", help="The node's name (default sketchbot@<hostname>)."),
    loglevel: str = typer.Option("INFO", "--loglevel", help="Celery's log level."),
) -> None:
    """Run a worker node: each of its processes warms one pipeline and runs the generations API nodes enqueue on
    SKETCHBOT_BROKER (redis://…); the API node that enqueued a job stores its revision in SKETCHBOT_STORE."""
    settings = load_settings()
    if settings.broker is None:
        raise fail("SKETCHBOT_BROKER is not set: a worker node takes its jobs from a redis:// broker", 2)
    from app.api.celery_app import QUEUE, make_celery, redis_client

    try:  # one clear line instead of Celery's retry loop when the broker is not there at all
        redis_client(settings.broker, timeout_s=3.0).ping()
    except Exception as exc:  # noqa: BLE001 - redis raises several kinds; each means "not reachable"
        raise fail(f"the broker {settings.broker} cannot be reached: {exc}", 2) from None
    app = make_celery(settings)
    typer.echo(f"sketchbot: worker node on {settings.broker}", err=True)
    app.worker_main([
        "worker", "--queues", QUEUE, "--concurrency", str(concurrency or settings.workers),
        "--hostname", name or f"sketchbot@{socket.gethostname()}", "--loglevel", loglevel, "--pool", "prefork",
        # no broadcast traffic between nodes: they share nothing but the queue
        "--without-gossip", "--without-mingle", "--without-heartbeat",
    ])
