"""bench/soak.py in a short form: concurrent edits, undos, failing requests, creates and event streams
on a real server, then every revision checked against its record and its replay (the full soak is
`bench/soak.py`, 5 runs of 60 s)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow
ROOT = Path(__file__).resolve().parent.parent


def test_short_soak_finds_no_mismatch():
    done = subprocess.run(
        [sys.executable, "bench/soak.py", "--seconds", "12", "--runs", "1", "--streams", "15"],
        cwd=ROOT, capture_output=True, text=True, timeout=900,
    )
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-4000:]
    assert "0 mismatches" in done.stdout and "1 of 1 runs clean" in done.stdout, done.stdout
