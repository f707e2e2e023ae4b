"""The stand-in pipeline a test's worker nodes build (SKETCHBOT_PIPELINE_FACTORY=tests.distributed.fakes:pipeline).

Each stage waits while the file ``hold`` of the node's data directory exists, so a test can catch a run in the
middle (and kill its worker there) and then let it go."""

from __future__ import annotations

from app.settings import Settings
from tests.api.fakes import FakePipeline, WorkerFake

HOLD = "hold"


def pipeline(settings: Settings) -> WorkerFake:
    return WorkerFake(delay_s=0.02, hold=str(settings.data_dir / HOLD))


pipeline.stages = FakePipeline.stages  # type: ignore[attr-defined] - read by app.api.distributed.stages_of


def broken(settings: Settings) -> WorkerFake:
    """A worker whose pipeline cannot be made (a model not installed, a wrong setting)."""
    raise RuntimeError(f"no such model: {settings.spacy_model}")


broken.stages = FakePipeline.stages  # type: ignore[attr-defined]
