"""One geometric predicate per relation of the closed vocabulary (``app.language.model.Relation``).

Shared by placement (which samples positions where the predicate holds) and by the satisfaction check
that runs on every layout (:func:`check_relations`). Each predicate is a *violation*: a non-negative
number per candidate box, 0 when the relation holds, growing with the distance (in canvas heights) to the
nearest box where it would hold, so that placement can take the closest feasible position when no
position satisfies everything.

Geometry is in isotropic canvas units: x in [0, aspect], y in [0, 1] (one unit = the canvas height),
y down; angles of the direction relations are measured in the layout's normalised coordinates (x / aspect,
as the layout contract and NSR-1K's evaluation do). Boxes are (x, y, w, h) arrays. A = agent (many candidate
boxes, shape (K, 4)), B = theme (4,), C = second theme of ``between``. The meanings refine the Relation docstring:

- left_of / right_of: centre of A left / right of B's, within 45 degrees of horizontal.
- above / below: centre of A above / below B's, within 45 degrees of vertical.
  (Placement also keeps on / under within 28 degrees of vertical: "on top of" reads as above.)
- on: A's bottom edge between B's top (less 10 % of B's height) and B's bottom, A's centre above B's and
  horizontally inside B: "a cup on a table" (bottom at the top), "a cat on a sofa" (at the seat half-way
  down), "a man riding a bicycle" (astride it: legs down to the pedals, the body above the saddle).
  Placement aims at the theme's support line (``app.layout.kinds.SUPPORT_DEPTH``).
- under: A's centre below B's and horizontally inside B, A's top below the top quarter of B (nothing of A
  sticks up over B: a cat under a table, a dog under a cat). Under a thing hung on a wall
  (``app.layout.kinds.WALL_HUNG``: a clock, a mirror, a window), A is clear below B: A's top at most a quarter
  of the smaller height above B's bottom (none with margin), A's centre under B's span.
- in_front_of / behind: A and B overlap (centres closer than their half sizes, each axis); A's bottom edge
  is lower (in front) / higher (behind) on the ground line than B's; when z is known A is drawn over /
  under B; and the farther one stays recognisable: at most half of its box lies under the nearer one's. A
  thing resting on another is judged where its carrier is ("a cat on a chair in front of a sofa": the
  chair); against a flier ("a bus behind an airplane") only the overlap and the drawing order count.
- next_to: beside B within 45 degrees of horizontal, the gap between the boxes at most half the larger
  width, and not overlapping by more than a quarter of the smaller width.
- near: centre distance at most the sum of the two boxes' larger sides.
- next_to / near / on several objects of one kind standing together ("a dog next to three sheep", "a bear on
  rocks"): judged against the group's box (:func:`theme_groups`).
- a rider and its mount are one group ("a boy on a bicycle next to a fire hydrant"): the rider's next_to, near,
  left_of, right_of, in_front_of and behind another thing hold when they hold for the rider, the mount or the
  box around both (:func:`rider_mounts`); so do another thing's to the rider.
- on through a stack: A is on C when it is on or in B, B is on C, and the text puts A on both ("a cat on a
  laptop on a desk").
- hanging_from: A's top touches B's lower part: between B's top less HANG_TOP_MIN of its height and B's bottom
  (a gap of at most HANG_GAP), and A's centre horizontally inside B ("a swing hangs from a branch", "a monkey hanging
  from a tree"); from a tree, the top inside its crown, at most HANG_SLACK below the hang line
  (``app.layout.kinds.hang_lowest``): lower, a monkey reaches the horizon and stands in the field. Placement aims
  A's top at the theme's hang line (``app.layout.kinds.hang_line``).
- in: A's centre inside B's box, A's area smaller than B's. around: A's box contains B's centre and A's
  area is larger.
- between: A's centre projects between B's and C's centres (0 <= t <= 1 along B->C) and lies within half
  the largest box height of the segment, or A's foot (bottom centre) lies so along the segment joining B's and
  C's feet (objects standing on the ground between two others).

``margin`` (0..1) tightens every predicate towards its clear cases; placement targets ``margin = 1``
(e.g. 28 degrees instead of 45, a box mostly beside and not over its theme) so that its result satisfies
the ``margin = 0`` check with room to spare.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence

import numpy as np

from app.language.model import Relation, RelationFrame
from app.layout.kinds import HANG_TOP_MIN, RIDEABLE, hang_lowest, hangs_on_wall, label_group
from app.layout.model import A4_LANDSCAPE_ASPECT, LayoutObject, RelationCheck

EPS = 1e-9
TAN45 = 1.0
TAN_TARGET = float(np.tan(np.radians(28.0)))
#: in_front_of / behind: the largest share of the farther object's box the nearer one may cover.
MAX_COVERED = 0.5
#: hanging_from: the largest gap (canvas heights) between the hanging thing's top and its support's bottom that
#: still reads as touching it (a line's width on the drawing).
HANG_GAP = 0.01


def _parts(a: np.ndarray) -> tuple:
    """x, y, w, h, centre x, centre y: columns of a (K, 4) array, or floats of one (4,) box."""
    if a.ndim == 1:
        x, y, w, h = a.tolist()
    else:
        x, y, w, h = a.T
    return x, y, w, h, x + w / 2, y + h / 2


def _pos(v: np.ndarray) -> np.ndarray:
    return np.maximum(v, 0.0)


def _interval(v: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Distance of v outside [lo, hi]."""
    return _pos(lo - v) + _pos(v - hi)


