"""Role words that imply a thing the person uses: "a cyclist" is a person riding a bicycle, "a surfer" a person on
a surfboard, "a guitarist" a person holding a guitar. The lexicon reads the role word as a person (the library
draws people, not roles); this pass draws the implied thing with the contact relation it has to the person, when
the text does not name such a thing already ("a cyclist rides a bike", "a surfer holding her board") and does not
already put the person on something ("a biker on a horse").

The lexicon is small on purpose: only roles whose instrument a viewer would expect in the picture.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from app.language import lexicon as lx
from app.language.frames import _subject_of as subject_of
from app.language.frames import _wearer_instead as wearer_instead
from app.language.mentions import NOUN_POS, Mention, mention_at
from app.language.model import Entity, Relation, RelationFrame
from app.language.nlp import Doc, Span
from app.language.reference import Discourse

#: role word -> (instrument label, relation of the person to it, verb of the frame). The verb says the contact:
#: "riding" puts the rider astride what it rides, "holding" the held thing at the hand (app.layout).
ROLE_INSTRUMENTS: dict[str, tuple[tuple[str, Relation, str], ...]] = {
    **dict.fromkeys(("cyclist", "bicyclist", "biker", "rider"), (("bicycle", Relation.ON, "riding"),)),
    "motorcyclist": (("motorcycle", Relation.ON, "riding"),),
    "jockey": (("horse", Relation.ON, "riding"),),
    "skier": (("skis", Relation.ON, "standing"),),
    "snowboarder": (("snowboard", Relation.ON, "standing"),),
    # a surfer on the beach carries the board (the library's surfboard stands upright, as one is carried)
    "surfer": (("surfboard", Relation.NEXT_TO, "holding"),),
    "skateboarder": (("skateboard", Relation.ON, "standing"),),
    **dict.fromkeys(("kiteboarder", "kitesurfer"), (("kite", Relation.ABOVE, "holding"),)),
    "guitarist": (("guitar", Relation.NEXT_TO, "holding"),),
    "photographer": (("camera", Relation.NEXT_TO, "holding"),),
}
#: Relations that put a person on or in a thing: on a ridden thing or in a vehicle ("a biker on a horse"), the
#: role's instrument is not added (the person already rides); on a hill or a beach it still is.
_CARRIED = frozenset({Relation.ON, Relation.IN})
#: What a person rides, stands on to move or sits in to travel: carried by one, it needs no instrument of its role.
RIDDEN: frozenset[str] = frozenset({i[0] for v in ROLE_INSTRUMENTS.values() for i in v if i[1] == Relation.ON}) | {
    "elephant", "camel", "donkey", "zebra", "scooter", "boat", "car", "bus", "train", "truck", "tractor",
    "airplane", "wagon", "carriage", "sled", "surfboard"}


def _ridden(label: str | None) -> bool:
    """Does a person on or in a thing of ``label`` ride it? A thing of :data:`RIDDEN`, or any animal: in a
    description of the unexpected "a rider gallops on his bear" rides the bear, no bicycle."""
    return label in RIDDEN or (label is not None and label in lx.ANIMATE_LABELS and label not in lx.PERSON_LABELS)


#: Words the text may name an instrument by, given its role ("a surfer holding her board": the surfboard).
SAID_AS: dict[str, frozenset[str]] = {
    "surfboard": frozenset({"board"}), "skateboard": frozenset({"board", "deck"}),
    "snowboard": frozenset({"board"}), "skis": frozenset({"ski"}), "bicycle": frozenset({"bike", "cycle"}),
    "motorcycle": frozenset({"bike", "motorbike"}),
}  # fmt: skip


#: Activities that imply the same thing as a role does: "a man skiing down a slope" is a skier.
ACTIVITY_ROLES: dict[str, str] = {
    "skiing": "skier", "snowboarding": "snowboarder", "skateboarding": "skateboarder", "surfing": "surfer",
    "kitesurfing": "kitesurfer", "kiteboarding": "kiteboarder", "biking": "cyclist", "cycling": "cyclist",
    "bicycling": "cyclist",
}  # fmt: skip


def activity_roles(doc: Doc, sentences: Sequence[Span], mentions: Sequence[Sequence[Mention]]) -> dict[str, str]:
    """Entity id -> the role an activity the text gives it implies: "a person skiing across the snow", "a boy who
    is skateboarding", "two men surf" (not "body surfing", which needs no board, nor a sign "prohibiting skating")."""
    out: dict[str, str] = {}
    for sent, ms in zip(sentences, mentions, strict=True):
        for tok in doc[sent.start : sent.end]:
            role = ACTIVITY_ROLES.get(tok.lower_)
            if role is None or tok.dep_ == "compound" or any(c.lower_ == "body" for c in tok.children) or (
                tok.i > sent.start and doc[tok.i - 1].lower_ == "body"
            ):
                continue
            verb, who = tok, None
            for _ in range(3):  # "a man smiles ... while skiing": up through the verbs it says more of
                who, _found = subject_of(verb, ms)
                if who is None and verb.pos_ in NOUN_POS and verb.i > sent.start:
                    # "a keyboard skiing and a carrot snowboarding": the -ing form tagged a noun, the one doing it
                    # its compound right before it
                    before = doc[verb.i - 1]
                    found = mention_at(ms, before.i) if before.dep_ == "compound" and before.head.i == verb.i else None
                    who = found if found is not None and found.kind == "object" else None
                if who is None and verb.dep_ in ("acl", "relcl"):
                    who = mention_at(ms, verb.head.i)
                    noun = verb.head
                    # "a man in a red suit skiing": the -ing form hangs from the worn thing, which is no mention;
                    # the one in it skis
                    while who is None and noun.dep_ == "pobj" and noun.head.dep_ == "prep" and (
                        noun.head.head.i != noun.head.i
                    ):
                        noun = noun.head.head
                        who = mention_at(ms, noun.i)
                if who is not None or verb.dep_ not in ("advcl", "conj", "xcomp") or verb.head.i == verb.i:
                    break
                verb = verb.head
            if who is None or who.kind not in ("object", "pronoun"):
                continue
            who = wearer_instead(doc, verb, who, ms, set()) or who  # "a dog with a hat skateboarding": the dog
            for e in who.entity_ids:
                out.setdefault(e, role)
    return out


