"""The page in headless Chromium (Debian's package) driven by Playwright, against a real server.

Screenshots go to tests/artifacts/ (git-ignored) to be looked at.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests.conftest import require_tool
from tests.live_server import live_server

CHROMIUM: Path = require_tool("chromium")  # /usr/bin/chromium: skipped without it, a failure under CI=true
ARTIFACTS = Path(__file__).resolve().parent / "artifacts"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
REFERENCE = "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog."

pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    with live_server(tmp_path_factory.mktemp("data")) as url:
        yield url


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=FLAGS)
        yield b
        b.close()


#: Collects the page's Content-Security-Policy violations into window.__csp (read with csp_violations).
WATCH_CSP = """window.__csp = [];
document.addEventListener("securitypolicyviolation",
  (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));"""


def new_page(browser, **options):
    page = browser.new_page(**options)
    page.add_init_script(WATCH_CSP)
    return page


def csp_violations(page) -> list[str]:
    return page.evaluate("window.__csp")


def box_area(page, label: str) -> float:
    rows = page.locator("#panel-layout table").first.locator("tbody tr")
    for i in range(rows.count()):
        cells = rows.nth(i).locator("th, td").all_inner_texts()
        if cells[1] == label:
            return float(cells[4]) * float(cells[5])
    raise AssertionError(f"no {label} in the layout table")


def layout_boxes(page) -> dict[str, list[str]]:
    rows = page.locator("#panel-layout table").first.locator("tbody tr")
    return {rows.nth(i).locator("th").inner_text(): rows.nth(i).locator("td").all_inner_texts()
            for i in range(rows.count())}


#: The boxes of the page's parts in page coordinates, and whether a tap at points across each reaches it.
MEASURE = """(selectors) => {
  const box = (el) => {
    const r = el.getBoundingClientRect(), x = window.scrollX, y = window.scrollY;
    return {left: r.left + x, right: r.right + x, top: r.top + y, bottom: r.bottom + y, width: r.width};
  };
  const reachable = (el) => {
    el.scrollIntoView({block: "center", inline: "nearest"});
    const r = el.getBoundingClientRect();
    return [[0.5, 0.5], [0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]].every(([fx, fy]) => {
      const hit = document.elementFromPoint(r.left + fx * r.width, r.top + fy * r.height);
      return hit !== null && (hit === el || el.contains(hit));
    });
  };
  const parts = {};
  for (const sel of selectors) {
    const el = document.querySelector(sel);
    parts[sel] = {reachable: reachable(el), ...box(el)};
  }
  window.scrollTo(0, 0);
  return {scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth, parts,
          panes: [...document.querySelectorAll("#result .panes > .pane")].map(box)};
}"""


def measure(page, *selectors: str) -> dict:
    return page.evaluate(MEASURE, list(selectors))


def test_describe_edit_download(server, browser, tmp_path):
    ARTIFACTS.mkdir(exist_ok=True)
    page = new_page(browser, viewport={"width": 1280, "height": 1000}, accept_downloads=True)
    page.goto(server + "/")
    page.fill("#text", REFERENCE)
    page.click("#draw")
    page.wait_for_selector("#drawing-frame svg path", timeout=120_000)
    assert page.locator("#drawing-frame svg path").count() >= 20
    assert page.locator("#stages li.done").count() >= 5
    page.click("#tab-fidelity")  # one row per relation (the dog in front of the sofa, the chair left of it)
    assert page.locator("#panel-fidelity table").first.locator("tbody tr").count() == 2
    assert "%" in page.locator("#panel-fidelity").inner_text()
    page.click("#tab-frames")
    page.screenshot(path=str(ARTIFACTS / "page-drawn.png"), full_page=True)

    before = layout_boxes(page)
    dog_before = box_area(page, "dog")
    page.fill("#edit-text", "make the dog bigger")
    page.click("#edit")
    page.wait_for_function("() => document.querySelector('#downloads span')?.textContent.includes('Revision 2')",
                           timeout=120_000)
    assert box_area(page, "dog") > dog_before
    after = layout_boxes(page)
    for object_id, cells in before.items():
        if cells[0] != "dog":
            assert after[object_id] == cells, f"{object_id} moved or changed size"
    page.screenshot(path=str(ARTIFACTS / "page-edited.png"), full_page=True)

    expected = {".svg": r"<path\b", ".mod": r"^MODULE ", ".gcode": r"^G1 X[-0-9.]+ Y[-0-9.]+ F[0-9.]+$"}
    for name, suffix in (("Drawing (SVG)", ".svg"), ("ABB RAPID", ".mod"), ("G-code", ".gcode")):
        with page.expect_download() as info:
            page.get_by_role("link", name=name).click()
        target = tmp_path / f"download{suffix}"
        info.value.save_as(target)
        assert re.search(expected[suffix], target.read_text(), re.MULTILINE), name

    page.click("#play")
    page.wait_for_function("() => document.querySelector('#play-status').textContent === 'done'", timeout=60_000)
    wide = measure(page)
    assert len(wide["panes"]) == 2 and wide["panes"][1]["left"] >= wide["panes"][0]["right"]  # side by side

    page.set_viewport_size({"width": 390, "height": 844})
    page.screenshot(path=str(ARTIFACTS / "page-phone.png"), full_page=True)
    phone = measure(page, "#text", "#draw")
    assert phone["innerWidth"] == 390
    assert phone["scrollWidth"] <= phone["innerWidth"], "the page scrolls sideways on a phone"
    for selector in ("#text", "#draw"):
        part = phone["parts"][selector]
        assert page.locator(selector).is_visible(), selector
        assert part["reachable"], f"{selector} is covered by something else"
        assert part["left"] >= 0 and part["right"] <= phone["innerWidth"], (selector, part)
    text, draw = phone["parts"]["#text"], phone["parts"]["#draw"]
    assert draw["top"] >= text["bottom"] or draw["left"] >= text["right"], "the Draw button overlaps the text box"
    scene_pane, drawing_pane = phone["panes"]
    assert drawing_pane["top"] >= scene_pane["bottom"], "the scene and the drawing are not stacked"
    for pane in phone["panes"]:
        assert pane["left"] >= 0 and pane["right"] <= phone["innerWidth"] and pane["width"] > 0.8 * 390, pane
    assert csp_violations(page) == []  # the page works under its Content-Security-Policy
    page.close()


def test_a_setting_alone_is_drawn_and_said(server, browser):
    # a setting and nothing to draw in it: the backdrop's lines are drawn, the page says there is no object
    page = new_page(browser)
    page.goto(server + "/")
    page.fill("#text", "An empty road late at night.")
    page.click("#draw")
    # (attached, not visible: the kerbs are straight lines, whose boxes have no height)
    page.wait_for_selector("#drawing-frame svg path", state="attached", timeout=120_000)
    assert page.locator("#drawing-frame svg path").count() >= 3
    assert "backdrop alone" in page.inner_text("#warnings")
    page.click("#tab-fidelity")
    assert "the road backdrop alone" in page.locator("#panel-fidelity").inner_text()
    page.fill("#edit-text", "add a car on the road")
    page.click("#edit")
    page.wait_for_function("() => document.querySelector('#downloads span')?.textContent.includes('Revision 2')",
                           timeout=120_000)
    assert "backdrop alone" not in page.locator("#panel-fidelity").inner_text()
    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "page-setting-alone.png"), full_page=True)
    assert csp_violations(page) == []
    page.close()


def test_errors_are_shown_next_to_the_box(server, browser):
    page = new_page(browser)
    page.goto(server + "/")
    page.fill("#text", "Colourless green ideas sleep furiously.")
    page.click("#draw")
    page.wait_for_selector("#describe-error:not([hidden])", timeout=60_000)
    assert "object" in page.inner_text("#describe-error").lower()
    page.fill("#text", "")
    page.click("#draw")
    assert "Describe a scene" in page.inner_text("#describe-error")
    assert csp_violations(page) == []
    page.close()


def test_docs_work_under_their_csp(server, browser):
    page = new_page(browser)
    page.goto(server + "/docs")
    page.wait_for_selector(".opblock", timeout=30_000)  # the inline script ran and fetched /openapi.json
    page.locator(".opblock-summary").first.click()
    page.wait_for_selector(".opblock-body", timeout=10_000)
    assert csp_violations(page) == []
    page.close()


#: The camera picture on screen is the one the page asked for when the command had finished.
SHOWS_LAST_PICTURE = """() => {
  const img = document.querySelector('#wc-camera');
  return img.naturalWidth === 320 && img.dataset.shown === img.dataset.asked
    && img.dataset.asked === document.querySelector('#wc-live').dataset.finished;
}"""


def test_workcell_tab_runs_a_pick_and_shows_events_and_the_camera(server, browser):
    """The Workcell tab on the real physics: a session on Fig. 2.8's table, the pick with the experiment's swap,
    the event log, plan, V(k) and camera picture as the stream delivers them; a disturbance; the drawing tab intact."""
    ARTIFACTS.mkdir(exist_ok=True)
    page = new_page(browser, viewport={"width": 1280, "height": 1100})
    page.goto(server + "/")
    page.click("#tab-view-workcell")
    assert page.locator("#view-drawing").is_hidden() and page.locator("#view-workcell").is_visible()
    page.wait_for_selector("#wc-scenario option[value=pick_big_brown]", state="attached", timeout=30_000)
    page.select_option("#wc-scenario", "pick_big_brown")
    page.click("#wc-start")
    page.wait_for_selector("#wc-live:not([hidden])", timeout=60_000)
    page.wait_for_function("() => document.querySelector('#wc-camera').naturalWidth === 320", timeout=30_000)
    assert page.input_value("#wc-command") == "pick up the big brown block on the table"
    assert "On(brown_big,table)" in page.inner_text("#wc-facts")

    page.check("#wc-scripted")  # with the swap during the approach
    page.click("#wc-run")
    page.wait_for_function("() => document.querySelector('#wc-status').textContent.startsWith('Done')",
                           timeout=120_000)
    log = page.inner_text("#wc-log")
    for word in ("command", "move", "exception", "swap", "plan 1", "object_in", "V(1)"):
        assert word in log, word
    # the command box talks to the interaction manager (chapter 3): a command it knows is done, with its goal
    assert "done: In(brown_big,gripper)" in log
    assert page.locator("#wc-log li").count() >= 15
    assert "pick(brown_big" in page.inner_text("#wc-plan")
    assert page.locator("#wc-vplot circle").count() >= 2
    assert "In(brown_big,gripper)" in page.inner_text("#wc-facts")
    page.wait_for_function(SHOWS_LAST_PICTURE, timeout=30_000)  # the picture asked for after the command ended
    page.screenshot(path=str(ARTIFACTS / "page-workcell.png"), full_page=True)

    page.click("[data-disturb=push_obstacle]")
    page.wait_for_function("() => document.querySelector('#wc-disturb-note').textContent.includes('pushed in')",
                           timeout=30_000)
    page.click("[data-disturb=remove_obstacle]")
    page.wait_for_function("() => document.querySelector('#wc-disturb-note').textContent.includes('removed')",
                           timeout=30_000)
    page.fill("#wc-command", "pick up the purple block")
    page.click("#wc-run")
    page.wait_for_selector("#wc-error:not([hidden])", timeout=60_000)
    assert "purple" in page.inner_text("#wc-error")

    # the castle of section 2.5.2.2: DRM_goal, f and the order W5, W2, W3, W1, W4; W5 stays where it is, so four
    # operations, and V(k) falls 90, 80, 70, 40, 0
    page.select_option("#wc-scenario", "castle")
    page.click("#wc-start")
    page.wait_for_function("() => document.querySelector('#wc-command').value.startsWith('A blue workpiece')",
                           timeout=60_000)
    page.uncheck("#wc-scripted")
    page.click("#wc-run")
    page.wait_for_function("() => document.querySelector('#wc-status').textContent.startsWith('Done')",
                           timeout=180_000)
    assert "Order: W5 → W2 → W3 → W1 → W4" in page.inner_text("#wc-plan")
    assert page.locator("#wc-plan table tbody tr").count() == 5
    assert page.locator("#wc-vplot circle").count() == 5  # V(0) .. V(4)
    log = page.inner_text("#wc-log")
    assert "V(0) 90" in log and "V(4) 0" in log
    page.wait_for_function(SHOWS_LAST_PICTURE, timeout=30_000)
    page.screenshot(path=str(ARTIFACTS / "page-workcell-castle.png"), full_page=True)

    page.set_viewport_size({"width": 390, "height": 844})
    page.screenshot(path=str(ARTIFACTS / "page-workcell-phone.png"), full_page=True)
    assert page.evaluate("document.documentElement.scrollWidth") <= 390, "the workcell tab scrolls sideways"
    page.set_viewport_size({"width": 1280, "height": 1100})
    page.click("#tab-view-drawing")
    assert page.locator("#describe-form").is_visible() and page.locator("#view-workcell").is_hidden()
    assert csp_violations(page) == []
    page.close()


def _say(page, text: str, replies: int) -> str:
    """Type ``text`` into the Workcell tab's command box and wait for the robot's ``replies``-th answer."""
    page.fill("#wc-command", text)
    page.click("#wc-run")
    page.wait_for_function(
        f"() => document.querySelectorAll('#wc-talk li.robot').length >= {replies}"
        " && !document.querySelector('#wc-run').disabled",
        timeout=120_000,
    )
    return page.locator("#wc-talk li.robot").nth(replies - 1).inner_text()


def test_workcell_tab_teaches_a_skill_in_a_conversation_and_shows_the_knowledge_base(server, browser):
    """Chapter 3 on the page: "pick up" is unknown, taught step by step from the primitive skills, shown with its
    precondition and postcondition in the knowledge base, renamed and deleted there."""
    page = new_page(browser, viewport={"width": 1280, "height": 1400})
    page.on("dialog", lambda d: d.accept("grab it") if d.type == "prompt" else d.accept())
    page.goto(server + "/#workcell")
    page.wait_for_selector("#wc-scenario option[value=sort_lesson]", state="attached", timeout=30_000)
    page.select_option("#wc-scenario", "sort_lesson")
    page.click("#wc-start")
    page.wait_for_selector("#wc-live:not([hidden])", timeout=60_000)
    page.wait_for_selector("#wc-skills tr", timeout=30_000)
    assert "close the gripper" in page.inner_text("#wc-skills")  # the primitives are listed from the start
    assert "Done" in (said := _say(page, "move to the red bottle", 1)) or "done" in said
    assert "Show me step by step?" in _say(page, "pick up", 2)
    assert page.inner_text("#wc-mode") == "query"
    _say(page, "yes", 3)
    assert page.inner_text("#wc-mode") == "teaching and learning"
    _say(page, "close the gripper", 4)
    _say(page, "lift", 5)
    learned = _say(page, "done", 6)
    assert learned.startswith("Robot: I learned to pick up") and page.inner_text("#wc-mode") == "action execution"
    page.wait_for_selector("#wc-skills tr[data-key='pick up']", timeout=10_000)
    row = page.locator("#wc-skills tr[data-key='pick up']").inner_text()
    assert "On(a,table) ∧ At(a,gripper) → InAir(a) ∧ In(a,gripper)" in row and "close the gripper; lift" in row
    assert page.locator("#wc-error").is_hidden()  # "show me step by step?" is a question, not an error
    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "page-workcell-teaching.png"), full_page=True)
    page.click("#wc-skills tr[data-key='pick up'] button:has-text('Rename')")
    page.wait_for_selector("#wc-skills tr[data-key='grab']", timeout=10_000)
    page.click("#wc-skills tr[data-key='grab'] button:has-text('Delete')")
    page.wait_for_function("() => document.querySelector('#wc-kb-note').textContent.startsWith('Forgot')")
    assert page.locator("#wc-skills tr[data-key='grab']").count() == 0
    assert csp_violations(page) == []
    page.close()


#: The SVG paths of the drawing pane drawn in full now (shown, no dash), and those not begun (hidden).
PEN_PATH_SHOWN = """() => {
  const paths = [...document.querySelectorAll('#drawing-frame svg path')];
  const hidden = (p) => getComputedStyle(p).visibility === 'hidden';
  return {full: paths.filter((p) => !hidden(p) && !p.style.strokeDasharray).length,
          hidden: paths.filter(hidden).length, total: paths.length};
}"""


def _state(page) -> dict:
    return page.evaluate("window.sketchbotArm.state()")


def test_the_arm_draws_the_reference_scene_in_3d(server, browser):
    """Issue 18's arm on the page: the IRB 120 in 3-D plays trajectory.json on the drawing pane's clock; its FK
    agrees with app/motion/robot.py's; pause, scrub and speed; a screenshot mid-drawing; a phone's width."""
    import json
    import urllib.request

    import numpy as np

    from app.motion.robot import RobotConfig, robot_for
    from app.motion.timing import time_parts

    ARTIFACTS.mkdir(exist_ok=True)
    page = new_page(browser, viewport={"width": 1280, "height": 1000})
    page.goto(server + "/")
    page.fill("#text", REFERENCE)
    page.click("#draw")
    page.wait_for_function("() => window.sketchbotArm && window.sketchbotArm.ready", timeout=120_000)
    assert page.evaluate("window.sketchbotArm.webgl"), "no WebGL: the 3-D view is not drawn"
    link = page.evaluate("window.sketchbotScene.links['trajectory.json']")
    with urllib.request.urlopen(server + link) as resp:
        doc = json.load(resp)
    wp = doc["waypoints"]
    t = np.array([w["t"] for w in wp])
    tcp = np.array([w["tcp"] for w in wp])
    down = np.array([w["pen"] == "down" for w in wp])
    state = _state(page)
    assert state["waypoints"] == len(wp) and abs(state["duration"] - t[-1]) < 1e-9

    # the page's forward kinematics (from /api/robot's chain) against the planner's, at random joint angles
    robot = robot_for(RobotConfig())
    rng = np.random.default_rng(18)
    lo, hi = np.degrees(robot.lower), np.degrees(robot.upper)
    for q in rng.uniform(lo, hi, size=(12, 6)):
        ours = np.array(page.evaluate("(q) => window.sketchbotArm.fk(q, 150)", q.tolist()))
        assert np.allclose(ours, robot.tcp(np.radians(q), 0.150)[0] * 1000.0, atol=1e-6), q
    # ... and against trajectory.json's own TCP positions, at every 25th waypoint and the last
    samples = [*range(0, len(wp), 25), len(wp) - 1]
    assert page.evaluate("(i) => window.sketchbotArm.tcpError(i)", samples) < 0.5

    # the drawing time's parts, computed on the page from the pen states, are the planner's segment kinds
    parts = time_parts(t, tcp / 1000.0, down)
    for ours, theirs in (("pen_down", "pen_down"), ("lift", "lift"), ("travel", "travel")):
        assert abs(state["parts"][ours] - parts[theirs]) < 1e-6, (ours, state["parts"], parts)
    runs = int((down[1:] & ~down[:-1]).sum() + down[0])
    assert state["strokes"] == runs == page.locator("#drawing-frame svg path").count()
    table = page.inner_text("#arm-parts")
    for word in ("Drawing time", "Pen down", "Lifts and lowerings", "Pen-up travel", f"{t[-1]:.1f} s"):
        assert word in table, word
    assert f"{t[-1]:.1f} s to draw" in page.inner_text("#drawing-stats")

    # speed: the clock runs at the chosen multiple of the wall clock
    for rate in ("2", "10"):
        page.select_option("#arm-speed", rate)
        page.evaluate("window.sketchbotArm.seek(0)")
        page.click("#play")
        start = page.evaluate("[performance.now(), window.sketchbotArm.state().t]")
        page.wait_for_timeout(1200)
        end = page.evaluate("[performance.now(), window.sketchbotArm.state().t]")
        # pause in the page's own thread, if still playing: on a busy machine the 10x run may reach the end of the
        # drawing before a click lands, and the button is then disabled (the click on it is tested below)
        page.evaluate("() => { const b = document.getElementById('arm-pause'); if (!b.disabled) b.click(); }")
        wall = (end[0] - start[0]) / 1000.0
        assert end[1] - start[1] <= 1.05 * int(rate) * wall + 0.1, (rate, wall, start, end)
        if end[1] < t[-1]:  # (a clock that reached the end says nothing of its rate)
            assert 0.6 * int(rate) * wall <= end[1] - start[1], (rate, wall, start, end)

    # play from 45 % at 2x and pause mid-drawing (a slow speed: a busy machine's click still lands before the
    # end): the arm, the 3-D ink and the drawing pane all stand at the same time
    page.select_option("#arm-speed", "2")
    page.evaluate(f"window.sketchbotArm.seek({0.45 * t[-1]})")
    page.click("#play")
    page.wait_for_function(f"() => window.sketchbotArm.state().t > {0.55 * t[-1]}", timeout=60_000)
    page.click("#arm-pause")
    paused = _state(page)
    page.wait_for_timeout(400)
    assert _state(page)["t"] == paused["t"] and not paused["playing"] and page.inner_text("#play-status") == "paused"
    i = int(np.searchsorted(t, paused["t"], side="right") - 1)
    assert 0 < paused["inkedUpTo"] <= i < len(wp) - 1
    starts = np.flatnonzero(down & ~np.r_[False, down[:-1]])
    ends = np.flatnonzero(down & ~np.r_[down[1:], False])
    shown = page.evaluate(PEN_PATH_SHOWN)
    assert shown["full"] == int((ends <= i).sum()), (shown, i)  # strokes finished by now, no more
    assert shown["hidden"] == int((starts > i).sum()), (shown, i)  # strokes not begun, all hidden
    assert 0 < shown["full"] < shown["total"]
    tip = np.array(page.evaluate("window.sketchbotArm.shownTip()"))
    clock_tcp = np.array(page.evaluate(f"window.sketchbotArm.sample({paused['t']}).tcp"))
    assert np.linalg.norm(tip - clock_tcp) < 0.5  # the marker's point is where the clock says the pen is
    assert f"{paused['t']:.1f} s / {t[-1]:.1f} s" in page.inner_text("#arm-clock")
    page.locator("#arm3d").scroll_into_view_if_needed()
    page.locator("#arm3d").screenshot(path=str(ARTIFACTS / "arm3d-mid-drawing.png"))
    page.screenshot(path=str(ARTIFACTS / "page-arm3d.png"), full_page=True)

    # scrub back to a quarter: the clock, the arm and the ink follow; the pen path shows fewer strokes
    quarter = round(0.25 * t[-1], 2)
    page.evaluate(f"""() => {{ const s = document.querySelector('#arm-scrub'); s.value = '{quarter}';
                             s.dispatchEvent(new Event('input', {{bubbles: true}})); }}""")
    scrubbed = _state(page)
    assert abs(scrubbed["t"] - quarter) <= float(page.get_attribute("#arm-scrub", "step")) and not scrubbed["playing"]
    assert scrubbed["inkedUpTo"] < paused["inkedUpTo"]
    assert page.evaluate(PEN_PATH_SHOWN)["full"] < shown["full"]

    # to the end: the whole drawing is shown again
    page.select_option("#arm-speed", "10")
    page.click("#play")
    page.wait_for_function("() => document.querySelector('#play-status').textContent === 'done'", timeout=60_000)
    assert page.evaluate(PEN_PATH_SHOWN)["full"] == runs
    assert _state(page)["t"] == t[-1]

    page.set_viewport_size({"width": 390, "height": 844})
    page.locator("#arm3d").scroll_into_view_if_needed()
    page.screenshot(path=str(ARTIFACTS / "page-arm3d-phone.png"), full_page=True)
    phone = measure(page, "#arm-view", "#play", "#arm-scrub")
    assert phone["scrollWidth"] <= phone["innerWidth"] == 390, "the page scrolls sideways on a phone"
    for selector in ("#arm-view", "#play", "#arm-scrub"):
        part = phone["parts"][selector]
        assert part["left"] >= 0 and part["right"] <= 390 and part["reachable"], (selector, part)
    assert phone["parts"]["#arm-view"]["width"] > 0.8 * 390
    assert csp_violations(page) == []
    page.close()