def _cone(dx: np.ndarray, dy: np.ndarray, axis: int, sign: float, tan: np.ndarray | float,
          aspect: float) -> np.ndarray:
    """Violation of "direction (dx, dy) within atan(tan) of the ``sign`` direction of ``axis``", with the angle
    measured in the layout's normalised coordinates (x / aspect), as NSR-1K measures it; 0 inside the cone."""
    main = sign * (dx / aspect if axis == 0 else dy)
    side = np.abs(dy if axis == 0 else dx / aspect)
    return _pos(1e-6 - main) + _pos(side - tan * _pos(main))


def _direction(pa: tuple, pb: tuple, axis: int, sign: float, margin: np.ndarray | float,
               aspect: float) -> np.ndarray:
    """A's centre on the ``sign`` side of B's along ``axis`` within the angle cone (45 deg, tighter with margin).
    ``pa`` / ``pb`` are the :func:`_parts` of A and B."""
    _, _, wa, ha, cxa, cya = pa
    _, _, wb, hb, cxb, cyb = pb
    dx, dy = cxa - cxb, cya - cyb
    main = sign * (dx if axis == 0 else dy)
    tan = TAN45 + margin * (TAN_TARGET - TAN45)
    size = (wa + wb) / 2 if axis == 0 else (ha + hb) / 2
    # with margin: A mostly clear of B along the axis (at most a quarter-size overlap of the two boxes)
    need = margin * 0.75 * size
    v = _pos(need - main) + _cone(dx, dy, axis, sign, tan, aspect)
    if axis == 1:  # with margin, one over the other: the narrower's centre over the wider's middle half
        # ("a mirror above a cup": a cup beside the mirror's edge, low in the cone, reads as beside it)
        v = v + margin * _pos(np.abs(dx) - 0.25 * np.maximum(wa, wb))
    return v


def _overlap_both(pa: tuple, pb: tuple, margin: np.ndarray | float) -> np.ndarray:
    _, _, wa, ha, cxa, cya = pa
    _, _, wb, hb, cxb, cyb = pb
    # with margin the centres are well inside each other's extent
    fx = 1.0 - 0.5 * margin
    vx = _pos(np.abs(cxa - cxb) - fx * (wa + wb) / 2)
    vy = _pos(np.abs(cya - cyb) - fx * (ha + hb) / 2)
    vx = vx + (margin > 0) * _pos(np.abs(cxa - cxb) - 0.45 * np.maximum(wb, wa))
    return vx + vy


