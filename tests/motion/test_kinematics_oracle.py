"""An independent oracle for the IRB 120 kinematics: the URDF chain evaluated here, with its own parsing and its
own transforms (nothing from app.motion.robot but the code under test), so FK and IK are not checked only
against the same FK."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import app.motion
from app.motion.robot import robot_for

URDF = Path(app.motion.__file__).parent / "data" / "irb120_3_58.urdf"
AXIS5_LIMIT = np.radians(115.0)  # ABB's product specification, tighter than the URDF's 120 degrees
SAMPLES = 200


def _floats(text: str | None, default: str) -> np.ndarray:
    return np.array([float(v) for v in (text or default).split()])


def oracle_chain(tip: str = "tool0") -> list[dict]:
    """The joints from the root link to ``tip``: type, origin (4x4), axis and limits, as the URDF states them."""
    joints = {}
    for el in ET.parse(URDF).getroot().findall("joint"):
        origin, axis, limit = el.find("origin"), el.find("axis"), el.find("limit")
        xyz = _floats(origin.get("xyz") if origin is not None else None, "0 0 0")
        roll, pitch, yaw = _floats(origin.get("rpy") if origin is not None else None, "0 0 0")
        # URDF rpy: extrinsic x, y, z rotations, R = Rz(yaw) Ry(pitch) Rx(roll)
        t = np.eye(4)
        t[:3, :3] = rotation([0, 0, 1], yaw) @ rotation([0, 1, 0], pitch) @ rotation([1, 0, 0], roll)
        t[:3, 3] = xyz
        joints[el.find("child").get("link")] = {
            "parent": el.find("parent").get("link"),
            "type": el.get("type"),
            "origin": t,
            "axis": _floats(axis.get("xyz") if axis is not None else None, "1 0 0"),
            "lower": float(limit.get("lower")) if limit is not None else -np.inf,
            "upper": float(limit.get("upper")) if limit is not None else np.inf,
        }
    chain, link = [], tip
    while link in joints:
        chain.append(joints[link])
        link = joints[link]["parent"]
    return chain[::-1]


def rotation(axis, angle: float) -> np.ndarray:
    """Rodrigues' formula: the rotation by ``angle`` about the unit ``axis``."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * cross + (1 - np.cos(angle)) * cross @ cross


def oracle_fk(chain: list[dict], q: np.ndarray) -> np.ndarray:
    """tool0 in the base frame: the product of every joint's origin and, for a revolute joint, its rotation."""
    t = np.eye(4)
    angles = iter(q)
    for joint in chain:
        t = t @ joint["origin"]
        if joint["type"] == "revolute":
            r = np.eye(4)
            r[:3, :3] = rotation(joint["axis"], next(angles))
            t = t @ r
    return t


@pytest.fixture(scope="module")
def chain() -> list[dict]:
    return oracle_chain()


@pytest.fixture(scope="module")
def limits(chain) -> tuple[np.ndarray, np.ndarray]:
    revolute = [j for j in chain if j["type"] == "revolute"]
    lower = np.array([j["lower"] for j in revolute])
    upper = np.array([j["upper"] for j in revolute])
    lower[4], upper[4] = max(lower[4], -AXIS5_LIMIT), min(upper[4], AXIS5_LIMIT)
    return lower, upper


@pytest.fixture(scope="module")
def samples(limits) -> np.ndarray:
    return np.random.default_rng(120).uniform(*limits, size=(SAMPLES, 6))


def test_the_oracle_reads_six_revolute_joints_and_the_zero_pose(chain):
    assert [j["type"] for j in chain].count("revolute") == 6
    # the zero pose: the flange 302 + 72 mm out and 290 + 270 + 70 mm up (the IRB 120's link lengths)
    assert np.allclose(oracle_fk(chain, np.zeros(6))[:3, 3], [0.374, 0.0, 0.630])


def test_fk_agrees_with_the_oracle(chain, samples):
    app_poses = robot_for().fk(samples)
    for q, pose in zip(samples, app_poses, strict=True):
        expected = oracle_fk(chain, q)
        assert np.abs(pose[:3, 3] - expected[:3, 3]).max() < 1e-6  # metres
        assert np.abs(pose[:3, :3] - expected[:3, :3]).max() < 1e-9
    tip = robot_for().tcp(samples, 0.15)
    expected_tip = [oracle_fk(chain, q)[:3, 3] + 0.15 * oracle_fk(chain, q)[:3, 2] for q in samples]
    assert np.abs(tip - np.array(expected_tip)).max() < 1e-6


def test_ik_reproduces_the_oracles_poses(chain, limits, samples):
    lower, upper = limits
    targets = np.array([oracle_fk(chain, q) for q in samples])
    solutions, valid = robot_for().ik(targets)
    assert valid.any(axis=1).all()  # each sample's own joint vector is a solution within the limits
    checked = 0
    for target, sols, ok in zip(targets, solutions, valid, strict=True):
        for q in sols[ok]:
            assert ((q >= lower - 1e-9) & (q <= upper + 1e-9)).all()
            reached = oracle_fk(chain, q)
            assert np.abs(reached[:3, 3] - target[:3, 3]).max() < 1e-6
            assert np.abs(reached[:3, :3] - target[:3, :3]).max() < 1e-6
            checked += 1
    assert checked > 2 * SAMPLES  # most poses have several valid branches, and every one is checked
    # the sample itself is among its pose's branches (axes 4 and 6 up to whole turns)
    diff = np.abs(solutions - samples[:, None, :])
    diff[..., [3, 5]] = np.abs((diff[..., [3, 5]] + np.pi) % (2 * np.pi) - np.pi)
    assert (np.nanmin(np.where(valid, diff.max(axis=2), np.nan), axis=1) < 1e-6).all()
