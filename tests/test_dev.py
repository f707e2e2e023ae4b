"""dev.py, the README's set-up-and-test command CI runs: its order of steps, its exit statuses, and chromium
that cannot be installed being a failure under CI=true (a skip on a developer's machine)."""

from __future__ import annotations

import os
import subprocess

import pytest

import dev


@pytest.fixture()
def no_chromium(monkeypatch, tmp_path):
    monkeypatch.setattr(dev, "CHROMIUM", tmp_path / "no-chromium")


def test_chromium_that_cannot_be_installed_fails_under_ci(no_chromium, monkeypatch, capsys):
    monkeypatch.setattr(os, "geteuid", lambda: 1000)
    monkeypatch.setenv("CI", "true")
    with pytest.raises(SystemExit) as exited:
        dev.ensure_chromium()
    assert exited.value.code == 1
    err = capsys.readouterr().err
    assert "CI=true" in err and "not installed and cannot be" in err


def test_chromium_that_cannot_be_installed_is_a_skip_elsewhere(no_chromium, monkeypatch, capsys):
    monkeypatch.setattr(os, "geteuid", lambda: 1000)
    monkeypatch.delenv("CI", raising=False)
    assert dev.ensure_chromium() is None
    assert "the browser tests will be skipped" in capsys.readouterr().err


def test_as_root_chromium_is_installed_and_must_then_exist(no_chromium, monkeypatch, capsys):
    commands: list[tuple[str, ...]] = []
    monkeypatch.setattr(os, "geteuid", lambda: 0)
    monkeypatch.setattr(dev.shutil, "which", lambda name: f"/usr/bin/{name}")
    monkeypatch.setattr(dev, "run", lambda *cmd, **_: commands.append(cmd))
    monkeypatch.setenv("CI", "true")
    with pytest.raises(SystemExit) as exited:  # the package did not give /usr/bin/chromium
        dev.ensure_chromium()
    assert exited.value.code == 1
    assert [c[:2] for c in commands] == [("apt-get", "update"), ("apt-get", "install")]
    assert "chromium" in commands[1]
    assert f"no {dev.CHROMIUM}" in capsys.readouterr().err


@pytest.mark.parametrize(("pytest_status", "exit_status"), [(0, 0), (1, 1), (2, 2), (5, 1)])
def test_test_sets_up_then_runs_pytest_and_no_test_is_a_failure(monkeypatch, pytest_status, exit_status):
    steps: list[object] = []
    monkeypatch.setattr(dev, "ensure_environment", lambda extras: steps.append(("environment", extras)))
    monkeypatch.setattr(dev, "ensure_chromium", lambda: steps.append("chromium"))

    def fake_run(cmd, **kwargs):
        assert cmd[0] == str(dev.PYTHON)  # the virtualenv's python
        steps.append(("pytest", cmd[1:], kwargs["cwd"]))
        return subprocess.CompletedProcess(cmd, pytest_status)

    monkeypatch.setattr(dev.subprocess, "run", fake_run)
    with pytest.raises(SystemExit) as exited:
        dev.main(["test", "-q", "tests/api"])
    assert exited.value.code == exit_status
    pytest_run = ("pytest", ["-m", "pytest", "-q", "tests/api"], dev.ROOT)
    assert steps == [("environment", "dev,torch"), "chromium", pytest_run]
