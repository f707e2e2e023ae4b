"""GET /api/robot: the joint chain the page's 3-D view computes forward kinematics from."""

from __future__ import annotations

import math

import numpy as np

from app.motion.robot import RobotConfig, robot_for


def _rpy(r: float, p: float, y: float) -> np.ndarray:
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _fk_from_chain(chain: list[dict], q_deg: np.ndarray) -> np.ndarray:
    """tool0 from the served chain alone, the way static/arm3d.js does it (axis-angle per revolute joint)."""
    t = np.eye(4)
    k = 0
    for j in chain:
        o = np.eye(4)
        o[:3, :3] = _rpy(*j["rpy"])
        o[:3, 3] = j["xyz"]
        t = t @ o
        if j["type"] in ("revolute", "continuous"):
            a = np.asarray(j["axis"], float)
            a /= np.linalg.norm(a)
            kx = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
            th = math.radians(q_deg[k])
            r = np.eye(4)
            r[:3, :3] = np.eye(3) + math.sin(th) * kx + (1 - math.cos(th)) * kx @ kx
            t = t @ r
            k += 1
    return t


def test_the_served_chain_gives_the_planner_s_forward_kinematics(client):
    resp = client.get("/api/robot")
    assert resp.status_code == 200
    body = resp.json()
    assert body["name"] == "ABB IRB 120-3/0.58" and body["tip"] == "tool0"
    chain = body["chain"]
    revolute = [j for j in chain if j["type"] == "revolute"]
    assert [j["name"] for j in revolute] == [f"joint_{k}" for k in range(1, 7)]
    assert chain[-1]["type"] == "fixed" and chain[-1]["rpy"][1] == math.pi / 2  # tool0: pitched onto link_6 x
    assert revolute[4]["upper_deg"] == 115.0  # the planner's axis-5 limit, not the URDF's 120
    config = RobotConfig()
    assert body["default_tool_length_mm"] == config.tool_length_mm
    assert body["default_paper_origin_mm"] == [201.5, 105.0, 0.0]
    robot = robot_for(config)
    rng = np.random.default_rng(7)
    lo, hi = np.degrees(robot.lower), np.degrees(robot.upper)
    for _ in range(20):
        q = rng.uniform(lo, hi)
        assert np.allclose(_fk_from_chain(chain, q), robot.fk(np.radians(q)), atol=1e-9)


def test_robot_model_is_cacheable_and_secured(client):
    resp = client.get("/api/robot")
    assert "max-age" in resp.headers["cache-control"]
    assert resp.headers["x-content-type-options"] == "nosniff"
    assert client.post("/api/robot").status_code == 405


def test_the_3d_view_s_modules_are_served_as_javascript(client):
    """Module scripts need a JavaScript MIME type (nosniff is on), from this origin: the vendored three.js too."""
    for path in ("/static/arm3d.js", "/static/vendor/three/three.module.min.js",
                 "/static/vendor/three/three.core.min.js"):
        resp = client.get(path)
        assert resp.status_code == 200, path
        assert resp.headers["content-type"].split(";")[0] in ("text/javascript", "application/javascript"), path
    assert "MIT" in client.get("/static/vendor/three/LICENSE").text
    page = client.get("/")
    assert '<script type="module" src="/static/arm3d.js"></script>' in page.text
    csp = page.headers["content-security-policy"]
    assert "script-src 'self';" in csp and "unsafe" not in csp
