"""The arm the drawings are planned for: its joint chain from the URDF, for the page's 3-D view.

The page does forward kinematics itself from this chain (frames as :class:`app.motion.robot.IRB120` reads them)
instead of parsing the URDF, so both sides share one reading of it.
"""

from __future__ import annotations

import math
from typing import Literal

from fastapi import APIRouter, Response
from pydantic import BaseModel, Field

from app.motion.robot import ROBOT_NAME, RobotConfig, robot_for

router = APIRouter(prefix="/api/robot", tags=["robot"])


class ChainJoint(BaseModel):
    name: str
    type: Literal["revolute", "continuous", "prismatic", "fixed", "floating", "planar"]
    xyz: list[float] = Field(description="Origin of the joint in its parent's frame, m")
    rpy: list[float] = Field(description="Roll, pitch, yaw of the joint frame in its parent's frame, rad "
                             "(R = Rz(yaw) Ry(pitch) Rx(roll))")
    axis: list[float] = Field(description="Rotation axis in the joint frame (unit vector)")
    lower_deg: float | None = Field(description="Joint limit as the planner uses it, deg (None: fixed)")
    upper_deg: float | None
    velocity_deg_s: float | None


class RobotModel(BaseModel):
    name: str
    chain: list[ChainJoint] = Field(description="Joints from the base to tool0, in order; the k-th revolute joint "
                                    "turns by the k-th angle of a trajectory's q (deg)")
    tip: Literal["tool0"] = "tool0"
    tcp: str = Field(description="How the pen tip follows from tool0")
    default_tool_length_mm: float
    default_paper_origin_mm: list[float] = Field(description="Top-left corner of the paper in the base frame, mm")
    default_paper_size_mm: list[float]


def _limit(v: float) -> float | None:
    return round(math.degrees(v), 6) if math.isfinite(v) else None


@router.get("", response_model=RobotModel, operation_id="get_robot")
def get_robot(response: Response) -> RobotModel:
    """The IRB 120's joint chain (URDF frames in metres and radians, limits in degrees), and the default pen
    and paper; a scene's own pen and paper are in its trajectory.json."""
    config = RobotConfig()
    robot = robot_for(config)
    revolute = {j.name: k for k, j in enumerate(robot.revolute)}
    chain = []
    for j in robot.chain:
        k = revolute.get(j.name)
        chain.append(ChainJoint(
            name=j.name, type=j.type, xyz=[float(v) for v in j.xyz], rpy=[float(v) for v in j.rpy],
            axis=[float(v) for v in j.axis],
            # the planner's limits (axis 5 per ABB's specification, tighter than the URDF's)
            lower_deg=_limit(robot.lower[k]) if k is not None else None,
            upper_deg=_limit(robot.upper[k]) if k is not None else None,
            velocity_deg_s=_limit(j.velocity) if k is not None else None,
        ))
    response.headers["Cache-Control"] = "public, max-age=3600"  # the URDF changes only with a release
    return RobotModel(
        name=ROBOT_NAME, chain=chain,
        tcp="tool0 origin + tool length along tool0 z (the pen points along tool0 z)",
        default_tool_length_mm=config.tool_length_mm,
        default_paper_origin_mm=[round(v * 1000.0, 4) for v in config.paper_origin_m],
        default_paper_size_mm=list(config.paper_size_mm),
    )
