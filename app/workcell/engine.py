"""The physics engine behind one small protocol, so the workcell does not depend on pybullet's API.

:class:`PhysicsEngine` is everything the world, perception, controller and camera ask of a simulator: rigid
boxes and cylinders, one articulated robot loaded from a URDF, joint motors, inverse kinematics, contacts,
axis-aligned bounding boxes, fixed time steps and a rendered RGB picture. :class:`BulletEngine` implements it
with pybullet in DIRECT mode (headless, CPU, no GUI thread). Another engine (MuJoCo) would implement the same
methods; nothing outside this module imports pybullet.

Determinism: pybullet's DIRECT mode has no randomness of its own, so the same sequence of calls gives the same
poses bit for bit. The ``seed`` an engine is built with feeds :attr:`BulletEngine.rng`, the one random source
the workcell uses (scenario jitter, random disturbances), so a run is replayed by its seed.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import hashlib
import os
import sys
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]  # x, y, z, w

#: 240 Hz: pybullet's default step, the rate its contact solver and the Panda model are tuned for.
DEFAULT_TIME_STEP = 1.0 / 240.0


@dataclass(frozen=True)
class Contact:
    """One contact point between body ``a`` (link ``link_a``, -1 for the base) and body ``b``."""

    a: int
    b: int
    link_a: int
    link_b: int
    normal_force: float  # N
    distance: float  # m, negative when penetrating
    position_a: Vec3 = (0.0, 0.0, 0.0)  # world, on body a's surface (a tactile pad reads it in its own frame)
    position_b: Vec3 = (0.0, 0.0, 0.0)  # world, on body b's surface
    normal_b: Vec3 = (0.0, 0.0, 1.0)  # world, the contact normal on b, pointing from b towards a


class PhysicsEngine(Protocol):
    """What the workcell needs from a rigid-body simulator. Bodies are opaque integer handles."""

    time_step: float
    rng: np.random.Generator

    @property
    def time(self) -> float:
        """Simulated seconds since the engine was made."""
        ...

    def add_box(
        self, half_extents: Vec3, position: Vec3, *, mass: float, rgba: Sequence[float], friction: float, yaw: float
    ) -> int: ...
    def add_cylinder(
        self, radius: float, height: float, position: Vec3, *, mass: float, rgba: Sequence[float], friction: float
    ) -> int: ...
    def add_compound_boxes(
        self,
        parts: Sequence[tuple[Vec3, Vec3]],
        position: Vec3,
        *,
        mass: float,
        rgba: Sequence[float],
        friction: float,
    ) -> int: ...
    def load_robot(
        self,
        urdf: str,
        base: Vec3,
        *,
        link_boxes: Mapping[str, Sequence[tuple[Vec3, Vec3]]] | None = None,
        link_visuals: Mapping[str, Sequence[tuple[Vec3, Vec3]]] | None = None,
    ) -> int: ...
    def push(self, body: int, force: Vec3 = (0.0, 0.0, 0.0), torque: Vec3 = (0.0, 0.0, 0.0)) -> None: ...
    def remove(self, body: int) -> None: ...
    def exists(self, body: int) -> bool: ...
    def pose(self, body: int) -> tuple[Vec3, Quat]: ...
    def set_pose(self, body: int, position: Vec3, orientation: Quat) -> None: ...
    def velocity(self, body: int) -> tuple[Vec3, Vec3]: ...
    def aabb(self, body: int, link: int = -1) -> tuple[Vec3, Vec3]: ...
    def contacts(self, body: int, other: int | None = None, link: int | None = None) -> list[Contact]: ...
    def closest_distance(self, body: int, other: int, max_distance: float, link: int | None = None) -> float | None: ...
    def closest_points(self, body: int, other: int, max_distance: float, link: int | None = None) -> list[Contact]: ...
    def joint_positions(self, body: int, joints: Sequence[int]) -> np.ndarray: ...
    def joint_velocities(self, body: int, joints: Sequence[int]) -> np.ndarray: ...
    def reset_joints(self, body: int, joints: Sequence[int], positions: Sequence[float]) -> None: ...
    def drive_joints(
        self, body: int, joints: Sequence[int], targets: Sequence[float], forces: Sequence[float]
    ) -> None: ...
    def couple_joints(self, body: int, joint_a: int, joint_b: int, ratio: float, max_force: float) -> None: ...
    def link_pose(self, body: int, link: int) -> tuple[Vec3, Quat]: ...
    def inverse_kinematics(
        self,
        body: int,
        link: int,
        position: Vec3,
        orientation: Quat,
        *,
        lower: Sequence[float],
        upper: Sequence[float],
        rest: Sequence[float],
    ) -> np.ndarray: ...
    def step(self, n: int = 1) -> None: ...
    def render(
        self, width: int, height: int, eye: Vec3, target: Vec3, *, fov_deg: float, up: Vec3 = (0.0, 0.0, 1.0)
    ) -> np.ndarray: ...
    def close(self) -> None: ...


def yaw_quaternion(yaw: float) -> Quat:
    """Rotation by ``yaw`` radians about world z."""
    return (0.0, 0.0, float(np.sin(yaw / 2.0)), float(np.cos(yaw / 2.0)))


def quaternion_yaw(q: Quat) -> float:
    """Yaw (rotation about z) of a quaternion, radians in (-pi, pi]."""
    x, y, z, w = q
    return float(np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)))


def quaternion_matrix(q: Quat) -> np.ndarray:
    """3×3 rotation matrix of a unit quaternion (x, y, z, w)."""
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


@functools.lru_cache(maxsize=8)
def _derived_urdf(
    source: str,
    boxes: tuple[tuple[str, tuple[tuple[Vec3, Vec3], ...]], ...],
    visuals: tuple[tuple[str, tuple[tuple[Vec3, Vec3], ...]], ...] = (),
) -> str:
    """Write (once per process) a copy of the URDF at ``source`` with extra ``<collision>`` boxes in named links;
    mesh paths are made absolute so the copy loads from a temporary folder."""
    src = Path(source)
    text = src.read_text(encoding="utf-8").replace("package://", f"{src.parent.as_posix()}/")
    for link, parts in boxes:
        marker = f'<link name="{link}">'
        if marker not in text:
            raise ValueError(f"{src.name} has no link {link!r}")
        extra = "".join(
            f'\n    <collision><origin rpy="0 0 0" xyz="{o[0]:.6f} {o[1]:.6f} {o[2]:.6f}"/>'
            + (
                f'<geometry><sphere radius="{h[0]:.6f}"/></geometry></collision>'
                if h[1] == 0.0 and h[2] == 0.0  # (r, 0, 0): a sphere of radius r
                else f'<geometry><box size="{2 * h[0]:.6f} {2 * h[1]:.6f} {2 * h[2]:.6f}"/></geometry></collision>'
            )
            for h, o in parts
        )
        text = text.replace(marker, marker + extra, 1)
    for link, parts in visuals:
        marker = f'<link name="{link}">'
        if marker not in text:
            raise ValueError(f"{src.name} has no link {link!r}")
        extra = "".join(
            f'\n    <visual><origin rpy="0 0 0" xyz="{o[0]:.6f} {o[1]:.6f} {o[2]:.6f}"/>'
            f'<geometry><box size="{2 * h[0]:.6f} {2 * h[1]:.6f} {2 * h[2]:.6f}"/></geometry>'
            '<material name="pad_grey"><color rgba="0.25 0.25 0.27 1"/></material></visual>'
            for h, o in parts
        )
        text = text.replace(marker, marker + extra, 1)
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    out = Path(tempfile.gettempdir()) / f"sketchbot-{src.stem}-{digest}.urdf"
    if not out.exists():
        tmp = out.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(out)  # atomic: concurrent workers never load a half-written file
    return str(out)


def _with_link_boxes(
    source: Path,
    link_boxes: Mapping[str, Sequence[tuple[Vec3, Vec3]]],
    link_visuals: Mapping[str, Sequence[tuple[Vec3, Vec3]]],
) -> str:
    def key(m: Mapping[str, Sequence[tuple[Vec3, Vec3]]]) -> tuple:
        return tuple(
            (link, tuple((tuple(map(float, h)), tuple(map(float, o))) for h, o in parts))
            for link, parts in sorted(m.items())
        )

    return _derived_urdf(str(source), key(link_boxes), key(link_visuals))


def _contact(c: Sequence[Any], normal_force: float) -> Contact:
    """A pybullet contact / closest point tuple as a :class:`Contact` (its force: the solver's, or none)."""
    return Contact(
        a=c[1],
        b=c[2],
        link_a=c[3],
        link_b=c[4],
        normal_force=normal_force,
        distance=float(c[8]),
        position_a=tuple(c[5]),
        position_b=tuple(c[6]),
        normal_b=tuple(c[7]),
    )


def _import_pybullet() -> Any:
    """``import pybullet``, without the build-time banner its C code prints (to standard error) on the first import:
    it would open every ``sketchbot workcell run`` trace and every log line of the service. An import that fails
    still raises, after both streams are restored."""
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    sys.stdout.flush()
    sys.stderr.flush()
    saved = {fd: os.dup(fd) for fd in (1, 2)}
    try:
        with open(os.devnull, "wb") as null:
            for fd in saved:
                os.dup2(null.fileno(), fd)
            import pybullet

            ctypes.CDLL(None).fflush(None)  # what C buffered goes to /dev/null too
    finally:
        for fd, copy in saved.items():
            os.dup2(copy, fd)
            os.close(copy)
    return pybullet


class BulletEngine:
    """:class:`PhysicsEngine` on pybullet, DIRECT mode, fixed time step, gravity -9.81 m/s² along z."""

    def __init__(self, seed: int = 0, *, time_step: float = DEFAULT_TIME_STEP, solver_iterations: int = 50) -> None:
        p = _import_pybullet()  # imported here: the only module that knows pybullet
        import pybullet_data

        self._p = p
        self._cid = p.connect(p.DIRECT)
        self.time_step = float(time_step)
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self._steps = 0
        self._bodies: set[int] = set()
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self._cid)
        p.setGravity(0.0, 0.0, -9.81, physicsClientId=self._cid)
        # A fixed step, no sub-steps, and more solver iterations than the default 10 so that a block squeezed
        # between two fingers does not creep: grasps hold without constraints that would fake the physics.
        p.setPhysicsEngineParameter(
            fixedTimeStep=self.time_step,
            numSubSteps=0,
            numSolverIterations=solver_iterations,
            deterministicOverlappingPairs=1,
            physicsClientId=self._cid,
        )

    # ------------------------------------------------------------------ bodies
    @property
    def time(self) -> float:
        return self._steps * self.time_step

    def _kw(self) -> dict:
        return {"physicsClientId": self._cid}

    def _finish(self, body: int, friction: float) -> int:
        p = self._p
        # Rolling/spinning friction keep a cylinder from rolling away forever on a frictionless-ish contact model.
        p.changeDynamics(
            body, -1, lateralFriction=friction, spinningFriction=0.001, rollingFriction=0.0005, **self._kw()
        )
        self._bodies.add(body)
        return body

    def add_box(
        self,
        half_extents: Vec3,
        position: Vec3,
        *,
        mass: float,
        rgba: Sequence[float],
        friction: float = 0.8,
        yaw: float = 0.0,
    ) -> int:
        p = self._p
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=list(half_extents), **self._kw())
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=list(half_extents), rgbaColor=list(rgba), **self._kw())
        body = p.createMultiBody(mass, col, vis, list(position), list(yaw_quaternion(yaw)), **self._kw())
        return self._finish(body, friction)

    def add_cylinder(
        self, radius: float, height: float, position: Vec3, *, mass: float, rgba: Sequence[float], friction: float = 0.8
    ) -> int:
        p = self._p
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=height, **self._kw())
        vis = p.createVisualShape(p.GEOM_CYLINDER, radius=radius, length=height, rgbaColor=list(rgba), **self._kw())
        body = p.createMultiBody(mass, col, vis, list(position), **self._kw())
        return self._finish(body, friction)

    def add_compound_boxes(
        self,
        parts: Sequence[tuple[Vec3, Vec3]],
        position: Vec3,
        *,
        mass: float,
        rgba: Sequence[float],
        friction: float = 0.8,
    ) -> int:
        """One rigid body made of boxes ``(half_extents, offset)``: a tray is a floor plate and four walls."""
        p = self._p
        halves = [list(h) for h, _ in parts]
        offsets = [list(o) for _, o in parts]
        col = p.createCollisionShapeArray(
            [p.GEOM_BOX] * len(parts), halfExtents=halves, collisionFramePositions=offsets, **self._kw()
        )
        vis = p.createVisualShapeArray(
            [p.GEOM_BOX] * len(parts),
            halfExtents=halves,
            visualFramePositions=offsets,
            rgbaColors=[list(rgba)] * len(parts),
            **self._kw(),
        )
        body = p.createMultiBody(mass, col, vis, list(position), **self._kw())
        return self._finish(body, friction)

    def load_robot(
        self,
        urdf: str,
        base: Vec3,
        *,
        link_boxes: Mapping[str, Sequence[tuple[Vec3, Vec3]]] | None = None,
        link_visuals: Mapping[str, Sequence[tuple[Vec3, Vec3]]] | None = None,
    ) -> int:
        """Load a fixed-base robot; ``link_boxes`` adds collision boxes ``(half_extents, offset)`` (metres, link
        frame; half extents ``(r, 0, 0)`` make a sphere of radius r) to named links, e.g. the tactile pads on the
        fingers. They join the link's own collision shape (the link indices and everything else in the URDF stay
        as they are). ``link_visuals``: boxes the camera sees on named links (dark grey, no collision)."""
        extra = bool(link_boxes or link_visuals)
        path = _with_link_boxes(self._find(urdf), link_boxes or {}, link_visuals or {}) if extra else urdf
        body = self._p.loadURDF(path, list(base), useFixedBase=True, **self._kw())
        self._bodies.add(body)
        return body

    def _find(self, urdf: str) -> Path:
        import pybullet_data

        path = Path(urdf)
        return path if path.is_absolute() else Path(pybullet_data.getDataPath()) / urdf

    def push(self, body: int, force: Vec3 = (0.0, 0.0, 0.0), torque: Vec3 = (0.0, 0.0, 0.0)) -> None:
        """Apply a force (at the centre of mass) and a torque, world frame, for the next step only (a hand on
        the object): pybullet clears external forces after every step."""
        p = self._p
        if any(force):
            pos, _ = p.getBasePositionAndOrientation(body, **self._kw())
            p.applyExternalForce(body, -1, list(force), list(pos), p.WORLD_FRAME, **self._kw())
        if any(torque):
            p.applyExternalTorque(body, -1, list(torque), p.WORLD_FRAME, **self._kw())

    def remove(self, body: int) -> None:
        self._p.removeBody(body, **self._kw())
        self._bodies.discard(body)

    def exists(self, body: int) -> bool:
        return body in self._bodies

    def pose(self, body: int) -> tuple[Vec3, Quat]:
        pos, orn = self._p.getBasePositionAndOrientation(body, **self._kw())
        return tuple(pos), tuple(orn)  # type: ignore[return-value]

    def set_pose(self, body: int, position: Vec3, orientation: Quat) -> None:
        """Teleport a body and stop it (a person putting it down): zero linear and angular velocity."""
        self._p.resetBasePositionAndOrientation(body, list(position), list(orientation), **self._kw())
        self._p.resetBaseVelocity(body, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], **self._kw())

    def velocity(self, body: int) -> tuple[Vec3, Vec3]:
        lin, ang = self._p.getBaseVelocity(body, **self._kw())
        return tuple(lin), tuple(ang)  # type: ignore[return-value]

    def aabb(self, body: int, link: int = -1) -> tuple[Vec3, Vec3]:
        lo, hi = self._p.getAABB(body, link, **self._kw())
        return tuple(lo), tuple(hi)  # type: ignore[return-value]

    def contacts(self, body: int, other: int | None = None, link: int | None = None) -> list[Contact]:
        kw = self._kw()
        if other is not None:
            kw["bodyB"] = other
        if link is not None:
            kw["linkIndexA"] = link
        return [_contact(c, float(c[9])) for c in self._p.getContactPoints(bodyA=body, **kw)]

    def closest_distance(self, body: int, other: int, max_distance: float, link: int | None = None) -> float | None:
        """Signed distance between two bodies (``link`` of the first) if within ``max_distance``, else None.

        Unlike :meth:`contacts` (the solver's manifold of the last step) this is geometry now, also right after
        a teleport.
        """
        kw = self._kw()
        if link is not None:
            kw["linkIndexA"] = link
        pts = self._p.getClosestPoints(body, other, max_distance, **kw)
        return min((float(c[8]) for c in pts), default=None)

    def closest_points(self, body: int, other: int, max_distance: float, link: int | None = None) -> list[Contact]:
        """The closest points between two bodies now (one per pair of convex parts within ``max_distance``), as
        :class:`Contact` records with no force: geometry computed afresh, where :meth:`contacts` gives the
        solver's persistent manifold, whose points stay where they were made while a contact slides."""
        kw = self._kw()
        if link is not None:
            kw["linkIndexA"] = link
        return [_contact(c, 0.0) for c in self._p.getClosestPoints(body, other, max_distance, **kw)]

    # ------------------------------------------------------------------ joints
    def joint_positions(self, body: int, joints: Sequence[int]) -> np.ndarray:
        return np.array([s[0] for s in self._p.getJointStates(body, list(joints), **self._kw())])

    def joint_velocities(self, body: int, joints: Sequence[int]) -> np.ndarray:
        return np.array([s[1] for s in self._p.getJointStates(body, list(joints), **self._kw())])

    def reset_joints(self, body: int, joints: Sequence[int], positions: Sequence[float]) -> None:
        for j, q in zip(joints, positions, strict=True):
            self._p.resetJointState(body, j, float(q), **self._kw())

    def drive_joints(self, body: int, joints: Sequence[int], targets: Sequence[float], forces: Sequence[float]) -> None:
        self._p.setJointMotorControlArray(
            body,
            list(joints),
            self._p.POSITION_CONTROL,
            targetPositions=[float(t) for t in targets],
            forces=[float(f) for f in forces],
            **self._kw(),
        )

    def couple_joints(self, body: int, joint_a: int, joint_b: int, ratio: float, max_force: float) -> None:
        """A gear constraint q_b = ratio·q_a (pybullet ignores URDF ``<mimic>``): both fingers move as one."""
        p = self._p
        c = p.createConstraint(
            body, joint_a, body, joint_b, p.JOINT_GEAR, [1, 0, 0], [0, 0, 0], [0, 0, 0], **self._kw()
        )
        p.changeConstraint(c, gearRatio=-ratio, erp=0.1, maxForce=max_force, **self._kw())

    def link_pose(self, body: int, link: int) -> tuple[Vec3, Quat]:
        s = self._p.getLinkState(body, link, computeForwardKinematics=True, **self._kw())
        return tuple(s[4]), tuple(s[5])  # type: ignore[return-value]

    def inverse_kinematics(
        self,
        body: int,
        link: int,
        position: Vec3,
        orientation: Quat,
        *,
        lower: Sequence[float],
        upper: Sequence[float],
        rest: Sequence[float],
    ) -> np.ndarray:
        """Joint angles putting ``link`` at the pose; the null space pulls toward ``rest`` (elbow up, no flips)."""
        ranges = [u - lo for lo, u in zip(lower, upper, strict=True)]
        q = self._p.calculateInverseKinematics(
            body,
            link,
            list(position),
            list(orientation),
            lowerLimits=list(lower),
            upperLimits=list(upper),
            jointRanges=ranges,
            restPoses=list(rest),
            maxNumIterations=30,
            residualThreshold=1e-5,
            **self._kw(),
        )
        return np.asarray(q)

    # ------------------------------------------------------------------ time and pictures
    def step(self, n: int = 1) -> None:
        for _ in range(n):
            self._p.stepSimulation(**self._kw())
            self._steps += 1

    def render(
        self, width: int, height: int, eye: Vec3, target: Vec3, *, fov_deg: float = 55.0, up: Vec3 = (0.0, 0.0, 1.0)
    ) -> np.ndarray:
        """An RGB picture (height × width × 3, uint8) from pybullet's software TinyRenderer (no GPU, no screen)."""
        p = self._p
        view = p.computeViewMatrix(list(eye), list(target), list(up), **self._kw())
        proj = p.computeProjectionMatrixFOV(fov_deg, width / height, 0.05, 5.0, **self._kw())
        _, _, rgba, _, _ = p.getCameraImage(
            width, height, view, proj, renderer=p.ER_TINY_RENDERER, shadow=1, **self._kw()
        )
        return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3].copy()

    def close(self) -> None:
        if self._cid is not None and self._p.isConnected(self._cid):
            self._p.disconnect(self._cid)
        self._cid = None  # type: ignore[assignment]

    def __del__(self) -> None:  # noqa: D105 - release the pybullet client with the engine
        with contextlib.suppress(Exception):  # interpreter shutdown: pybullet may already be gone
            self.close()