def violation(relation: Relation, a: np.ndarray, themes: Sequence[np.ndarray], margin: np.ndarray | float = 0.0,
              z: tuple[np.ndarray | float, Sequence[float]] | None = None,
              aspect: float = A4_LANDSCAPE_ASPECT, grounded: np.ndarray | bool = True,
              hang_lowest: np.ndarray | float = 1.0, wall: np.ndarray | bool = False) -> np.ndarray:
    """Violation (>= 0; 0 = holds) of ``A relation themes`` for each box of ``a`` (see module docstring).

    ``z`` = (z of A, z of each theme) adds the drawing-order condition of in_front_of / behind.
    ``grounded`` False: A or B flies (a bus behind an airplane), so depth is the drawing order and the overlap
    alone, not the feet on the ground.
    ``hang_lowest`` (hanging_from; a number or one per row): the lowest A's top may be, as a share of B's height
    from its top (:func:`app.layout.kinds.hang_lowest`: a tree's crown; 1 = B's bottom).
    ``wall`` (under; a flag or one per row): B hangs on a wall (:func:`app.layout.kinds.hangs_on_wall`), so A is
    clear below it.
    ``margin`` is a number or one per box of ``a``. ``themes[0]`` is one box, or one box per row of ``a``
    (the satisfaction check evaluates all frames of a relation in one call; not for ``between``).
    """
    a = np.atleast_2d(np.asarray(a, dtype=float))
    margin = np.asarray(margin, dtype=float)
    tight = margin > 0
    b = np.asarray(themes[0], dtype=float)
    pa, pb = _parts(a), _parts(b)
    xa, ya, wa, ha, cxa, cya = pa
    xb, yb, wb, hb, cxb, cyb = pb
    r = Relation(relation)
    if r == Relation.LEFT_OF:
        v = _direction(pa, pb, 0, -1.0, margin, aspect)
    elif r == Relation.RIGHT_OF:
        v = _direction(pa, pb, 0, 1.0, margin, aspect)
    elif r == Relation.ABOVE:
        v = _direction(pa, pb, 1, -1.0, margin, aspect)
    elif r == Relation.BELOW:
        v = _direction(pa, pb, 1, 1.0, margin, aspect)
    elif r == Relation.ON:
        bottom = ya + ha
        lo = yb - (0.1 - 0.08 * margin) * hb
        hi = yb + (1.0 - 0.08 * margin) * hb
        inset = 0.2 * margin * wb
        v = _interval(bottom, lo, hi) + _interval(cxa, xb + inset, xb + wb - inset) + _pos(cya - cyb)
        v = v + tight * _cone(cxa - cxb, cya - cyb, 1, -1.0, TAN_TARGET, aspect)  # clearly on top
    elif r == Relation.UNDER:
        inset = 0.2 * margin * wb
        # A's top below B's top quarter too: a bed "under" a television drawn over the bed's middle is not under it
        on_wall = np.asarray(wall, dtype=bool)
        # under a thing on the wall: clear below it, overlapping by at most a quarter of the smaller height
        top = np.where(on_wall, yb + hb - (0.25 - 0.25 * margin) * np.minimum(ha, hb), yb + 0.25 * hb)
        v = (_pos(cyb + margin * 0.25 * hb - cya) + _interval(cxa, xb + inset, xb + wb - inset) + _pos(top - ya))
        v = v + tight * _cone(cxa - cxb, cya - cyb, 1, 1.0, TAN_TARGET, aspect)  # clearly under
    elif r in (Relation.IN_FRONT_OF, Relation.BEHIND):
        sign = 1.0 if r == Relation.IN_FRONT_OF else -1.0
        dfoot = sign * ((ya + ha) - (yb + hb))
        v = _overlap_both(pa, pb, margin) + np.asarray(grounded, dtype=float) * _pos(margin * 0.03 - dfoot)
        if r == Relation.IN_FRONT_OF:  # over the lower part of B
            v = v + tight * np.asarray(grounded, dtype=float) * _pos(cyb - cya)
        # the farther one stays recognisable: at most half its box under the nearer one's (a tree behind a house
        # peeks out); placement aims at a fifth to a third, so that it still reads as behind
        ix = _pos(np.minimum(xa + wa, xb + wb) - np.maximum(xa, xb))
        iy = _pos(np.minimum(ya + ha, yb + hb) - np.maximum(ya, yb))
        far_area = wb * hb if r == Relation.IN_FRONT_OF else wa * ha
        covered = ix * iy / np.maximum(far_area, EPS)
        v = v + _pos(covered - (MAX_COVERED - 0.15 * margin)) + _pos(0.2 * margin - covered)  # but truly behind
        if z is not None:
            za, zb = np.asarray(z[0], dtype=float), np.asarray(z[1], dtype=float)
            if zb.ndim == 1 and zb.shape[0] != za.size:  # one theme: z of each theme given as a list
                zb = zb[0]
            v = v + np.where(sign * (za - zb) > 0, 0.0, 0.05)
    elif r == Relation.NEXT_TO:
        dx = np.abs(cxa - cxb)
        gap = dx - (wa + wb) / 2
        tan = TAN45 + margin * (TAN_TARGET - TAN45)
        v = (_pos(np.abs(cya - cyb) - tan * dx / aspect)
             + _pos(gap - (0.5 - 0.3 * margin) * np.maximum(wa, wb))
             + _pos(-(0.25 - 0.25 * margin) * np.minimum(wa, wb) - gap))
    elif r == Relation.NEAR:
        dist = np.hypot(cxa - cxb, cya - cyb)
        reach = (np.maximum(wa, ha) + np.maximum(wb, hb)) * (1.0 - 0.4 * margin)
        v = _pos(dist - reach) + tight * _pos(0.5 * (np.minimum(wa, wb) + np.minimum(ha, hb)) / 2 - dist)
    elif r == Relation.HANGING_FROM:
        inset = 0.2 * margin * wb
        top_lo = yb + (HANG_TOP_MIN + 0.05 * margin) * hb
        top_hi = yb + np.asarray(hang_lowest, dtype=float) * hb + (1.0 - margin) * HANG_GAP
        v = _interval(ya, top_lo, top_hi) + _interval(cxa, xb + inset, xb + wb - inset)
    elif r == Relation.IN:
        inset_x, inset_y = 0.15 * margin * wb, 0.15 * margin * hb
        v = (_interval(cxa, xb + inset_x, xb + wb - inset_x) + _interval(cya, yb + inset_y, yb + hb - inset_y)
             + 0.1 * _pos(wa * ha - wb * hb))
    elif r == Relation.AROUND:
        v = (_interval(cxb, xa, xa + wa) + _interval(cyb, ya, ya + ha) + 0.1 * _pos(wb * hb - wa * ha)
             + tight * (_pos(np.abs(cxa - cxb) - 0.15 * wa) + _pos(np.abs(cya - cyb) - 0.15 * ha)))
    elif r == Relation.BETWEEN:
        if len(themes) < 2:
            raise ValueError("between needs two themes")
        c = np.asarray(themes[1], dtype=float)
        _, _, wc, hc, cxc, cyc = _parts(c)
        lo, hi = 0.3 * margin, 1.0 - 0.3 * margin
        tol = 0.5 * np.maximum(ha, max(hb, hc)) * (1.0 - 0.5 * margin)

        def along(pa_y: np.ndarray, pb_y: float, pc_y: float) -> np.ndarray:
            seg = np.array([cxc - cxb, pc_y - pb_y])
            L2 = float(seg @ seg) + EPS
            rel = np.stack([cxa - cxb, pa_y - pb_y], axis=1)
            t = rel @ seg / L2
            perp = np.abs(rel[:, 0] * seg[1] - rel[:, 1] * seg[0]) / np.sqrt(L2)
            return _interval(t, lo, hi) * np.sqrt(L2) + _pos(perp - tol)

        v = np.minimum(along(cya, cyb, cyc), along(ya + ha, yb + hb, c[1] + hc))
    else:  # pragma: no cover - the enum is closed
        raise ValueError(f"unknown relation {relation!r}")
    return v if np.shape(v) == (len(a),) else np.broadcast_to(np.asarray(v, dtype=float), (len(a),))


