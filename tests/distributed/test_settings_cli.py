"""The distributed deployment's settings and commands, without services: what is refused, and how."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from app.api.celery_app import make_celery, task_message, task_of_message
from app.api.generation import GenerationTask
from app.cli import cli
from app.settings import Settings
from tests.services import free_port


def test_the_broker_setting():
    assert Settings().broker is None  # the embedded default
    assert Settings(broker=" redis://h:6379/0 ").broker == "redis://h:6379/0"
    assert Settings(broker="").broker is None
    for bad in ("amqp://guest@h//", "h:6379", "sqlite"):
        with pytest.raises(ValueError):
            Settings(broker=bad)
    with pytest.raises(ValueError):
        Settings(pipeline_factory="no_colon")


def test_the_celery_app_delivers_at_least_once_one_at_a_time():
    conf = make_celery(Settings(broker="redis://127.0.0.1:1/0", redis_prefix="p:")).conf
    assert conf.task_acks_late and conf.task_reject_on_worker_lost and conf.worker_prefetch_multiplier == 1
    assert conf.broker_transport_options["global_keyprefix"] == "p:"
    assert conf.accept_content == ["json"]


def test_a_task_crosses_the_broker_as_json_and_back_unchanged():
    import json

    for task in (GenerationTask("create", "a dog", 3),
                 GenerationTask("edit", "a dog", 3, ("make it red",), "add a cat", base=b"\x80\x05state")):
        assert task_of_message(json.loads(json.dumps(task_message(task)))) == task


def test_worker_without_a_broker_is_refused_in_one_line(monkeypatch):
    monkeypatch.delenv("SKETCHBOT_BROKER", raising=False)
    result = CliRunner().invoke(cli, ["worker"])
    assert result.exit_code == 2 and "SKETCHBOT_BROKER is not set" in result.output


def test_worker_and_serve_with_an_unreachable_broker_exit_2(monkeypatch, tmp_path):
    monkeypatch.setenv("SKETCHBOT_BROKER", f"redis://127.0.0.1:{free_port()}/0")
    monkeypatch.setenv("SKETCHBOT_DATA_DIR", str(tmp_path))
    for command in (["worker"], ["serve", "--port", str(free_port())]):
        result = CliRunner().invoke(cli, command)
        assert result.exit_code == 2, result.output
        assert "cannot be reached" in result.output and "Traceback" not in result.output


def test_a_bad_broker_value_is_one_line_and_exit_2(monkeypatch):
    monkeypatch.setenv("SKETCHBOT_BROKER", "amqp://elsewhere//")
    for command in (["worker"], ["serve"]):
        result = CliRunner().invoke(cli, command)
        assert result.exit_code == 2 and "SKETCHBOT_BROKER" in result.output, result.output
