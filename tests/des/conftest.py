from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def des_data(shared_dir: Path) -> Path:
    return shared_dir / "data" / "des"