def holds(relation: Relation, a: np.ndarray, themes: Sequence[np.ndarray], **kw: object) -> np.ndarray:
    """Boolean version of :func:`violation` (margin 0 unless given)."""
    return violation(relation, a, themes, **kw) <= 1e-9  # type: ignore[arg-type]


def to_canvas(box: Sequence[float], aspect: float) -> np.ndarray:
    """Normalised (x, y, w, h) -> isotropic canvas units (x scaled by the aspect)."""
    x, y, w, h = box
    return np.array([x * aspect, y, w * aspect, h], dtype=float)


def check_relations(objects: Sequence[LayoutObject], frames: Sequence[RelationFrame], *,
                    aspect: float = A4_LANDSCAPE_ASPECT) -> list[RelationCheck]:
    """Satisfaction of every relation frame by the layout objects, with the predicates above (margin 0).

    A frame naming an object that is not in ``objects`` is reported unsatisfied.
    """
    by_id = {o.id: k for k, o in enumerate(objects)}
    boxes = np.array([o.box for o in objects], dtype=float).reshape(-1, 4) * [aspect, 1.0, aspect, 1.0]
    carrier = {a: by_id[c] for a, c in carriers(by_id, frames).items()}
    aloft = np.array([label_group(o.label) == "sky" for o in objects], dtype=bool)
    zs = np.array([o.z for o in objects], dtype=float)
    ok = np.zeros(len(frames), dtype=bool)
    # beside a group of one kind that stands together ("a horse next to three sheep"): beside the group as a whole,
    # its union box appended to the boxes (sky like its members)
    theme_row: dict[tuple[str, Relation, str], int] = {}
    labels = {o.id: o.label for o in objects}
    for key, members in theme_groups(frames, labels).items():
        member_boxes = boxes[[by_id[m] for m in members]]
        if together(member_boxes, aspect):
            theme_row[key] = len(boxes)
            boxes = np.vstack([boxes, union_box(member_boxes)])
            aloft = np.append(aloft, aloft[by_id[members[0]]])
            zs = np.append(zs, zs[by_id[members[0]]])

    def theme_index(fr: RelationFrame) -> int:
        key = (fr.agent, Relation(fr.relation), labels.get(fr.themes[0], ""))
        return theme_row.get(key, by_id[fr.themes[0]])

    groups: dict[Relation, list[int]] = {}
    for k, fr in enumerate(frames):
        if fr.agent in by_id and all(t in by_id for t in fr.themes):
            groups.setdefault(Relation(fr.relation), []).append(k)
    for rel, ks in groups.items():
        if rel == Relation.BETWEEN:
            for k in ks:
                fr = frames[k]
                v = violation(rel, boxes[by_id[fr.agent]][None, :], [boxes[by_id[t]] for t in fr.themes])
                ok[k] = v[0] <= 1e-9
            continue
        ai = np.array([by_id[frames[k].agent] for k in ks])
        ti = np.array([theme_index(frames[k]) for k in ks])
        # one call per relation: the theme boxes are per row. In front of / behind, a thing resting on another is
        # where its carrier is ("a cat on a chair in front of a sofa": the chair is in front of it)
        where = np.array([carrier.get(frames[k].agent, by_id[frames[k].agent]) for k in ks]) if rel in _DEPTH else ai
        grounded = ~(aloft[ai] | aloft[ti])
        lowest = (np.array([hang_lowest(labels.get(frames[k].themes[0], "")) for k in ks])
                  if rel == Relation.HANGING_FROM else 1.0)
        wall = (np.array([hangs_on_wall(labels.get(frames[k].themes[0], "")) for k in ks])
                if rel == Relation.UNDER else False)
        v = violation(rel, boxes[where], [boxes[ti]], z=(zs[ai], zs[ti]), aspect=aspect, grounded=grounded,
                      hang_lowest=lowest, wall=wall)
        ok[ks] = v <= 1e-9
    # on, through what it rests on: "a cat on a laptop on a desk" is on the desk when it is on (or in) the laptop
    # and the laptop on the desk, however thick the laptop is drawn
    for k, fr in enumerate(frames):
        if ok[k] or fr.relation != Relation.ON or fr.agent not in by_id or fr.themes[0] not in by_id:
            continue
        y = boxes[by_id[fr.themes[0]]]
        ok[k] = any(
            ok[j] and frames[j].relation in (Relation.ON, Relation.IN) and frames[j].agent == fr.agent
            and frames[j].themes[0] != fr.themes[0]
            and violation(Relation.ON, boxes[by_id[frames[j].themes[0]]], [y], aspect=aspect)[0] <= 1e-9
            for j in range(len(frames)))
    # a rider's side-by-side and depth relations to others are the rider-on-mount group's: "a boy on a bicycle
    # next to a fire hydrant" holds when the bicycle, or the boy with it, is beside the hydrant, as a viewer sees it
    mounts = rider_mounts(frames, labels)
    for k, fr in enumerate(frames):
        if ok[k] or Relation(fr.relation) not in RIDER_GROUPED or len(fr.themes) != 1:
            continue
        a, t = fr.agent, fr.themes[0]
        if a not in by_id or t not in by_id or (a not in mounts and t not in mounts) or t == mounts.get(a) or (
                a == mounts.get(t)):
            continue
        ok[k] = any(
            violation(Relation(fr.relation), ab[None, :], [tb], z=(za, [zb]), aspect=aspect,
                      grounded=not (aloft[by_id[a]] or aloft[by_id[t]]))[0] <= 1e-9
            for ab, za in _with_mount(a, mounts, by_id, boxes, zs)
            for tb, zb in _with_mount(t, mounts, by_id, boxes, zs))
    return [RelationCheck(fr.agent, fr.relation.value, tuple(fr.themes), bool(ok[k]),
                          None if ok[k] else why_unmet(k, frames, labels)) for k, fr in enumerate(frames)]


