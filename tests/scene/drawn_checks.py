"""Helpers the drawing tests share: keeping a test's pictures to look at, whether a person is drawn posed on its
seat, mount or bed, and where a support's drawn surface is under what rests on it."""

from __future__ import annotations

import os
import re
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PIL import Image

from app.pipeline import Pipeline
from app.scene.compose import silhouette
from app.scene.model import Scene
from app.scene.seating import on_seat, seat_of

#: Where the pictures of ``keep_pictures`` go, a folder per test file (tests/artifacts/<folder>).
ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts"


def sentence_stem(sentences: Sequence[str], text: str, seed: int, prefix: str = "") -> str:
    """A file stem for one sentence of a test's list at one seed: its index, its words, the seed."""
    index = f"{sentences.index(text):02d}_" if text in sentences else ""
    return f"{prefix}{index}{re.sub(r'[^a-z]+', '-', text.lower()).strip('-')}_s{seed}"


def keep_pictures(folder: str, stem: str, scene: Scene, *, raster: bool = False, preview: bool = True) -> None:
    """With ``SKETCHBOT_TEST_ARTIFACTS=1``, the scene's colour preview (and its line raster) saved under
    tests/artifacts/``folder`` to look at; nothing otherwise."""
    if os.environ.get("SKETCHBOT_TEST_ARTIFACTS") != "1":
        return
    out = ARTIFACTS / folder
    out.mkdir(parents=True, exist_ok=True)
    if raster:
        Image.fromarray(scene.raster).save(out / f"{stem}_scene.png")
    if preview:
        Image.fromarray(scene.preview).save(out / f"{stem}_preview.png")


def posed_on(pipeline: Pipeline, state, person: str, seat: str, pose: str) -> bool:
    """Whether ``person`` is drawn in ``pose`` ("seated", "lying") with its hip on the seat line of ``seat``."""
    g = pipeline.generator
    drawn = {d.instance.id: d for d in g.drawn_of(state.scene)}
    asset = g.library_asset(drawn[person])
    return asset is not None and asset.pose == pose and on_seat(
        drawn[person], asset, seat_of(drawn[seat], g.library_asset(drawn[seat])))


def surface_rows(pipeline: Pipeline, scene: Scene, thing: str, support: str) -> np.ndarray:
    """The top row of the support's drawn silhouette in each column under the middle half of the thing (px)."""
    ax, _, aw, _ = scene.instance(thing).box_px
    sx, sy, sw, sh = scene.instance(support).box_px
    image = scene.pictures[support]
    cut = pipeline.generator._cutouts.get(f"{image.candidate.provenance.source}:{image.key}", image.fetched, sw, sh)
    sil = silhouette(cut.colour, cut.line)
    if scene.instance(support).flip:
        sil = sil[:, ::-1]
    cols = sil[:, max(ax + aw // 4, sx) - sx : min(ax + aw - aw // 4, sx + sw) - sx]
    filled = cols.any(axis=0)
    assert filled.any(), "the thing is not over its support's picture"
    return sy + np.argmax(cols, axis=0)[filled]


def surface_under(pipeline: Pipeline, scene: Scene, thing: str, support: str) -> int:
    """The highest row of the support's drawn silhouette under the middle half of the thing (px)."""
    return int(surface_rows(pipeline, scene, thing, support).min())