def role_word(entity: Entity) -> str | None:
    """The role word an entity was named by ("two cyclists" -> "cyclist"), if it is one of :data:`ROLE_INSTRUMENTS`."""
    words = entity.text.lower().split()
    if not words:
        return None
    head = words[-1]
    for w in (head, lx.PLURALS.get(head, ""), head.removesuffix("s")):
        if w in ROLE_INSTRUMENTS:
            return w
    return None


#: Role words whose modifier names what the person rides: "two horse riders", "a motorcycle rider", "elephant riders"
#: are people on a horse, a motorcycle, an elephant (a bare "rider" keeps the bicycle of :data:`ROLE_INSTRUMENTS`).
RIDER_WORDS: frozenset[str] = frozenset({"rider"})


def ridden_by_name(entity: Entity, drawable: frozenset[str] | None = None) -> str | None:
    """The label of what a rider's modifier names ("two horse riders" -> "horse", "Several smiling truck riders"
    -> "truck", "horseback riders" -> "horse"), when the entity is named by a word of :data:`RIDER_WORDS` and the
    word before it names an object the library draws (``drawable``: None, any the lexicon knows); None otherwise."""
    words = entity.text.lower().split()
    if len(words) < 2 or role_word(entity) not in RIDER_WORDS:
        return None
    modifier = words[-2]
    label = lx.canonical_label(lx.PLURALS.get(modifier, modifier))
    known = label in lx.KNOWN_LABELS or modifier in lx.SYNONYMS or (drawable is not None and label in drawable)
    if not known or label in lx.PERSON_LABELS or (drawable is not None and label not in drawable):
        return None
    return label


def implied_instruments(state: Discourse, frames: Sequence[RelationFrame], drawable: frozenset[str] | None = None,
                        roles: dict[str, str] | None = None) -> list[RelationFrame]:
    """Adds to ``state`` an instrument entity for each person named by a role of :data:`ROLE_INSTRUMENTS` (one per
    person: two cyclists ride two bicycles) and returns the frames that relate the person to it. ``drawable``: the
    labels the library pictures (None: all); an instrument without a picture is not implied. ``roles``: entity id
    -> the role its activity implies (:func:`activity_roles`), for a person not named by a role word."""
    labels = {e.id: e.label for e in state.entities}
    named = set(labels.values())
    riding = {f.agent for f in frames if f.relation in _CARRIED and _ridden(labels.get(f.themes[0]))}
    out: list[RelationFrame] = []
    shared: dict[tuple[str, int, str], Entity] = {}  # "truck riders" ride one truck: (text, sentence, label) -> it
    for person in list(state.entities):
        role = role_word(person) or (roles or {}).get(person.id)
        if role is None or person.id in riding:
            continue
        ridden = ridden_by_name(person, drawable)
        instruments = ((ridden, Relation.ON, "riding"),) if ridden is not None else ROLE_INSTRUMENTS[role]
        for label, relation, verb in instruments:
            if label in named or (drawable is not None and label not in drawable):
                continue  # the text names it ("a cyclist rides a bike"): that one is the person's
            said = next((k for k, e in enumerate(state.entities) if e.label in SAID_AS.get(label, ())), None)
            if said is not None:  # named by a shorter word ("a surfer holding her board"): that thing, as drawn
                state.entities[said] = replace(state.entities[said], label=label)
                named.add(label)
                continue
            key = (person.text, person.sentence, label)
            if ridden is not None and label in lx.CARRYING_VEHICLES and key in shared:
                thing = shared[key]  # a vehicle carries all its riders ("several truck riders": one truck)
            else:
                thing = state.new_entity(label, label, (), person.sentence)
                shared[key] = thing
            # what is ridden or stood on carries the person; a held thing is placed at its holder (as "a man holds
            # a kite" reads: the kite above the man, the holder the theme)
            agent, theme = (thing, person) if verb == "holding" else (person, thing)
            out.append(RelationFrame(agent.id, relation, (theme.id,), verb, sentence=person.sentence))
    return out
