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
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass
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
    def load_robot(self, urdf: str, base: Vec3) -> int: ...
    def remove(self, body: int) -> None: ...
    def exists(self, body: int) -> bool: ...
    def pose(self, body: int) -> tuple[Vec3, Quat]: ...
    def set_pose(self, body: int, position: Vec3, orientation: Quat) -> None: ...
    def velocity(self, body: int) -> tuple[Vec3, Vec3]: ...
    def aabb(self, body: int, link: int = -1) -> tuple[Vec3, Vec3]: ...
    def contacts(self, body: int, other: int | None = None, link: int | None = None) -> list[Contact]: ...
    def closest_distance(self, body: int, other: int, max_distance: float, link: int | None = None) -> float | None: ...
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

    def load_robot(self, urdf: str, base: Vec3) -> int:
        body = self._p.loadURDF(urdf, list(base), useFixedBase=True, **self._kw())
        self._bodies.add(body)
        return body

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
        return [
            Contact(a=c[1], b=c[2], link_a=c[3], link_b=c[4], normal_force=float(c[9]), distance=float(c[8]))
            for c in self._p.getContactPoints(bodyA=body, **kw)
        ]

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
