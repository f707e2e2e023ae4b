"""The one function that loads the spaCy pipeline."""

from __future__ import annotations

import pytest

from app.errors import SketchbotError
from app.language import load_nlp
from app.language.nlp import MODEL_ENV


def test_loaded_once_per_process():
    assert load_nlp() is load_nlp()
    assert {"tagger", "parser", "lemmatizer"} <= set(load_nlp().pipe_names)


def test_model_name_from_environment(monkeypatch):
    monkeypatch.setenv(MODEL_ENV, "no_such_spacy_model_xyz")
    with pytest.raises(SketchbotError, match="no_such_spacy_model_xyz"):
        load_nlp.__wrapped__()
