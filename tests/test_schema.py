"""schemathesis against the running server's /openapi.json: no 5xx, every response matches its schema.

Runs schemathesis' own CLI (its pytest plugin does not support this pytest) against a real server on
127.0.0.1 with a bounded number of examples per operation and a fixed seed.
"""

from __future__ import annotations

import shutil
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import uvicorn

from app.api import create_app
from app.settings import Settings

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
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    app = create_app(Settings(data_dir=tmp_path_factory.mktemp("schema-data")))
    srv = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 60
    while not srv.started:
        assert time.monotonic() < deadline, "server did not start"
        time.sleep(0.05)
    yield f"http://127.0.0.1:{port}"
    srv.should_exit = True
    thread.join(10)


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
