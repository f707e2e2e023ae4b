"""Spatial priors learned from the Abstract Scenes layouts (dissertation section 4.4.2).

The relative position of an agent A to a theme B is the offset of their centres normalised by their mean
size: ``dx = (x_A - x_B) / ((w_A + w_B) / 2)``, ``dy = (y_A - y_B) / ((h_A + h_B) / 2)`` (y down). Its
distribution is a 2-D histogram over ``[GRID_LO, GRID_HI)^2`` plus one overflow bin, learned per clipart
kind pair when the train split has at least :data:`MIN_PAIR_SAMPLES` samples, else per group pair, else
globally (back-off); each level is smoothed towards the one above with :data:`BACKOFF_WEIGHT` pseudo-samples
and the global one with :data:`PSEUDO_COUNT` per bin.

Sizes: clipart kinds take their learned typical size (``size_m``: the clipart at its mean depth scale, in
metres via the children's height); other kinds the table of :mod:`app.layout.kinds`. Sky objects use
canvas-relative sizes. ``scripts/train_priors.py`` writes ``data/priors/spatial.json``.

Boxes (:class:`BoxPrior`, ``data/priors/boxes.json``): the typical box of an object in a picture, learned from
NSR-1K's COCO boxes per category, per (category, role in its relation) and per (category, role, other
category), with back-off to the object's group and to all boxes; placement uses it to break ties.
"""

from __future__ import annotations

import functools
import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.errors import SketchbotError
from app.language.lexicon import canonical_label
from app.language.model import Relation
from app.layout.drm import Constraint
from app.layout.kinds import REAL_SIZES_M, SKY_LABELS, SKY_SIZES, label_group, label_kind

GRID_LO = -4.0
GRID_HI = 4.0
GRID_BINS = 16
MIN_PAIR_SAMPLES = 50
PSEUDO_COUNT = 0.5
#: Weight (in samples) of the next level's distribution when smoothing a pair or group histogram.
BACKOFF_WEIGHT = 128.0

PRIORS_DIR = Path(__file__).resolve().parents[2] / "data" / "priors"

#: Size of a label nobody knows (metres): a small object.
DEFAULT_SIZE_M = (0.4, 0.4)

#: Abstract Scenes canvas (px) and clipart scale per depth z = 0 (front), 1, 2 (back): 0.7 per step.
ABS_CANVAS = (500.0, 400.0)
ABS_DEPTH_SCALE = (1.0, 0.7, 0.49)


@dataclass(frozen=True)
class AbsObject:
    """One placed clipart of an Abstract Scenes layout: png prefix (``a_2``, ``hb0``), centre px, depth, flip."""

    prefix: str
    x: float
    y: float
    z: int
    flip: int


def parse_abs_scene(abs_t: str, known: Iterable[str]) -> list[AbsObject]:
    """Parse CoDraw's ``abs_t``: ``count``, then per object ``png_name, index, object_index, type_index, x, y,
    z, flip``; objects not placed (-10000) or of an unknown prefix are skipped."""
    known = set(known)
    t = abs_t.split(",")
    out = []
    for k in range(int(t[0])):
        p = t[1 + 8 * k : 9 + 8 * k]
        name = p[0]
        x, y, z, flip = float(p[4]), float(p[5]), int(p[6]), int(p[7])
        if x <= -1000 or y <= -1000:
            continue
        prefix = name[:3] if name.startswith("hb") else name.split("s.png")[0]
        if prefix in known:
            out.append(AbsObject(prefix, x, y, min(max(z, 0), 2), flip))
    return out


