"""Tactile pads on the workcell's gripper (section 5.3): the seed's 14 × 6 pressure arrays, read from the contacts.

Which gripper: the issue names the seed's WSG-50; the workcell's arm is the Franka Panda (see
:class:`~app.workcell.world.PandaArm` for why), so the pads go on the Panda's two fingers, with the seed's
geometry. A Panda finger is 21 mm wide and 54 mm long, shorter than the seed's 24.4 × 51.4 × 5.4 mm pad, and a
pad flush with the finger would leave no room between the palm and the fingertip for a 2 kg cylinder to slide
37 mm down the pad (Fig. 5.17). So :class:`TactilePanda` carries each pad on a finger extension, as custom
fingertips on a real Panda hand: a collision box of the pad's outline on each finger link, its sensing face
3 mm proud of the finger's inner face, reaching 32 mm past the original fingertip. The box belongs to the finger
link (it moves with it, no constraint), and it takes the link's contact parameters from the URDF (a soft contact,
30 kN/m with damping: the silicone cover's compliance).

Reading: every contact point pybullet reports on a finger link is carried into that pad's frame; its normal force
is spread over the taxels by :func:`app.tactile.pad.pressure_image` and the reading gets the sensor's noise
(:func:`app.tactile.pad.add_noise`). A pad frame has ``u`` along the pad's long side (from the palm towards the
fingertip: "vertical" in the seed, the rows) and ``v`` along the short side (the columns), millimetres, origin at
the sensing area's centre.

Sampling: :class:`TactileSensor` samples at its rate (20 Hz as in the seed's detection experiments, 47 Hz as in its
velocity experiment, any other settable); :func:`physics_step_for` picks a physics step that divides the sample
period, so every sample is taken at its exact instant.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from app.errors import SketchbotInputError
from app.tactile.pad import DEFAULT_KERNEL_SIGMA_MM, DEFAULT_NOISE_KPA, PadGeometry, add_noise, pressure_image
from app.tactile.slip import SlipParams, StreamingDetector
from app.workcell.engine import Vec3, quaternion_matrix
from app.workcell.world import PandaArm, World

#: The pad on a finger link (metres, the link's frame: x across the finger, z towards the tip; the finger's inner face
#: is its y = 0 plane, the inside is -y for the left finger and +y for the right one, whose mesh the URDF turns by
#: 180° inside an unrotated link frame). Sensing face 3 mm proud of the inner face; the sensing area spans
#: z 35.9 … 83.5 mm, 32 mm past the original fingertip (z = 54 mm).
PAD_PROUD = 0.003
PAD_GEOMETRY = PadGeometry()
PAD_CENTRE_Z = 0.0597
INWARD = {"left": -1.0, "right": 1.0}
#: The pad's surface is a grid of soft cells (boxes of one link, each its own contact in the solver), two per taxel
#: along the long side: pybullet reports one contact point per pair of convex shapes, so one box per pad would
#: turn the cylinder's line contact into a single point at an arbitrary place on the line. With a cell grid every
#: cell the cylinder presses gets its own point and force, and the soft contact (30 kN/m per point) lets the
#: neighbouring rows share the load: a contact patch of a few millimetres, as a silicone cover gives.
CELLS_PER_TAXEL_U = 1
CELL_SHAPE = "sphere"


def _pad_cells(side: str) -> tuple[tuple[Vec3, Vec3], ...]:
    g = PAD_GEOMETRY
    pitch = g.pitch_mm / 1000.0
    du = pitch / CELLS_PER_TAXEL_U
    half_t = g.thickness_mm / 2000.0
    y = INWARD[side] * (PAD_PROUD - half_t)  # the cell's centre: its face PAD_PROUD inside the finger's face
    us = (np.arange(g.rows * CELLS_PER_TAXEL_U) - (g.rows * CELLS_PER_TAXEL_U - 1) / 2.0) * du
    vs = g.col_centres() / 1000.0
    if CELL_SHAPE == "sphere":  # a ball whose top is the sensing face
        r = du / 2.0
        y = INWARD[side] * (PAD_PROUD - r)
        return tuple(((r, 0.0, 0.0), (float(v), float(y), float(PAD_CENTRE_Z + u))) for u in us for v in vs)
    half: Vec3 = (pitch / 2.0, half_t, du / 2.0)
    return tuple((half, (float(v), float(y), float(PAD_CENTRE_Z + u))) for u in us for v in vs)


#: The silicone cover's compliance as a reach above the rigid cells: a surface within 0.5 mm of a cell presses the
#: cover there. Against the 25 mm cylinder it loads ±5 mm of the pad (about three rows), a line's footprint under a
#: few millimetres of silicone.
COVER_REACH = 0.0005
#: Contacts farther than this from the sensing face are not on the pad (the finger's own body behind it).
ON_PAD_TOL = 0.0015
PADS = ("left", "right")


def _pad_outline(side: str) -> tuple[Vec3, Vec3]:
    """The pad as the camera sees it: its 24.4 × 51.4 × 5.4 mm outline, the face flush with the cells' tops."""
    g = PAD_GEOMETRY
    half_t = g.thickness_mm / 2000.0
    return (
        (g.width_mm / 2000.0, half_t, g.length_mm / 2000.0),
        (0.0, INWARD[side] * (PAD_PROUD - half_t), PAD_CENTRE_Z),
    )


