"""Scene stage: image retrieval, verification, segmentation and supervisor-driven composition (chapter 4.4.3).

Entry points: :class:`EmbeddedLibrary` (the bundled, offline :class:`ImageSource`) and :class:`SceneGenerator`
(``generate`` a scene from a layout under S1 / S2; ``apply_edit`` through the tuning supervisor);
:func:`image_sources` (web / folder / library sources from the settings). Modules: ``sources`` (the
ImageSource protocol, FolderSource), ``library`` (FTS5 label index), ``render`` (resvg / Pillow cut-outs),
``compose`` (z-order occlusion), ``verified`` (verified library, detector / segmenter protocols),
``segment`` (DeepLabV3 / GrabCut), ``web`` (Openverse, Wikimedia Commons, SSRF-guarded fetcher),
``generator`` (the supervisor-driven executor), ``editing`` (the edits under the tuning supervisor),
``supervision`` (one call's trace and counters), ``boxes`` (pixel box arithmetic).
"""

from __future__ import annotations

from app.scene.compose import Placement, compose, fit_box
from app.scene.generator import SceneGenerator, image_sources
from app.scene.library import Asset, EmbeddedLibrary
from app.scene.model import ObjectInstance, Provenance, Scene
from app.scene.render import Cutout, rasterise
from app.scene.sources import Candidate, Fetched, FetchError, FolderSource, ImageSource
from app.scene.supervision import GenerationStats, SupervisionError
from app.scene.verified import (
    Detection,
    Detector,
    FingerprintDetector,
    MemoryVerifiedLibrary,
    Segmenter,
    SqliteVerifiedLibrary,
    VerifiedImage,
    VerifiedLibrary,
)

__all__ = [
    "Asset", "Candidate", "Cutout", "Detection", "Detector", "EmbeddedLibrary", "FetchError", "Fetched",
    "FingerprintDetector", "FolderSource", "GenerationStats", "ImageSource", "MemoryVerifiedLibrary", "ObjectInstance",
    "Placement", "Provenance", "Scene", "SceneGenerator", "Segmenter", "SqliteVerifiedLibrary", "SupervisionError",
    "VerifiedImage", "VerifiedLibrary", "compose", "fit_box", "rasterise", "image_sources",
]
