"""The embedded library: curated content, FTS5 label resolution, rendering, hostile input."""

from __future__ import annotations

import json
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest

from app.language.model import CONTEXTS
from app.scene import EmbeddedLibrary, FetchError
from app.scene.library import DEFAULT_ROOT
from app.scene.render import check_svg, decode_raster

ROOT = Path(__file__).resolve().parents[2]


def test_synonyms_find_the_same_asset(library: EmbeddedLibrary) -> None:
    firsts = {q: library.search(q)[0].key for q in ("couch", "sofa", "settee", "sofas", "Couches")}
    assert len(set(firsts.values())) == 1, firsts
    assert library.search("puppy")[0].label == "dog"
    assert library.search("puppies")[0].label == "dog"
    assert library.resolve("aeroplane") == "airplane"
    assert library.resolve("motorbike") == "motorcycle"
    assert library.resolve("dining table") == "table"
    assert library.resolve("tv monitor") == "tv"


def test_resolution_never_drifts_to_another_object(library: EmbeddedLibrary) -> None:
    assert library.resolve("hot dog") == "hot dog"  # not a dog
    assert library.resolve("dog") == "dog"
    assert library.resolve("teddy bear") == "teddy bear"
    assert library.resolve("polar bear") == "bear"  # head noun: a polar bear is a bear
    assert library.resolve("unicorn") is None
    assert library.search("unicorn") == []
    assert not library.has_label("dragon")
    assert library.resolve("") is None


def test_a_word_resolves_to_the_name_it_heads_and_only_to_one() -> None:
    """The full-text stage takes a word to a longer name only where the word is that name's head and no other
    label's name it heads is as short: a word that modifies a name names something else, and a head several
    labels share as closely names none of them (it is reported missing, never drawn as the first board found)."""
    library = EmbeddedLibrary()
    assert library.resolve("hydrant") == "fire hydrant"  # the head of the only name it is in
    assert library.resolve("hydrants") == "fire hydrant"
    assert library.resolve("meter") == "parking meter"
    assert library.resolve("benching") == "bench"  # a one-word name that stems like it
    assert library.resolve("cone") == "traffic cone"  # the shortest name it heads, not "ice cream cone"
    for word in ("board", "boards", "cop", "ice", "tennis", "police"):
        assert library.resolve(word) is None, word  # surf/snow/cutting board; cop car; ice cream; tennis racket
    assert library.resolve("white board") is None  # "white" is in no board's name
    assert library.resolve("surf board") == "surfboard"  # an exact name still resolves
    assert library.resolve("skateboards") == "skateboard"


def test_search_candidates_carry_provenance(library: EmbeddedLibrary) -> None:
    cands = library.search("dog")
    assert len(cands) >= 2
    assert [c.rank for c in cands] == sorted(c.rank for c in cands)
    for c in cands:
        assert c.curated and c.label == "dog"
        assert c.provenance.licence in {"CC BY-SA 4.0", "CC BY-NC 4.0", "MIT"}
        assert c.provenance.attribution


VOC = ["airplane", "bicycle", "bird", "boat", "bottle", "bus", "car", "cat", "chair", "cow", "dining table", "dog",
       "horse", "motorbike", "person", "potted plant", "sheep", "sofa", "train", "tv monitor"]


@pytest.mark.parametrize("label", VOC)
def test_every_pascal_voc_class_is_in_the_library(library: EmbeddedLibrary, label: str) -> None:
    assert library.has_label(label)


def test_contexts_have_backgrounds(library: EmbeddedLibrary) -> None:
    for ctx in CONTEXTS:
        bg = library.background(ctx, 1188, 840)
        assert bg is not None, ctx
        prov, cut = bg
        ink = cut.line > 128
        assert 0.001 < ink.mean() < 0.08, (ctx, ink.mean())  # sparse line art
    assert library.background("moon base", 100, 100) is None


def test_every_asset_renders_non_empty(library: EmbeddedLibrary) -> None:
    for aid, asset in library.assets.items():
        w = max(8, int(round(64 * min(1.0, asset.aspect))))
        h = max(8, int(round(64 / max(1.0, asset.aspect))))
        cut = library.cutout(aid, w, h)
        assert cut.shape == (h, w)
        assert (cut.colour[:, :, 3] > 128).mean() > 0.02, aid
        assert (cut.line > 128).mean() > 0.01, aid
        # the content box is tight: something is drawn near each edge
        sil = cut.silhouette()
        assert sil[:, : max(2, w // 8)].any() and sil[:, -max(2, w // 8):].any(), aid


def test_index_files_and_attribution() -> None:
    index = json.loads((DEFAULT_ROOT / "library.json").read_text(encoding="utf-8"))
    for a in index["assets"]:
        for f in a["files"].values():
            assert (DEFAULT_ROOT / f).is_file(), f
        assert a["licence"] and a["attribution"] and a["labels"]
    attribution = (DEFAULT_ROOT / "ATTRIBUTION.md").read_text(encoding="utf-8")
    assert "CC BY-SA 4.0" in attribution and "CC BY-NC 4.0" in attribution
    total = sum(p.stat().st_size for p in DEFAULT_ROOT.rglob("*") if p.is_file())
    assert total < 10_000_000


def test_importer_claims_match_the_library(library: EmbeddedLibrary) -> None:
    import importlib.util

    spec = importlib.util.spec_from_file_location("import_library", ROOT / "scripts" / "import_library.py")
    mod = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]
    spec.loader.exec_module(mod)  # type: ignore[union-attr]
    for label, (synonyms, _tags, candidates) in mod.CURATION.items():
        assert library.resolve(label) == label
        assert len(library.search(label, limit=50)) == len(candidates), label
        for s in synonyms:
            assert library.has_label(s), (label, s)


def test_hostile_svg_is_refused() -> None:
    xxe = b'<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY x SYSTEM "file:///etc/passwd">]><svg>&x;</svg>'
    with pytest.raises(FetchError, match="external"):
        check_svg(xxe)
    with pytest.raises(FetchError, match="external"):
        check_svg(b'<svg viewBox="0 0 1 1"><image href="http://10.0.0.1/x.png"/></svg>')
    check_svg(b'<svg viewBox="0 0 1 1"><use href="#a"/></svg>')  # local references are fine


def _png_header(width: int, height: int) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b"")


def test_decompression_bomb_is_refused() -> None:
    with pytest.raises(FetchError, match="decompression bomb"):
        decode_raster(_png_header(50_000, 50_000))
    with pytest.raises(FetchError, match="decoded"):
        decode_raster(b"not an image")
    img = np.zeros((3, 5, 4), np.uint8)
    from io import BytesIO

    from PIL import Image

    buf = BytesIO()
    Image.fromarray(img).save(buf, format="PNG")
    assert decode_raster(buf.getvalue()).shape == (3, 5, 4)