#: Relations of a rider to another thing judged for the rider-on-mount group (:func:`rider_mounts`): beside, near,
#: left or right of it, in front of or behind it.
RIDER_GROUPED = frozenset({Relation.NEXT_TO, Relation.NEAR, Relation.LEFT_OF, Relation.RIGHT_OF,
                           Relation.IN_FRONT_OF, Relation.BEHIND})


def rider_mounts(frames: Sequence[RelationFrame], labels: dict[str, str]) -> dict[str, str]:
    """The mount each rider is on (a person or an animal on a horse, a bicycle, a motorcycle: the first such "on"
    relation): the two are seen as one group, and the rider's relations to others (:data:`RIDER_GROUPED`) hold when
    they hold for the rider, the mount or the two together."""
    out: dict[str, str] = {}
    for fr in frames:
        if (Relation(fr.relation) == Relation.ON and len(fr.themes) == 1 and fr.agent in labels
                and fr.themes[0] in labels and labels[fr.themes[0]].lower() in RIDEABLE
                and label_group(labels[fr.agent]) in ("person", "animal")):
            out.setdefault(fr.agent, fr.themes[0])
    return out


def _with_mount(oid: str, mounts: dict[str, str], by_id: dict[str, int], boxes: np.ndarray, zs: np.ndarray
                ) -> list[tuple[np.ndarray, float]]:
    """(box, z) of an object as it may be judged: itself; a rider also by its mount and by the two together (drawn
    at the rider's z)."""
    own = (boxes[by_id[oid]], float(zs[by_id[oid]]))
    mount = mounts.get(oid)
    if mount is None or mount not in by_id:
        return [own]
    both = union_box(boxes[[by_id[oid], by_id[mount]]])
    return [own, (boxes[by_id[mount]], float(zs[by_id[mount]])), (both, own[1])]