def pair_offsets(objs: Sequence[AbsObject], png_size: dict[str, tuple[int, int]]) -> tuple[np.ndarray, ...]:
    """For every ordered pair (a, b), a != b: indices a, b and the normalised offset (dx, dy) of a from b,
    plus the scale factors (sx, sy) in px that turn a normalised offset back into pixels."""
    n = len(objs)
    x = np.array([o.x for o in objs])
    y = np.array([o.y for o in objs])
    s = np.array([ABS_DEPTH_SCALE[o.z] for o in objs])
    w = np.array([png_size[o.prefix][0] for o in objs]) * s
    h = np.array([png_size[o.prefix][1] for o in objs]) * s
    a, b = np.nonzero(~np.eye(n, dtype=bool))
    sx, sy = (w[a] + w[b]) / 2, (h[a] + h[b]) / 2
    return a, b, (x[a] - x[b]) / sx, (y[a] - y[b]) / sy, sx, sy


@dataclass
class OffsetPrior:
    """One smoothed histogram of normalised offsets; ``level`` is "pair", "group" or "global"."""

    probs: np.ndarray  # (GRID_BINS, GRID_BINS), row = dy bin, column = dx bin, sums with overflow to 1
    overflow: float
    level: str
    n: int

    @functools.cached_property
    def _cdf(self) -> np.ndarray:
        return np.cumsum(self.probs.ravel())

    @property
    def bin_width(self) -> float:
        return (GRID_HI - GRID_LO) / GRID_BINS

    def log_density(self, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
        """log p(dx, dy) per unit of normalised offset area; outside the grid the overflow mass is spread
        over a band of the grid's own area around it."""
        bw = self.bin_width
        ix = np.floor((np.asarray(dx) - GRID_LO) / bw).astype(int)
        iy = np.floor((np.asarray(dy) - GRID_LO) / bw).astype(int)
        inside = (ix >= 0) & (ix < GRID_BINS) & (iy >= 0) & (iy < GRID_BINS)
        flat = np.where(inside, iy * GRID_BINS + ix, GRID_BINS * GRID_BINS)
        return self._log_table[flat]

    @functools.cached_property
    def _log_table(self) -> np.ndarray:
        """log density per bin (flat index) plus, last, the overflow density outside the grid."""
        bw = self.bin_width
        return np.log(np.append(self.probs.ravel() / (bw * bw), self.overflow / (3.0 * (GRID_HI - GRID_LO) ** 2)))

    def sample(self, rng: np.random.Generator, k: int) -> np.ndarray:
        """k offsets (dx, dy) drawn from the grid part of the histogram, uniform inside a bin."""
        cdf = self._cdf
        cells = np.minimum(np.searchsorted(cdf, rng.random(k) * cdf[-1], side="right"), cdf.size - 1)
        bw = self.bin_width
        iy, ix = np.divmod(cells, GRID_BINS)
        u = rng.random((k, 2))
        return np.stack([GRID_LO + (ix + u[:, 0]) * bw, GRID_LO + (iy + u[:, 1]) * bw], axis=1)


class SpatialPriors:
    """The learned priors of ``data/priors/spatial.json`` with the back-off of the module docstring."""

    def __init__(self, data: dict, drawn: dict | None = None, boxes: dict | None = None) -> None:
        self.data = data
        #: ``boxes.json``: typical boxes of objects in pictures (None: sizes and places come from the clipart
        #: priors and the size tables alone)
        self.boxes: BoxPrior | None = BoxPrior(boxes) if boxes else None
        #: ``drawn.json``: width / height of the picture each label is drawn with (empty: boxes keep the
        #: aspect of the size tables)
        self.drawn_aspects: dict[str, float] = dict((drawn or {}).get("aspects", {}))
        self._drawn_synonyms: dict[str, str] = dict((drawn or {}).get("synonyms", {}))
        self.kinds: dict[str, dict] = data["kinds"]
        self._cache: dict[tuple[str, str], OffsetPrior] = {}
        self._vcache: dict[str, tuple[float, float, float, float]] = {}

    @classmethod
    @functools.cache
    def default(cls) -> SpatialPriors:
        path = PRIORS_DIR / "spatial.json"
        if not path.exists():
            raise SketchbotError(f"spatial priors missing: {path}; run scripts/train_priors.py")
        drawn, boxes = PRIORS_DIR / "drawn.json", PRIORS_DIR / "boxes.json"
        return cls(json.loads(path.read_text()), json.loads(drawn.read_text()) if drawn.exists() else None,
                   json.loads(boxes.read_text()) if boxes.exists() else None)

    def drawn_aspect(self, label: str) -> float | None:
        """Width / height of the picture a label is drawn with (``drawn.json``), None when unknown."""
        lab = label.lower()
        return self.drawn_aspects.get(lab) or self.drawn_aspects.get(self._drawn_synonyms.get(lab, ""))

    def drawn_size(self, label: str, size: tuple[float, float]) -> tuple[float, float]:
        """``size`` (w, h) reshaped to the drawn picture's aspect, keeping its area (a 0.5 x 0.9 m chair drawn
        as an armchair becomes 0.67 x 0.67 m): the picture then fills its layout box."""
        a = self.drawn_aspect(label)
        if not a:
            return size
        area = size[0] * size[1]
        return (math.sqrt(area * a), math.sqrt(area / a))

    @staticmethod
    def _smooth(entry: dict, base: np.ndarray | None) -> np.ndarray:
        """Counts smoothed towards the next level up: ``(c + BACKOFF_WEIGHT * p_base) / (n + BACKOFF_WEIGHT)``;
        the global level gets :data:`PSEUDO_COUNT` per bin."""
        c = np.asarray(entry["counts"], dtype=float)
        c = c + (PSEUDO_COUNT if base is None else BACKOFF_WEIGHT * base)
        return c / c.sum()

    def _level_probs(self, ka: str | None, kb: str | None, ga: str, gb: str) -> tuple[np.ndarray, str, int]:
        glob = self._smooth(self.data["global"], None)
        probs, level, n = glob, "global", int(self.data["global"]["n"])
        g = self.data["groups"].get(f"{ga}|{gb}")
        if g is not None:
            probs, level, n = self._smooth(g, glob), "group", int(g["n"])
        e = self.data["pairs"].get(f"{ka}|{kb}") if ka and kb else None
        if e is not None:
            probs, level, n = self._smooth(e, probs), "pair", int(e["n"])
        return probs, level, n

    def offset_prior(self, agent_label: str, theme_label: str) -> OffsetPrior:
        """The histogram for A relative to B: kind pair, else group pair, else global (each smoothed toward
        the level above)."""
        key = (agent_label, theme_label)
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        ka, kb = label_kind(agent_label), label_kind(theme_label)
        ka = ka if ka in self.kinds else None
        kb = kb if kb in self.kinds else None
        probs, level, n = self._level_probs(ka, kb, self.group(agent_label), self.group(theme_label))
        prior = OffsetPrior(probs[:-1].reshape(GRID_BINS, GRID_BINS), float(probs[-1]), level, n)
        self._cache[key] = prior
        return prior

    @staticmethod
    def log_density_px(op: OffsetPrior, dx: float, dy: float, sx: float, sy: float, theme_x: float,
                       theme_y: float, canvas: tuple[float, float] = ABS_CANVAS) -> float:
        """log p(agent centre | theme) per px^2, the prior restricted to the canvas (the agent is on it).

        ``(dx, dy)`` is the normalised offset, ``(sx, sy)`` the px per normalised unit, ``theme_*`` the theme
        centre in px. The grid's mass is counted over the part of each bin inside the canvas; the overflow
        mass is spread evenly over the part of the canvas the grid does not cover.
        """
        bw = op.bin_width
        edges = GRID_LO + np.arange(GRID_BINS + 1) * bw
        lo_x, hi_x = -theme_x / sx, (canvas[0] - theme_x) / sx
        lo_y, hi_y = -theme_y / sy, (canvas[1] - theme_y) / sy
        fx = np.clip(np.minimum(edges[1:], hi_x) - np.maximum(edges[:-1], lo_x), 0, None) / bw
        fy = np.clip(np.minimum(edges[1:], hi_y) - np.maximum(edges[:-1], lo_y), 0, None) / bw
        grid_mass = float(fy @ op.probs @ fx)
        canvas_area = (hi_x - lo_x) * (hi_y - lo_y)
        outside_area = max(canvas_area - float(fx.sum() * bw) * float(fy.sum() * bw), 0.0)
        total = grid_mass + (op.overflow if outside_area > 1e-9 else 0.0)
        ix = int(math.floor((dx - GRID_LO) / bw))
        iy = int(math.floor((dy - GRID_LO) / bw))
        if 0 <= ix < GRID_BINS and 0 <= iy < GRID_BINS:
            dens = op.probs[iy, ix] / (bw * bw)
        else:
            dens = op.overflow / outside_area if outside_area > 1e-9 else 1e-12
        return math.log(max(dens, 1e-300) / total) - math.log(sx * sy)

    def group(self, label: str) -> str:
        kind = label_kind(label)
        if kind in self.kinds and label.lower() not in SKY_LABELS:
            return self.kinds[kind]["group"]
        return label_group(label)

    def is_sky(self, label: str) -> bool:
        return self.group(label) == "sky"

    def learned_size(self, label: str) -> bool:
        """Whether the label's size is learned from the clipart scenes (else it comes from the size table)."""
        lab = label.lower()
        kind = label_kind(lab)
        return kind in self.kinds and not (lab in REAL_SIZES_M and kind is None)

    def size_m(self, label: str, real: bool = False) -> tuple[float, float]:
        """(width, height) in metres of a ground object: learned for clipart kinds, else the size table.

        The clipart world compresses large things (its trees are 2.4 m tall beside 1.3 m children): its sizes
        keep their proportions among clipart kinds only. ``real`` (a scene that also holds objects of the size
        table: a tree behind a 7 m house) takes the table's size where it has one."""
        lab = label.lower()
        kind = label_kind(lab)
        if lab in REAL_SIZES_M and (real or kind is None or kind not in self.kinds):
            return REAL_SIZES_M[lab]
        if kind in self.kinds:
            w, h = self.kinds[kind]["size_m"]
            return (float(w), float(h))
        if self.group(lab) == "person":
            return REAL_SIZES_M["person"]
        return DEFAULT_SIZE_M

    def sky_size(self, label: str) -> tuple[float, float]:
        """(width, height) in canvas heights of a sky object."""
        lab = label.lower()
        if lab in SKY_SIZES:
            return SKY_SIZES[lab]
        kind = label_kind(lab)
        if kind in self.kinds:
            w, h = self.kinds[kind]["typical_canvas"]
            return (float(w), float(h))
        return (0.15, 0.1)

    def vertical(self, label: str) -> tuple[float, float, float, float]:
        """(centre-y mean, std, foot-y mean, std) in canvas heights, per kind or averaged over the group."""
        hit = self._vcache.get(label)
        if hit is None:
            hit = self._vcache[label] = self._vertical(label)
        return hit

    def _vertical(self, label: str) -> tuple[float, float, float, float]:
        kind = label_kind(label)
        if kind in self.kinds and self.kinds[kind]["count"] > 0:
            k = self.kinds[kind]
            return (k["cy"][0], k["cy"][1], k["foot"][0], k["foot"][1])
        g = self.group(label)
        ks = [k for k in self.kinds.values() if k["group"] == g and k["count"] > 0]
        if not ks:
            return (0.6, 0.15, 0.8, 0.1)
        return tuple(float(np.mean([k[f][i] for k in ks])) for f, i in (("cy", 0), ("cy", 1), ("foot", 0),
                                                                          ("foot", 1)))  # type: ignore[return-value]

    def depth(self) -> dict:
        """Ground-line statistics of overlapping pairs where A is in front of B (``dfoot`` in canvas heights)."""
        return self.data["depth"]["in_front"]

    def turns_to_face(self, label: str) -> bool:
        """Whether an object of this kind is drawn turned towards the object it relates to. Learned where the
        clipart scenes have 100 or more of the kind: the artists mirrored it by the side of the nearest other
        object (P(flip | other on the left) clearly above P(flip | other on the right): the owl, drawn from the
        front, is not); people and animals without data do."""
        kind = label_kind(label)
        f = self.data["facing"].get(kind) if kind else None
        if f is not None and f["n"] >= 100:
            return f["flip_when_other_left"] - f["flip_when_other_right"] > TURNS_TO_FACE_MARGIN
        return self.group(label) in ("person", "animal")


#: How much more often a clipart kind is mirrored with the other object on its left than on its right for it to
#: count as turning to face what it relates to (the owl's -0.05 is noise; the people's 0.2 and more are not).
TURNS_TO_FACE_MARGIN = 0.1


# --- box prior: where and how large an object is in a picture (NSR-1K's COCO boxes) -----------------------
#: The role an object plays in its relations, for the box prior: the object on the left / right of a side
#: relation, the upper / lower one of a vertical relation (above, on / below, under), or one of two side by
#: side ("next to", "near"). Other relations (in front of, in, ...) give no role.
BOX_ROLES: tuple[str, ...] = ("left", "right", "upper", "lower", "beside")
#: Role of the agent and of the theme of a relation.
ROLE_OF: dict[Relation, tuple[str, str]] = {
    Relation.LEFT_OF: ("left", "right"), Relation.RIGHT_OF: ("right", "left"), Relation.ABOVE: ("upper", "lower"),
    Relation.ON: ("upper", "lower"), Relation.BELOW: ("lower", "upper"), Relation.UNDER: ("lower", "upper"),
    Relation.HANGING_FROM: ("lower", "upper"),
    Relation.NEXT_TO: ("beside", "beside"), Relation.NEAR: ("beside", "beside"),
}  # fmt: skip
#: Pseudo-samples of the next level up when a level's mean box is smoothed towards it (pair -> role ->
#: category -> group -> global): a level with few boxes keeps close to the one above.
BOX_BACKOFF_WEIGHT = 4.0
#: The scene fills calibrated among (``scripts/train_priors.py::calibrate_fill``): 1 is the learned typical
#: boxes as they are; beyond 1.4 two objects would no longer fit the canvas side by side or stacked.
FILL_GRID: tuple[float, ...] = (1.0, 1.1, 1.2, 1.3, 1.4)
#: Library labels filed under a COCO category of another name (the box data is keyed by canonical labels).
BOX_CATEGORY_OF: dict[str, str] = {"table": "dining table", "desk": "dining table", "man": "person",
                                   "woman": "person", "boy": "person", "girl": "person", "child": "person"}


@dataclass(frozen=True)
class BoxTarget:
    """The learned typical box of an object: centre and size in picture units (x and w shares of the width),
    the spread of the centre, and the evidence behind it (``n`` boxes of the category itself, ``level`` the most
    specific level that had any)."""

    cx: float
    cy: float
    w: float
    h: float
    sd_cx: float
    sd_cy: float
    n: int
    level: str


def box_roles(entity_id: str, constraints: Iterable[Constraint]) -> tuple[str | None, str | None]:
    """(role, id of the other object) of ``entity_id`` in its first relation with a role (:data:`BOX_ROLES`),
    as agent first, else as theme; (None, None) without one."""
    cons = list(constraints)
    for c in cons:
        roles = ROLE_OF.get(c.relation)
        if roles and c.agent == entity_id and c.themes:
            return roles[0], c.themes[0]
    for c in cons:
        roles = ROLE_OF.get(c.relation)
        if roles and entity_id in c.themes:
            return roles[1], c.agent
    return None, None


class BoxPrior:
    """Typical boxes of ``data/priors/boxes.json`` (see ``scripts/train_priors.py::train_boxes``).

    Levels, each a count ``n``, the mean box ``mean`` = (cx, cy, w, h) and the standard deviation ``sd`` of
    the same four: ``global``, ``groups`` (person, animal, ...), ``categories`` (a canonical label),
    ``roles`` (``category|role``) and ``pairs`` (``category|role|other category``). A level's mean and
    variance are smoothed towards the level above with :data:`BOX_BACKOFF_WEIGHT` pseudo-samples, so a
    pair seen twice says little and an unknown category gets its group's box.
    """

    def __init__(self, data: dict) -> None:
        self.data = data
        self._cache: dict[tuple[str, str | None, str | None], BoxTarget] = {}
        fill = float(data.get("fill", 1.0))
        if not (FILL_GRID[0] <= fill <= FILL_GRID[-1]):
            raise SketchbotError(f"box prior fill {fill} is outside {FILL_GRID[0]} .. {FILL_GRID[-1]}")
        #: How much larger than the learned typical boxes a scene is drawn (with the widest cap of
        #: :func:`app.layout.sizing.scene_scale` let out as far): calibrated by ``scripts/train_priors.py::
        #: calibrate_fill`` as the factor of :data:`FILL_GRID` whose layouts overlap the training pictures' boxes
        #: most often, each prompt laid out with a prior trained on the other half of them. A point estimate for
        #: IoU, not the mean: where the centre is uncertain (a cat "next to" a laptop may be on either side), a box
        #: a little larger than the typical one overlaps the true one more often. Old data without it: 1 (the
        #: typical boxes as they are).
        self.fill = fill

    @staticmethod
    def category(label: str) -> str:
        lab = canonical_label(label)  # the language stage's synonyms ("couch" -> "sofa")
        return BOX_CATEGORY_OF.get(lab, lab)

    @staticmethod
    def _smooth(entry: dict | None, mean: np.ndarray, var: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
        if not entry or not entry["n"]:
            return mean, var, False
        n, k = float(entry["n"]), BOX_BACKOFF_WEIGHT
        m = np.asarray(entry["mean"], dtype=float)
        v = np.asarray(entry["sd"], dtype=float) ** 2
        new_mean = (n * m + k * mean) / (n + k)
        # the pooled second moment about the new mean
        new_var = (n * (v + (m - new_mean) ** 2) + k * (var + (mean - new_mean) ** 2)) / (n + k)
        return new_mean, new_var, True

    def target(self, label: str, role: str | None = None, other: str | None = None) -> BoxTarget:
        """The typical box of ``label`` playing ``role`` beside ``other`` (a label), with back-off."""
        key = (label.lower(), role, other.lower() if other else None)
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        cat = self.category(label)
        glob = self.data["global"]
        mean, var = np.asarray(glob["mean"], dtype=float), np.asarray(glob["sd"], dtype=float) ** 2
        level = "global"
        steps = [("group", self.data["groups"].get(label_group(cat))), ("category", self.data["categories"].get(cat))]
        if role is not None:
            steps.append(("role", self.data["roles"].get(f"{cat}|{role}")))
            if other is not None:
                steps.append(("pair", self.data["pairs"].get(f"{cat}|{role}|{self.category(other)}")))
        for name, entry in steps:
            mean, var, used = self._smooth(entry, mean, var)
            level = name if used else level
        sd = np.sqrt(var)
        n = int((self.data["categories"].get(cat) or {"n": 0})["n"])
        out = BoxTarget(*(float(v) for v in mean), float(sd[0]), float(sd[1]), n, level)
        self._cache[key] = out
        return out


def box_target(priors: SpatialPriors, entity_id: str, constraints: Iterable[Constraint],
               labels: dict[str, str]) -> BoxTarget | None:
    """The learned typical box of one object of a scene, by its first relation's role and the other object
    (:func:`box_roles`); None without box data. ``labels``: entity id -> label."""
    if priors.boxes is None:
        return None
    role, other = box_roles(entity_id, constraints)
    return priors.boxes.target(labels[entity_id], role, labels.get(other) if other else None)
