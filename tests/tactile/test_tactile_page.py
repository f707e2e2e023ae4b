"""The page's Tactile tab in headless Chromium: upload a recording, see the onset and the four plots."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from app.tactile.synthetic import slide
from tests.api.fakes import FakePipeline
from tests.conftest import require_tool
from tests.live_server import live_server

CHROMIUM: Path = require_tool("chromium")
ARTIFACTS = Path(__file__).resolve().parent.parent / "artifacts"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]

pytestmark = pytest.mark.browser


def test_tactile_tab_uploads_and_plots(tmp_path) -> None:
    from playwright.sync_api import sync_playwright

    t = np.arange(300) / 47.0
    prog = np.clip((t - 2.0) / 3.0, 0, 1)
    np.save(tmp_path / "slide.npy", slide((14, 6), (3.0, 2.5), np.stack([prog * 6, prog * 0.4], 1), noise=0.01))
    (tmp_path / "bad.csv").write_text("0,1,2\n")
    with live_server(tmp_path / "data", pipeline=FakePipeline()) as url, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=FLAGS)
        page = browser.new_page(viewport={"width": 1200, "height": 900})
        page.add_init_script("window.__csp = []; document.addEventListener('securitypolicyviolation',"
                             " (e) => window.__csp.push(e.violatedDirective));")
        page.goto(f"{url}/#tactile")
        assert page.locator("#view-tactile").is_visible()
        page.set_input_files("#tc-file", str(tmp_path / "bad.csv"))
        page.click("#tc-run")
        page.wait_for_selector("#tc-error:not([hidden])")
        assert "columns" in page.inner_text("#tc-error")
        page.set_input_files("#tc-file", str(tmp_path / "slide.npy"))
        page.fill("#tc-rate", "47")
        page.click("#tc-run")
        page.wait_for_selector("#tc-result:not([hidden])")
        summary = page.inner_text("#tc-summary")
        # The slide starts at 2.0 s at 2 taxels/s; a slip is flagged once it has moved half a taxel (0.25 s).
        assert "slip onset at 2.2" in summary and "300 frames of 14×6" in summary
        assert page.locator("#tc-f1 circle.tc-slip").count() > 50
        assert page.locator("#tc-disp polyline").count() == 2
        assert page.evaluate("window.__csp") == []
        ARTIFACTS.mkdir(exist_ok=True)
        page.screenshot(path=str(ARTIFACTS / "tactile_tab.png"), full_page=True)
        browser.close()
