"""Second pictures for vehicles, buildings and fixtures that had one (issue 12: "a second and third picture for every
label that has one", so that "replace the X" has something to switch to): drawn for sketchbot, each another kind or
view of the thing (a box ambulance, a wooden wagon, a schoolhouse, a trolley barbecue)."""

from __future__ import annotations

import pytest

from app.pipeline import Pipeline
from app.scene import EmbeddedLibrary
from app.scene.generator import RESTING_SINK
from tests.scene.drawn_checks import surface_under
from tests.scene.picture_checks import assert_closed_line_art, picture_keys, pictures_after_replacing

#: label -> its second picture.
SECONDS = {
    "ambulance": "sketchbot-box-ambulance", "carriage": "sketchbot-open-carriage",
    "fire engine": "sketchbot-ladder-fire-engine", "lawn mower": "sketchbot-ride-on-mower",
    "pram": "sketchbot-folding-pushchair", "tractor": "sketchbot-loader-tractor", "wagon": "sketchbot-wooden-wagon",
    "hospital": "sketchbot-hospital-with-wings", "hotel": "sketchbot-hotel-tower", "school": "sketchbot-schoolhouse",
    "silo": "sketchbot-grain-bin", "tunnel": "sketchbot-mountain-tunnel", "dock": "sketchbot-stone-quay",
    "fountain": "sketchbot-tiered-fountain", "bus stop": "sketchbot-bus-shelter",
    "fireplace": "sketchbot-stone-fireplace", "grill": "sketchbot-trolley-barbecue",
    "counter": "sketchbot-counter-with-oven", "urinal": "sketchbot-floor-urinal",
}
#: The labels of vehicles seen in profile: every picture of them records the side its front is on.
PROFILE = ("ambulance", "carriage", "fire engine", "lawn mower", "pram", "tractor", "wagon")
#: Frames of thin tubes and boards (as a bicycle's or a park bench's, test_library_gaps.THIN): the pen's lines are
#: much of their area, so they are filled to 1.5 x their ink, not 2 x.
THIN = {"sketchbot-folding-pushchair", "sketchbot-trolley-barbecue"}
#: Vehicles a person rides inside: their pictures record the panes the occupant is seen through.
WINDOWED = ("ambulance", "fire engine", "tractor")


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_the_label_has_two_pictures_the_new_one_second(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert len(keys) >= 2 and len(set(keys)) == len(keys), keys
    assert keys[1] == SECONDS[label]  # after the one it had, which stays the default
    assert library.assets[SECONDS[label]].labels == (label,)


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_a_second_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    assert_closed_line_art(library, SECONDS[label], fill_to_ink=1.5 if SECONDS[label] in THIN else 2.0)


@pytest.mark.parametrize("label", PROFILE)
def test_every_picture_of_a_vehicle_in_profile_records_its_facing(library: EmbeddedLibrary, label: str) -> None:
    facings = [library.assets[c.key].facing for c in library.search(label, limit=50)]
    assert None not in facings, facings
    # the new ones are drawn front on the left, as OpenMoji's vehicles are
    assert library.assets[SECONDS[label]].facing == "left"


def test_the_first_wagon_and_push_mower_face_the_way_they_are_pulled_or_pushed(library: EmbeddedLibrary) -> None:
    assert library.assets["sketchbot-wagon"].facing == "right"  # its pull handle is on the right
    assert library.assets["openmoji-E343"].facing == "right"  # pushed from its handle on the left


@pytest.mark.parametrize("label", WINDOWED)
def test_a_second_vehicle_one_rides_inside_has_its_window(library: EmbeddedLibrary, label: str) -> None:
    asset = library.assets[SECONDS[label]]
    assert asset.windows is not None and len(asset.windows) == 1
    (x, y, w, h), (bx, by, bw, bh) = asset.windows[0], asset.box
    assert w >= 5 and h >= 4.5  # a pane a head and shoulders show through
    assert bx < x and x + w < bx + bw and by < y and y + h < by + 0.7 * bh  # in the cab, above the wheels


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_replace_walks_through_every_picture(library: EmbeddedLibrary, label: str) -> None:
    # whichever picture the seed drew first (a label with a third picture may start on it), replacing walks through
    # all of them, the second among them, each once
    keys = picture_keys(library, label)
    seen = pictures_after_replacing(library, label, len(keys) - 1)
    assert sorted(seen) == sorted(keys) and SECONDS[label] in seen, seen


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(("text", "thing", "support"), [("A vase stands on a kitchen counter.", "vase_1", "counter"),
                                                     ("A hamburger sits on the grill.", "hamburger_1", "grill")])
@pytest.mark.parametrize("seed", range(2))
def test_a_thing_on_a_new_support_rests_on_its_top(pipeline: Pipeline, text: str, thing: str, support: str,
                                                   seed: int) -> None:
    # the kitchen counter with an oven is flat along its worktop, the barbecue along its grate (no lid over it): what
    # is put on them stands on that line, not in the air above it nor sunk into the oven or the coals
    state = pipeline.create(text, seed=seed)
    sid = f"{support}_1"
    if state.scene.instance(sid).asset.asset_id != SECONDS[support]:
        state = pipeline.edit(state, f"replace the {support}")
    scene = state.scene
    assert scene.instance(sid).asset.asset_id == SECONDS[support]
    x, y, w, h = scene.instance(thing).box_px
    sunk = (y + h) - surface_under(pipeline, scene, thing, sid)
    assert abs(sunk - RESTING_SINK * h) <= max(2, int(0.02 * h)), sunk  # as far in as a thing on a support sinks