class TactilePanda(PandaArm):
    """The Panda with a tactile pad on each finger, and a grip force up to the Franka Hand's 70 N continuous.

    The stock Panda squeezes with the URDF's 20 N per finger; a 2 kg metal cylinder (the seed's) needs more on a
    steel-on-silicone friction of ~0.6 (2 × 0.6 × F ≥ 19.6 N, F ≥ 16.4 N with no margin), as the seed's WSG-50
    (up to 80 N) gave it.
    """

    LINK_BOXES = {"panda_leftfinger": _pad_cells("left"), "panda_rightfinger": _pad_cells("right")}
    LINK_VISUALS = {"panda_leftfinger": (_pad_outline("left"),), "panda_rightfinger": (_pad_outline("right"),)}
    FINGER_FORCE = 40.0
    MAX_GRIP = 70.0

    def set_grip_force(self, newtons: float) -> None:
        super().set_grip_force(float(np.clip(newtons, 0.0, self.MAX_GRIP)))


#: 120 Hz physics for the tactile scenarios: the pads' ~170 cell-object pairs cost ~3 ms a step, and the soft
#: contact (30 kN/m, 2 kg) is stable at this step; half of pybullet's default 240 Hz halves the cost.
TACTILE_TIME_STEP = 1.0 / 120.0


def physics_step_for(rate_hz: float, base: float = TACTILE_TIME_STEP) -> float:
    """A physics step near ``base`` that divides the sample period 1/rate: 1/120 s at 20 Hz, 1/141 s at 47 Hz."""
    if not rate_hz > 0:
        raise SketchbotInputError(f"the sample rate must be > 0 Hz, not {rate_hz}")
    per = max(1, round(1.0 / (base * rate_hz)))
    return 1.0 / (rate_hz * per)


def pad_frame(world: World, pad: str) -> tuple[np.ndarray, np.ndarray]:
    """(origin, R) of a pad in the world: origin at the sensing face's centre (m); R's columns are the pad's
    u (long side, towards the tip), v (short side) and n (the face's outward normal) in world coordinates."""
    arm = world.arm
    link = arm.FINGER_LINKS[PADS.index(pad)]
    pos, orn = world.engine.link_pose(arm.body, link)
    r = quaternion_matrix(orn)
    inward = INWARD[pad]
    origin = np.asarray(pos) + r @ np.array([0.0, inward * PAD_PROUD, PAD_CENTRE_Z])
    # v along the finger's x on both pads: the same column of both pads sees the same line across the object
    return origin, np.column_stack([r[:, 2], r[:, 0], inward * r[:, 1]])


