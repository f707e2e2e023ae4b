"""Where "X with Y" puts Y when no relation word says it (on a support, in a container, held by an animal or a
person), side relations shared by a thing and the small flat thing it rests on, and the place a picture is seen
from (not drawn). Sentences of our own."""

from __future__ import annotations

import pytest

from app.language import parse_description
from app.language.lexicon import NotDrawnKind


def relations(text: str) -> set[tuple[str, str, tuple[str, ...]]]:
    return {(f.agent, f.relation.value, f.themes) for f in parse_description(text).frames}


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A desk with a lamp.", {("lamp_1", "on", ("desk_1",))}),
        ("A sofa with three cushions.", {(f"cushion_{k}", "on", ("sofa_1",)) for k in (1, 2, 3)}),
        ("A basket with two kittens.", {("cat_1", "in", ("basket_1",)), ("cat_2", "in", ("basket_1",))}),
        ("A girl with a balloon.", {("balloon_1", "above", ("girl_1",))}),
        ("A boy with a suitcase waits at the gate.", {("suitcase_1", "next_to", ("boy_1",))}),
        # the noun "with" hangs on keeps nothing: the one the sentence is about has it
        ("A puppy sleeping beside a door with a bone.", {("bone_1", "next_to", ("dog_1",))}),
    ],
)
def test_a_thing_with_another_is_where_the_owner_keeps_it(text, want):
    assert want <= relations(text)


def test_what_a_relation_word_places_is_not_placed_twice():
    got = relations("A shelf with a vase on it.")
    assert [r for r in got if r[0] == "vase_1"] == [("vase_1", "on", ("shelf_1",))]


@pytest.mark.parametrize(
    ("text", "thing"),
    [
        ("A man with sunglasses.", "sunglasses_1"),  # worn
        ("A truck with a ladder.", "ladder_1"),  # a truck is no support or container of ours: no guess
    ],
)
def test_with_makes_no_claim_it_cannot_back(text, thing):
    assert not any(thing in (a, *th) for a, _, th in relations(text))


def test_two_companions_stay_companions():
    got = relations("A woman with a dog.")
    assert ("dog_1", "next_to", ("woman_1",)) in got
    assert not any(r in ("on", "in", "above") for _, r, _ in got)


def test_a_small_flat_support_stands_beside_what_its_load_stands_beside():
    got = relations("A spoon lying on a napkin beside a mug.")
    assert {("spoon_1", "on", ("napkin_1",)), ("spoon_1", "next_to", ("cup_1",)),
            ("napkin_1", "next_to", ("cup_1",))} <= got


def test_a_large_support_does_not():
    got = relations("A cat lying on a sofa beside a lamp.")
    assert ("cat_1", "next_to", ("lamp_1",)) in got
    assert ("sofa_1", "next_to", ("lamp_1",)) not in got


@pytest.mark.parametrize(
    ("text", "kept", "vantage"),
    [
        ("A view of three horses from the fence.", "horse", "fence"),
        ("A photo of a lighthouse taken from a ferry.", "lighthouse", "ferry"),
        ("A cat seen from a balcony.", "cat", "balcony"),
    ],
)
def test_where_the_picture_is_seen_from_is_not_drawn(text, kept, vantage):
    desc = parse_description(text)
    labels = {e.label for e in desc.entities}
    assert kept in labels and vantage not in labels
    assert any(n.word == vantage and n.why == NotDrawnKind.VANTAGE for n in desc.not_drawn)


@pytest.mark.parametrize(
    ("text", "thing"),
    [("A cat jumps from a chair.", "chair"), ("A boy looking from a window.", "window")],
)
def test_what_one_in_the_picture_comes_or_looks_from_is_drawn(text, thing):
    assert thing in {e.label for e in parse_description(text).entities}


def test_a_lighthouse_is_no_house():
    assert {e.label for e in parse_description("A lighthouse on a rock.").entities} >= {"lighthouse"}


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A bike rack holds two bicycles.", {("bicycle_1", "on", ("rack_1",)), ("bicycle_2", "on", ("rack_1",))}),
        ("A stand with a guitar.", {("guitar_1", "on", ("stand_1",))}),
    ],
)
def test_a_support_holds_things_on_it(text, want):
    assert want <= relations(text)


