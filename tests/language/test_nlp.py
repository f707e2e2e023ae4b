"""The one function that loads the spaCy pipeline."""

from __future__ import annotations

import pytest

from app.errors import SketchbotError
from app.language import DEFAULT_MODEL, load_nlp, parse_description, parse_descriptions, parse_edit
from app.language import nlp as nlp_module


def test_loaded_once_per_process_and_name():
    assert load_nlp() is load_nlp() is load_nlp(DEFAULT_MODEL)
    assert {"tagger", "parser", "lemmatizer"} <= set(load_nlp().pipe_names)


def test_the_model_is_named_by_the_caller():
    with pytest.raises(SketchbotError, match="no_such_spacy_model_xyz"):
        load_nlp("no_such_spacy_model_xyz")


def test_the_entry_points_pass_the_model_name_on():
    dog = parse_description("a dog").entities
    for parse in (lambda m: parse_description("a dog", model=m), lambda m: parse_descriptions(["a dog"], model=m),
                  lambda m: parse_edit("make the dog bigger", dog, model=m)):
        with pytest.raises(SketchbotError, match="no_such_spacy_model_xyz"):
            parse("no_such_spacy_model_xyz")


def test_the_environment_is_not_read(monkeypatch):
    """The SKETCHBOT_SPACY_MODEL setting reaches the stage as a parameter, through the pipeline, not from here."""
    monkeypatch.setenv("SKETCHBOT_SPACY_MODEL", "no_such_spacy_model_xyz")
    assert "parser" in nlp_module._load.__wrapped__(DEFAULT_MODEL).pipe_names  # a fresh load, not the cached one


def test_spacy_loads_without_pulling_in_torch_and_torch_still_imports_after():
    """thinc would import torch (400 MB, 3 s) at spaCy's import; the language stage keeps it out."""
    import subprocess
    import sys

    code = (
        "import sys, app.api\n"
        "from app.language import parse_description\n"
        "parse_description('a dog on a sofa')\n"
        "assert 'torch' not in sys.modules, 'torch was imported'\n"
        "import torch\n"
        "print(torch.zeros(2).sum().item())\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "0.0"