def to_pad(world: World, pad: str, points: np.ndarray) -> np.ndarray:
    """World points (P, 3, m) in the pad frame: (P, 3) = (u, v, n) millimetres."""
    origin, r = pad_frame(world, pad)
    return (np.asarray(points, dtype=float).reshape(-1, 3) - origin) @ r * 1000.0


@dataclass
class PadContacts:
    """One pad's contact points now: positions (P, 2) = (u, v) mm on the pad, normal forces (P,) N."""

    points_mm: np.ndarray
    forces_n: np.ndarray

    @property
    def total_n(self) -> float:
        return float(self.forces_n.sum())


def pad_contacts(world: World, pad: str, other: int | None = None) -> PadContacts:
    """What ``pad`` touches now (bodies ``other`` only, if given): contact points on the pad and normal forces.

    How hard: the solver's normal forces of the last step, summed per touching body. Where, and how the load is
    shared: the pad cells' closest points to that body now, each carrying a share proportional to how far the
    body's surface presses into the cover there (a Winkler foundation: the cover's pressure follows its local
    indentation; the cover reaches :data:`COVER_REACH` above the rigid cells, so a cell the surface passes within
    that distance of is loaded). Two things the solver's contact
    points do not give: it shares a line contact's load among its points arbitrarily (one point of a straight row
    carries 20 N, its neighbours 0.2 N), and its persistent points stay where they were made while a contact
    slides, so an image made from them lags a sliding cylinder by a millimetre or two.
    """
    arm, e = world.arm, world.engine
    link = arm.FINGER_LINKS[PADS.index(pad)]
    load: dict[int, float] = {}
    for c in e.contacts(arm.body, other, link=link):
        if c.b != arm.body and c.normal_force > 0:
            load[c.b] = load.get(c.b, 0.0) + c.normal_force
    if not load:
        return PadContacts(np.zeros((0, 2)), np.zeros(0))
    origin, r = pad_frame(world, pad)
    g = PAD_GEOMETRY
    pts: list[np.ndarray] = []
    forces: list[np.ndarray] = []
    for body, total in sorted(load.items()):
        cs = e.closest_points(arm.body, body, COVER_REACH, link=link)
        if not cs:
            continue
        local = (np.array([c.position_a for c in cs]) - origin) @ r * 1000.0
        on = (np.abs(local[:, 2]) <= ON_PAD_TOL * 1000.0) & (np.abs(local[:, 0]) <= g.length_mm / 2)
        on &= np.abs(local[:, 1]) <= g.width_mm / 2
        depth = np.maximum(0.0, COVER_REACH - np.array([c.distance for c in cs]))[on]
        if depth.sum() <= 0:
            continue
        pts.append(local[on, :2])
        forces.append(total * depth / depth.sum())
    if not pts:
        return PadContacts(np.zeros((0, 2)), np.zeros(0))
    return PadContacts(np.concatenate(pts), np.concatenate(forces))


