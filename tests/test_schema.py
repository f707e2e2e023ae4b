"""schemathesis against the running server's /openapi.json: no 5xx, every response matches its schema.

Runs schemathesis' own CLI (its pytest plugin does not support this pytest) against a real server on
127.0.0.1 with a bounded number of examples per operation and a fixed seed.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.live_server import live_server

CHECKS = ",".join([
    "not_a_server_error",
    "status_code_conformance",
    "content_type_conformance",
    "response_schema_conformance",
    "response_headers_conformance",
    "negative_data_rejection",
])


@pytest.fixture(scope="module")
def base_url(tmp_path_factory):
    with live_server(tmp_path_factory.mktemp("schema-data")) as url:
        yield url


@pytest.mark.slow
def test_api_conforms_to_its_schema(base_url, tmp_path):
    exe = Path(sys.executable).with_name("schemathesis")
    command = [str(exe if exe.exists() else shutil.which("schemathesis")), "run", f"{base_url}/openapi.json",
               "--checks", CHECKS, "--max-examples", "8", "--seed", "20261213", "--request-timeout", "120",
               "--generation-deterministic", "--no-color", "--report-dir", str(tmp_path)]
    proc = subprocess.run(command, capture_output=True, text=True, timeout=1500, cwd=tmp_path)
    output = proc.stdout + proc.stderr
    print(output[-2500:])  # the summary, for the CI log
    assert proc.returncode == 0, output[-6000:]
    assert "passed" in output.lower(), output[-3000:]
