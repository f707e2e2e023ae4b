"""Descriptions and edits with control characters are 422 problems at the API, before any parsing."""

from __future__ import annotations

import pytest

from tests.api.problems import is_problem


@pytest.mark.parametrize("char", ["\x00", "\x08", "\x1f", "\x7f", "\x9b"])
def test_a_control_character_in_a_description_is_422(client, char):
    problem = is_problem(client.post("/api/scenes", json={"text": f"a dog{char} sits on a sofa"}), 422)
    assert problem["errors"][0]["field"] == "text"
    assert "control character" in problem["detail"] and f"U+{ord(char):04X}" in problem["detail"]
    assert "Value error" not in problem["detail"]


def test_a_control_character_in_an_edit_is_422(client):
    sid = client.post("/api/scenes", json={"text": "a dog"}).json()["id"]
    problem = is_problem(client.post(f"/api/scenes/{sid}/edits", json={"text": "make the dog\x00 bigger"}), 422)
    assert "control character" in problem["detail"]
    assert client.get(f"/api/scenes/{sid}").json()["revision"] == 1


def test_tabs_and_line_breaks_are_accepted(client):
    resp = client.post("/api/scenes", json={"text": "a dog\tsits.\r\nA cat sits.\n"})
    assert resp.status_code == 201, resp.text


@pytest.mark.parametrize("text", ["1000000 dogs, a thousand cats and 31 birds", "a million dogs, 1000 cats, 99 birds"])
def test_too_many_in_digits_or_words_is_capped_alike_then_held_to_the_scene_limit(real_client, text):
    # each count is capped at 12 of one object (the record says so), and 36 objects are more than a scene holds
    problem = is_problem(real_client.post("/api/scenes", json={"text": text}), 422)
    assert "36 objects" in problem["detail"] and "at most 30" in problem["detail"]


def test_counts_in_digits_add_up_to_the_scene_limit(real_client):
    problem = is_problem(real_client.post("/api/scenes", json={"text": "12 dogs, 12 cats and 7 birds"}), 422)
    assert "31 objects" in problem["detail"] and "at most 30" in problem["detail"]
