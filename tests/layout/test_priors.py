"""Spatial priors learned from the Abstract Scenes layouts (data/priors/spatial.json)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from app.layout.kinds import CLIPART_KINDS
from app.layout.priors import GRID_BINS, GRID_HI, GRID_LO, PRIORS_DIR, SpatialPriors, pair_offsets, parse_abs_scene

ROOT = Path(__file__).resolve().parents[2]


def test_priors_are_small_and_name_the_58_kinds() -> None:
    total = sum(f.stat().st_size for f in PRIORS_DIR.glob("*.json"))
    assert total < 2 * 1024 * 1024
    pri = SpatialPriors.default()
    assert len(CLIPART_KINDS) == 58 and set(pri.kinds) == set(CLIPART_KINDS.values())
    assert all(k["count"] > 100 for k in pri.kinds.values())
    assert (PRIORS_DIR / "README.md").exists()


def test_back_off_pair_group_global() -> None:
    pri = SpatialPriors.default()
    assert pri.offset_prior("dog", "boy").level == "pair"
    assert pri.offset_prior("sofa", "dog").level == "group"  # sofa has no clipart: large | animal
    assert pri.offset_prior("man", "woman").level == "group"


def test_histogram_is_a_density() -> None:
    op = SpatialPriors.default().offset_prior("dog", "boy")
    bw = (GRID_HI - GRID_LO) / GRID_BINS
    centres = GRID_LO + (np.arange(GRID_BINS) + 0.5) * bw
    gx, gy = np.meshgrid(centres, centres)
    mass = np.exp(op.log_density(gx.ravel(), gy.ravel())).sum() * bw * bw
    assert mass + op.overflow == pytest.approx(1.0)
    s1 = op.sample(np.random.default_rng(5), 100)
    s2 = op.sample(np.random.default_rng(5), 100)
    np.testing.assert_array_equal(s1, s2)
    assert ((s1 >= GRID_LO) & (s1 < GRID_HI)).all()


def test_learned_relative_positions_make_sense() -> None:
    pri = SpatialPriors.default()
    # the sun is above the boy: most of its mass has dy < 0
    op = pri.offset_prior("sun", "boy")
    rows = op.probs.sum(axis=1)
    assert rows[: GRID_BINS // 2].sum() > 0.8 * rows.sum()
    # hats are worn: a cap sits just above a boy's centre, horizontally close
    cap = pri.offset_prior("cap", "boy")
    peak = np.unravel_index(np.argmax(cap.probs), cap.probs.shape)
    bw = (GRID_HI - GRID_LO) / GRID_BINS
    assert GRID_LO + peak[0] * bw < 0 and abs(GRID_LO + (peak[1] + 0.5) * bw) < 1.0
    # the ground line of the learned depth statistics: in front means lower
    assert pri.depth()["dfoot_mean"] > 0 and pri.depth()["p_lower"] > 0.5


def test_sizes_real_and_learned() -> None:
    pri = SpatialPriors.default()
    area = {lab: math.prod(pri.size_m(lab)) for lab in ("sofa", "dog", "cup", "table", "bear", "cat", "man")}
    assert area["sofa"] > area["dog"] > area["cat"]
    assert area["cup"] < area["table"]
    assert area["man"] > area["dog"]
    assert pri.is_sky("bird") and pri.is_sky("airplane") and pri.is_sky("kite") and not pri.is_sky("dog")


def test_priors_beat_a_uniform_canvas_on_val_scenes(shared_dir: Path) -> None:
    from PIL import Image

    pngs = shared_dir / "data" / "abstract-scenes" / "Pngs"
    png = {p: Image.open(pngs / (("hb0_10" if p == "hb0" else "hb1_19" if p == "hb1" else p) + "s.png")).size
           for p in CLIPART_KINDS}
    pri = SpatialPriors.default()
    lines = (shared_dir / "data" / "abstract-scenes" / "layouts_val.jsonl").read_text().splitlines()[:150]
    ll = []
    for line in lines:
        objs = parse_abs_scene(json.loads(line)["abs_t"], CLIPART_KINDS)
        if len(objs) < 2:
            continue
        a, b, dx, dy, sx, sy = pair_offsets(objs, png)
        for k in range(len(a)):
            op = pri.offset_prior(CLIPART_KINDS[objs[a[k]].prefix], CLIPART_KINDS[objs[b[k]].prefix])
            ll.append(pri.log_density_px(op, dx[k], dy[k], sx[k], sy[k], objs[b[k]].x, objs[b[k]].y))
    assert np.mean(ll) > -math.log(500 * 400) + 0.3


@pytest.mark.slow
def test_training_script_rebuilds_the_shipped_priors(tmp_path: Path, shared_dir: Path) -> None:
    out = subprocess.run([sys.executable, str(ROOT / "scripts" / "train_priors.py"), "--data",
                          str(shared_dir / "data"), "--out", str(tmp_path)], capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr
    # drawn.json follows the library's rank-0 pictures: a new first picture (a whole lion before its face) must
    # come with its aspect, or the layout sizes the lion's box for the face
    for name in ("spatial.json", "context.json", "boxes.json", "drawn.json"):
        assert json.loads((tmp_path / name).read_text()) == json.loads((PRIORS_DIR / name).read_text())