def _said(fr: RelationFrame, labels: dict[str, str]) -> str:
    themes = " and ".join(labels.get(t, t) for t in fr.themes)
    return f"{labels.get(fr.agent, fr.agent)} {Relation(fr.relation).value.replace('_', ' ')} {themes}"


def why_unmet(k: int, frames: Sequence[RelationFrame], labels: dict[str, str]) -> str:
    """Why frame ``k`` does not hold in the layout, for the fidelity report: an object it names was not laid out;
    it cannot hold together with another relation of the same two objects ("a man in an oven" and "the oven next
    to the man"); its agent is on / in several things that are not on each other ("sprinkles on three donuts"); or
    no place was found for the agent where it holds together with its other relations (named), or on its own."""
    fr = frames[k]
    missing = [x for x in (fr.agent, *fr.themes) if x not in labels]
    if missing:
        return "names an object that is not laid out: " + ", ".join(missing)
    pair = {fr.agent, *fr.themes}
    same_pair = [j for j, other in enumerate(frames) if j != k and {other.agent, *other.themes} == pair
                 and other.relation != fr.relation]
    if same_pair:
        return "cannot hold together with " + "; ".join(dict.fromkeys(f"'{_said(frames[j], labels)}'"
                                                                     for j in same_pair))
    if fr.relation in (Relation.ON, Relation.IN):
        carriers_all = [j for j, other in enumerate(frames)
                        if other.agent == fr.agent and other.relation == fr.relation]
        if len(carriers_all) > 1:  # stacked carriers hold through the stack: these are apart
            n = len(carriers_all)
            return (f"one {labels[fr.agent]} cannot be {Relation(fr.relation).value} {n} things that are not "
                    f"{Relation(fr.relation).value} each other")
    others = [j for j, other in enumerate(frames) if j != k and fr.agent in (other.agent, *other.themes)]
    if others:
        return "no place found where it holds together with " + "; ".join(
            dict.fromkeys(f"'{_said(frames[j], labels)}'" for j in others))
    return "no place found for it on the canvas at these sizes"


