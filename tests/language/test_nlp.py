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
