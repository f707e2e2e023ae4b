"""The checks every new library picture passes (issue 12: a second and a third picture for every label, so that
"replace the X" has one to switch to): where it stands among the label's pictures, closed line art over a solid
silhouette (the pen draws the outline of every coloured part, and the picture hides what is behind it), and
"replace the X" reaching it. The tests of each group of new pictures call these with their own tables."""

from __future__ import annotations

from app.language.model import EditCommand, EditKind
from app.scene import EmbeddedLibrary, SceneGenerator
from tests.scene.scene_inputs import make_scene_input
from tests.scene.test_library_gaps import _cutout, _outlined_fraction

#: How much larger than its ink a picture's filled silhouette is (a thing drawn as thin bars, a frame or a net,
#: has the 2-unit pen's lines as much of its area: see test_library_gaps.THIN).
FILLED = 2.0
THIN_FILLED = 1.5


def picture_keys(library: EmbeddedLibrary, label: str) -> list[str]:
    """The asset ids of the label's pictures, in the order "replace" walks them (the default first)."""
    return [c.key for c in library.search(label, limit=50)]


def assert_closed_line_art(library: EmbeddedLibrary, key: str, *, fill_to_ink: float = FILLED,
                           outlined: float = 0.97) -> None:
    cut = _cutout(library, key)
    sil, ink = cut.colour[:, :, 3] > 128, cut.line > 128
    assert (ink & ~sil).sum() < 0.02 * ink.sum()  # the lines lie on the picture, not beside it
    assert sil.sum() > fill_to_ink * ink.sum()  # filled: it hides what is behind
    assert _outlined_fraction(cut) > outlined  # every coloured part is outlined (the pen draws it)


def pictures_after_replacing(library: EmbeddedLibrary, label: str, times: int,
                             generator: SceneGenerator | None = None) -> list[str]:
    """The asset ids a lone object of ``label`` is drawn with, then after each of ``times`` "replace the X"."""
    generator = generator or SceneGenerator([library], library=library)
    oid = f"{label.replace(' ', '_')}_1"
    layout, desc = make_scene_input([(oid, label, (0.3, 0.3, 0.4, 0.4), 0)])
    scene = generator.generate(layout, desc, seed=0)
    seen = [scene.instance(oid).asset.asset_id]
    edit = EditCommand(EditKind.CHANGE_IMG, f"replace the {label}", label)
    for _ in range(times):
        scene, _ = generator.apply_edit(scene, layout, desc, edit, seed=0)
        seen.append(scene.instance(oid).asset.asset_id)
    return seen