_DEPTH = frozenset({Relation.IN_FRONT_OF, Relation.BEHIND})
#: Relations judged against a group as a whole: an agent beside or on several objects of one kind standing
#: together ("a horse next to three sheep", "a bear standing on rocks").
GROUPED = frozenset({Relation.NEXT_TO, Relation.NEAR, Relation.ON})


def theme_groups(frames: Sequence[RelationFrame], labels: dict[str, str]) -> dict[tuple[str, Relation, str],
                                                                                 tuple[str, ...]]:
    """(agent, relation, label) -> the objects of that label the agent is next to / near / on, where there are two
    or more ("a dog next to a group of people": dog next to person 1, 2 and 3; "a bear on rocks"). A viewer judges
    the dog by the group: it is next to the people when it stands beside them, though not beside the farthest of
    them, and the bear is on the rocks when it stands on them side by side; the group must stand together
    (:func:`together`) for that. Placement places the agent by the same rule."""
    acc: dict[tuple[str, Relation, str], list[str]] = {}
    for fr in frames:
        if Relation(fr.relation) in GROUPED and len(fr.themes) == 1 and fr.themes[0] in labels:
            acc.setdefault((fr.agent, Relation(fr.relation), labels[fr.themes[0]]), []).append(fr.themes[0])
    return {k: tuple(dict.fromkeys(v)) for k, v in acc.items() if len(set(v)) >= 2}


