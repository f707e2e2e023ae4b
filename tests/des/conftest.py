from __future__ import annotations

from pathlib import Path

import pytest

DATA = Path("/work/shared/data/des")


@pytest.fixture(scope="session")
def des_data() -> Path:
    if not DATA.is_dir():
        pytest.skip("shared DES data not available")
    return DATA