def test_every_companion_joined_by_and_is_beside_its_owner():
    got = relations("A shepherd with a dog and a lamb on a hill.")
    assert {("dog_1", "next_to", ("person_1",)), ("sheep_1", "next_to", ("person_1",))} <= got


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("The dog is on the bed. A cat hides under it.", ("cat_1", "under", ("bed_1",))),
        ("A boy sits on a bench and a ball lies under it.", ("ball_1", "under", ("bench_1",))),
        ("There is a horse. A foal stands under it.", ("horse_2", "under", ("horse_1",))),  # no thing offered
    ],
)
def test_what_a_pronoun_is_under_or_in_is_a_thing_when_one_is_offered(text, want):
    assert want in relations(text)


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # the support right before "with" has it, though the parse may hang "with" on the verb
        ("A cat sleeping on a sofa with two cushions.", {("cushion_1", "on", ("sofa_1",))}),
        ("A man sitting at a desk with a laptop.", {("laptop_1", "on", ("desk_1",))}),
        # a covering verb puts the thing on the owner, whatever the owner is
        ("Crates covered with blankets.", {("blanket_1", "on", ("crate_1",))}),
    ],
)
def test_with_after_a_support_and_with_a_covering_verb(text, want):
    assert want <= relations(text)


@pytest.mark.parametrize(
    ("text", "thing"),
    [
        ("Two girls sitting on a bench with a ship in the background.", "ship_1"),  # somewhere of its own
        ("A skier on a slope with a snowman to the right.", "snowman_1"),
        ("Three beds in a room with long curtains.", "curtain_1"),  # the room's, not a bed's
        ("A fox in a snowy area with pine trees.", "tree_1"),
        ("A man standing at a counter with two women.", "woman_1"),  # people are no load of a counter
    ],
)
def test_with_gives_no_place_where_the_text_gives_another(text, thing):
    assert not any(a == thing and r in ("on", "in", "above") for a, r, _ in relations(text))


def test_a_seat_with_an_animal_has_it_on_it():
    assert ("cat_1", "on", ("sofa_1",)) in relations("A sofa with a sleeping cat.")


@pytest.mark.parametrize(
    ("text", "want", "not_said"),
    [
        ("A strawberry in a wine glass on a keyboard.", ("wine_glass_1", "on", ("keyboard_1",)),
         ("strawberry_1", "on", ("keyboard_1",))),
        ("A frog in a kettle on a stove.", ("kettle_1", "on", ("oven_1",)), ("frog_1", "on", ("oven_1",))),
    ],
)
def test_a_small_container_stands_where_the_text_says_and_its_load_is_in_it(text, want, not_said):
    got = relations(text)
    assert want in got and not_said not in got


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a material noun between the relation and its object is passed over
        ("A dog sleeping on top of a red velvet sofa.", ("dog_1", "on", ("sofa_1",))),
        # a thing that cannot keep anything, with the parse hanging "with" on it: the support before "with" has it
        ("A bicycle on a picnic table with a bowl of cherries.", ("bowl_1", "on", ("table_1",))),
        # an inverse phrase right after a noun says what that noun holds
        ("A boy in a bathtub full of apples.", ("apple_1", "in", ("bathtub_1",))),
        # driving a vehicle is being in it
        ("A monkey driving a truck.", ("monkey_1", "in", ("truck_1",))),
        # a verb joined by "and" has the subject of the first one
        ("A zebra wearing a hat and holding a spoon.", ("spoon_1", "next_to", ("zebra_1",))),
    ],
)
def test_unusual_scenes_keep_their_stated_relations(text, want):
    assert want in relations(text)


def test_the_bathtub_not_the_boy_is_full():
    assert not any(th == ("boy_1",) for _, r, th in relations("A boy in a bathtub full of apples.") if r == "in")


@pytest.mark.parametrize(
    ("text", "want"),
    [("A pan of stir-fried carrots.", ["carrot", "carrot", "pan"]),
     ("A jar of sun dried tomatoes.", ["jar", "tomato", "tomato"])],
)
def test_a_word_of_an_adjective_is_no_thing(text, want):
    assert sorted(e.label for e in parse_description(text).entities) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A lion sitting in an armchair.", ("lion_1", "on", ("chair_1",))),  # sits on the seat
        ("Two puppies asleep in bed.", ("dog_1", "on", ("bed_1",))),
        ("A raccoon reading a newspaper.", ("raccoon_1", "next_to", ("newspaper_1",))),  # what one uses is at hand
        ("A goat lying on a bench eating an apple.", ("goat_1", "next_to", ("apple_1",))),
        ("A pony pulling a wagon.", ("horse_1", "next_to", ("wagon_1",))),
    ],
)
def test_seats_one_is_in_and_things_one_uses(text, want):
    assert want in relations(text)


def test_in_a_bathtub_stays_in():
    assert ("girl_1", "in", ("bathtub_1",)) in relations("A girl in a bathtub.")


@pytest.mark.parametrize("text", ["An arrow sign points in the direction of a bench.",
                                  "A truck on the way to a farm with a cow."])
