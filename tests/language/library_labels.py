"""The labels the embedded library has pictures of, as the pipeline passes them to the language stage (which reads
no library itself): for the tests that parse with the real library's vocabulary."""

from __future__ import annotations

from app.scene import EmbeddedLibrary

PICTURED: frozenset[str] = frozenset(EmbeddedLibrary.default().label_names())