@dataclass
class TactileSensor:
    """Both pads of a :class:`TactilePanda`, sampled at ``rate_hz`` with the pad model's kernel and noise.

    :meth:`step` steps the world one physics step and takes a sample when the clock is at the next sample instant,
    keeping it (``frames[pad]`` (T, 14, 6) kPa, ``times`` (T,) s); :meth:`read` reads the pads now.
    """

    world: World
    rate_hz: float = 20.0
    kernel_sigma_mm: float = DEFAULT_KERNEL_SIGMA_MM
    noise_kpa: float = DEFAULT_NOISE_KPA
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0))
    geometry: PadGeometry = PAD_GEOMETRY
    times: list[float] = field(default_factory=list)
    frames: dict[str, list[np.ndarray]] = field(default_factory=lambda: {p: [] for p in PADS})
    forces: dict[str, list[float]] = field(default_factory=lambda: {p: [] for p in PADS})
    _next: int = 0
    _t0: float | None = None

    def __post_init__(self) -> None:
        if not self.rate_hz > 0:
            raise SketchbotInputError(f"the sample rate must be > 0 Hz, not {self.rate_hz}")
        if not isinstance(self.world.arm, TactilePanda):
            raise SketchbotInputError("the workcell's arm has no tactile pads (build the World with TactilePanda)")

    def read(self, pad: str) -> tuple[np.ndarray, float]:
        """One noisy reading of ``pad`` now (14 × 6, kPa) and the total normal force on it (N)."""
        c = pad_contacts(self.world, pad)
        img = pressure_image(c.points_mm, c.forces_n, self.geometry, self.kernel_sigma_mm)
        return add_noise(img, self.rng, self.noise_kpa) if self.noise_kpa > 0 else img, c.total_n

    def start(self) -> None:
        """Sample from now on: the first sample now, the next ones every 1/rate s."""
        self._t0 = self.world.time
        self._next = 0
        self._sample()

    def step(self, step: Callable[[], None] | None = None) -> bool:
        """One physics step (``step``, default ``world.step``), then a sample if one is due: True if taken."""
        (step or self.world.step)()
        return self.after_step()

    def after_step(self) -> bool:
        """Take a sample if one is due now (after a physics step made elsewhere): True if taken."""
        if self._t0 is None or self.world.time + 1e-9 < self._t0 + self._next / self.rate_hz:
            return False
        self._sample()
        return True

    def _sample(self) -> None:
        self.times.append(self.world.time)
        for p in PADS:
            img, total = self.read(p)
            self.frames[p].append(img)
            self.forces[p].append(total)
        self._next += 1

    def array(self, pad: str = "left") -> np.ndarray:
        """The frames of ``pad`` so far, (T, rows, cols)."""
        if not self.frames[pad]:
            return np.zeros((0, *self.geometry.shape))
        return np.stack(self.frames[pad])


@dataclass
class SlipMonitor:
    """The closed loop's sensing (chapter 5 → chapter 2): the left pad's frames into the streaming slip detector.

    :meth:`after_step` samples the pads at the sensor's rate and pushes each frame into
    :class:`app.tactile.slip.StreamingDetector`; :meth:`slipping` is its verdict, not yet answered. With
    ``feedback`` False the detector still runs (its verdicts are counted) but the controller is never told: the
    open-loop baseline. :meth:`regrasp` is the grasp-force loop's step: the grip force times ``gain`` (up to the
    hand's limit), and a fresh detector, whose reference is the new grasp.
    """

    sensor: TactileSensor
    #: eq. 5.2's flag without the motion that confirms it (SlipParams.confirm_taxels): for a controller a false
    #: alarm costs a squeeze and a miss the object. A grasp turned horizontal slides along its line contact,
    #: which the pressure image cannot see as motion; eq. 5.2 sees its shape change a few frames before the
    #: tracker reads half a taxel (bench/tactile_bench.py --loop: 49/50 carried with the confirmation, 50/50
    #: without). Recordings (detect, the bench's false alarms) use the confirmed flag.
    params: SlipParams = field(default_factory=lambda: SlipParams(confirm_taxels=0.0))
    feedback: bool = True
    gain: float = 1.5
    pad: str = "left"
    detections: int = 0
    regrasps: int = 0
    _pending: bool = False
    _detector: StreamingDetector | None = None

    def __post_init__(self) -> None:
        if self.params.noise is None:  # the sensor's own noise (its datasheet figure), not an estimate
            self.params = dataclasses.replace(self.params, noise=self.sensor.noise_kpa)
        self._detector = self._fresh()

    def _fresh(self) -> StreamingDetector:
        return StreamingDetector(self.sensor.geometry.shape, self.sensor.rate_hz, self.params)

    def after_step(self) -> None:
        if not self.sensor.after_step():
            return
        assert self._detector is not None
        slip, _, _ = self._detector.push(self.sensor.frames[self.pad][-1])
        if slip and not self._pending:
            self.detections += 1
        self._pending = self._pending or slip

    def slipping(self) -> bool:
        return self.feedback and self._pending

    def regrasp(self) -> float:
        arm = self.sensor.world.arm
        arm.set_grip_force(arm.finger_force * self.gain)
        self.regrasps += 1
        self._pending = False
        self._detector = self._fresh()
        return arm.finger_force