def test_a_direction_is_no_place(text):
    got = relations(text)
    assert not any(r in ("in", "on") and th in (("bench_1",), ("farm_1",)) for _, r, th in got)
    assert not any(a in ("sign_1", "truck_1") and r in ("in", "on") for a, r, _ in got)


def test_a_container_of_contents_joined_to_another_thing_is_what_stands_on_the_support():
    got = relations("Three bowls of rice and a mug on a tray.")
    assert {("bowl_1", "on", ("tray_1",)), ("cup_1", "on", ("tray_1",))} <= got
    got = relations("Two baskets of pears and a jug on a bench.")
    assert ("basket_1", "on", ("bench_1",)) in got
    assert not any(a.startswith("pear") and th == ("bench_1",) for a, _, th in got)


def test_one_thing_used_is_at_hand_not_every_one():
    got = relations("A boy eating four cookies.")
    # the one eaten is held (app.language.in_hand): it is next to the boy, the others are not
    held = [a for a, r, th in got if th == ("boy_1",) and r == "next_to"]
    assert len(held) == 1 and held[0].startswith("cookie_"), got


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("A cake with three candles on a tray.", {("cake_1", "on", ("tray_1",)), ("candle_1", "on", ("cake_1",))}),
        ("A bowl with a spoon next to a kettle.", {("bowl_1", "next_to", ("kettle_1",)),
                                                   ("spoon_1", "in", ("bowl_1",))}),
    ],
)
def test_a_relation_after_what_comes_with_a_thing_is_said_of_the_thing(text, want):
    got = relations(text)
    assert want <= got
    assert not any(a in ("candle_1", "spoon_1") and th in (("tray_1",),) for a, _, th in got)


def test_the_owners_own_part_keeps_the_thing_with_it():
    assert ("ball_1", "in", ("dog_1",)) in relations("A puppy with a ball in its mouth.")


def held(text: str) -> set[tuple[str, str, tuple[str, ...], str | None]]:
    return {(f.agent, f.relation.value, f.themes, f.verb) for f in parse_description(text).frames}


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a person "with" a thing used in the hand holds it, as "holding" reads (app.language.in_hand.WITH_HELD)
        ("A girl on a tennis court with a racket.", ("tennis_racket_1", "next_to", ("girl_1",), "holding")),
        ("A batter with a baseball bat on the field.", ("baseball_bat_1", "next_to", ("person_1",), "holding")),
        ("An old man with a cell phone sits on a bench.", ("cell_phone_1", "next_to", ("man_1",), "holding")),
        ("A woman with a glass of wine.", ("wine_glass_1", "next_to", ("woman_1",), "holding")),
        ("A boy with a toothbrush in the bathroom.", ("toothbrush_1", "next_to", ("boy_1",), "holding")),
        # held up: the holding frame "holding an umbrella" gives, its handle at the hand
        ("A man with an umbrella crosses the street.", ("umbrella_1", "above", ("man_1",), "holding")),
        # an animal "with" what it carries in its mouth holds it, as "a dog holding a frisbee" reads
        ("A puppy with a frisbee on the lawn.", ("frisbee_1", "next_to", ("dog_1",), "holding")),
    ],
)
def test_a_thing_used_in_the_hand_is_held(text, want):
    assert want in held(text)


def test_each_of_two_holders_holds_its_own():
    got = held("Two kids with baseball bats.")
    assert {("baseball_bat_1", "next_to", ("child_1",), "holding"),
            ("baseball_bat_2", "next_to", ("child_2",), "holding")} <= got, got


@pytest.mark.parametrize(
    ("text", "thing", "holder", "rel"),
    [
        # what stands or rolls beside its owner stays beside, unheld
        ("A boy with a suitcase waits at the gate.", "suitcase_1", "boy_1", "next_to"),
        ("A man with a bicycle on a bridge.", "bicycle_1", "man_1", "next_to"),
        ("A man with a skateboard in the street.", "skateboard_1", "man_1", "next_to"),
        # a kite flies on its string, far above
        ("A girl with a kite on the beach.", "kite_1", "girl_1", "above"),
        # in the air, in no one's hand
        ("Two men in a park with a flying frisbee.", "frisbee_1", "man_1", "next_to"),
        # a dog's ball is at its paws as often as in its mouth
        ("A dog with a ball.", "ball_1", "dog_1", "next_to"),
    ],
)
def test_what_is_not_carried_in_the_hand_stays_beside(text, thing, holder, rel):
    got = held(text)
    assert (thing, rel, (holder,), None) in got, got


def test_an_animal_with_a_companion_is_no_holder():
    got = held("A woman with a dog.")
    assert ("dog_1", "next_to", ("woman_1",), None) in got