def together(boxes: np.ndarray, aspect: float = A4_LANDSCAPE_ASPECT) -> bool:
    """Whether boxes (canvas units, (n, 4)) stand together as one group: linked each to the group through
    neighbours that overlap or are next to each other (the next_to predicate)."""
    n = len(boxes)
    linked = np.eye(n, dtype=bool)
    for k in range(n):
        beside = violation(Relation.NEXT_TO, boxes, [boxes[k]], aspect=aspect) <= 1e-9
        ix = np.minimum(boxes[:, 0] + boxes[:, 2], boxes[k, 0] + boxes[k, 2]) - np.maximum(boxes[:, 0], boxes[k, 0])
        iy = np.minimum(boxes[:, 1] + boxes[:, 3], boxes[k, 1] + boxes[k, 3]) - np.maximum(boxes[:, 1], boxes[k, 1])
        linked[k] |= beside | ((ix > 0) & (iy > 0))
    reached = linked[0].copy()
    for _ in range(n):
        reached = linked[reached].any(axis=0) | reached
    return bool(reached.all())


def union_box(boxes: np.ndarray) -> np.ndarray:
    """The box around boxes ((n, 4), x y w h)."""
    lo = boxes[:, :2].min(axis=0)
    hi = (boxes[:, :2] + boxes[:, 2:]).max(axis=0)
    return np.concatenate([lo, hi - lo])


def carriers(ids: Collection[str], frames: Sequence[RelationFrame]) -> dict[str, str]:
    """The thing each object resting on another stands on the ground with: the first thing it is on, followed
    down a stack ("a cup on a book on a table": the table). Placement and the check both judge in front of /
    behind by it."""
    on: dict[str, str] = {}
    for fr in frames:
        if fr.relation == Relation.ON and fr.agent in ids and fr.themes[0] in ids:
            on.setdefault(fr.agent, fr.themes[0])
    out = {}
    for a in on:
        c, seen = on[a], {a}
        while c in on and c not in seen:
            seen.add(c)
            c = on[c]
        out[a] = c
    return out


#: Raster (columns, rows) of :func:`visible_shares`: fine enough for a share to 1 %, cheap enough to run per attempt.
VISIBILITY_GRID = (96, 68)


def visible_shares(objects: Sequence[LayoutObject]) -> dict[str, float]:
    """Share of each object's box not covered by the boxes drawn over it (higher z), on a raster of the canvas.

    Boxes stand in for the pictures' silhouettes (the scene stage measures those, ``Scene.visible_share``):
    an object whose box is mostly under nearer ones is hidden beyond recognition in the drawing too."""
    cols, rows = VISIBILITY_GRID
    owner = np.full((rows, cols), -1, dtype=int)
    cells: dict[str, tuple[slice, slice]] = {}
    order = sorted(range(len(objects)), key=lambda k: objects[k].z)
    for k in order:  # painter's order: a nearer box overwrites the farther ones under it
        x, y, w, h = objects[k].box
        c0, c1 = int(np.floor(max(x, 0.0) * cols)), int(np.ceil(min(x + w, 1.0) * cols))
        r0, r1 = int(np.floor(max(y, 0.0) * rows)), int(np.ceil(min(y + h, 1.0) * rows))
        cells[objects[k].id] = (slice(r0, max(r1, r0 + 1)), slice(c0, max(c1, c0 + 1)))
        owner[cells[objects[k].id]] = k
    out = {}
    for k, o in enumerate(objects):
        own = owner[cells[o.id]]
        out[o.id] = float(np.count_nonzero(own == k)) / max(own.size, 1)
    return out
