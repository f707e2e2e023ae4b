"""Things used in the hand are held (issue 12, "interactions that need contact").

"A boy reading a book", "a girl eating a banana", "a man talking on a cell phone", "a woman drinking from a cup":
the verb's frame puts the person beside the thing (``next_to``, the person its agent), so the book lay beside the
boy, or on the chair he sat on. A viewer sees the book in his hands. A frame of a person beside a thing that the
verb uses in the hand (:data:`HANDHELD`: read a book, eat a banana, drink from a cup, talk on a phone, brush with
a toothbrush, swing a bat...) is made the holding frame a holding verb gives ("a boy holding a book": the book
next to the boy, verb "holding"), which the layout places at the hand and the scene draws touching it
(``app.scene.holding``). What is used without being held keeps its frame: "a man reading a sign", "a woman using a
laptop", "a boy eating at a table", a whole cake.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from app.language import lexicon as lx
from app.language.model import Relation, RelationFrame

_READ = frozenset({"book", "newspaper", "magazine", "paper", "letter", "menu", "map", "card", "notebook",
                   "cell phone", "phone", "tablet"})
_DRINK = frozenset({"cup", "bottle", "wine glass", "glass", "mug", "can", "beer", "coffee", "tea", "juice", "milk",
                    "soda"})
_PHONE = frozenset({"cell phone", "phone"})
#: Food eaten from the hand (not a whole cake or a pizza on its tray, nor a salad in its bowl).
_FINGER_FOOD = frozenset({"banana", "apple", "sandwich", "orange", "carrot", "donut", "hot dog", "ice cream",
                          "hamburger", "pear", "cookie", "chocolate", "strawberry", "corn", "lollipop", "bread",
                          "pizza slice", "taco", "burrito", "popsicle"})
#: Verb (lemma) -> the things it uses in the hand.
HANDHELD: dict[str, frozenset[str]] = {
    "read": _READ,
    "eat": _FINGER_FOOD,
    "bite": _FINGER_FOOD,
    "lick": frozenset({"ice cream", "lollipop", "popsicle"}),
    "drink": _DRINK,
    "sip": _DRINK,
    "talk": _PHONE,
    "chat": _PHONE,
    "speak": _PHONE,
    "text": _PHONE,
    "call": _PHONE,
    "brush": frozenset({"toothbrush", "brush", "hairbrush", "comb"}),
    "swing": frozenset({"baseball bat", "bat", "tennis racket", "racket", "golf club", "stick"}),
    "wave": frozenset({"flag", "towel"}),
    "play": frozenset({"guitar", "violin", "flute", "trumpet", "harmonica", "video game controller", "controller",
                       "remote"}),
}


#: What a person "with" it holds (issue 12): "a lady on a tennis court with a racket" holds it, as "a lady holding a
#: racket" reads; read as only beside her (no verb), it was drawn on the ground next to her. What a verb uses in the
#: hand (:data:`HANDHELD`) and what else is carried in one: a sports implement, a remote, cutlery, a briefcase or a
#: handbag by its handle, a teddy bear, an umbrella (over the head: held, its handle is drawn at the hand, where
#: beside her it floated far above). Not what stands or rolls beside its owner (a suitcase, a bicycle, a skateboard, a
#: laptop), what is worn (a backpack), nor what is drawn wrong in the hand: a kite or a balloon (they fly on their
#: string above, held they are drawn over the chest or the face), a sign (a signpost over the person).
WITH_HELD: frozenset[str] = frozenset().union(*HANDHELD.values()) | frozenset(
    {"tennis racket", "baseball bat", "baseball glove", "golf club", "frisbee", "remote", "knife", "fork", "spoon",
     "toothbrush", "hair drier", "scissors", "camera", "microphone", "umbrella", "parasol", "briefcase", "handbag",
     "teddy bear", "doll", "bouquet", "ticket", "surfboard"})
#: What an animal "with" it carries in its mouth, as "a dog holding a frisbee" reads (held: drawn touching its
#: snout): "a dog with a frisbee", "a puppy with a bone". A ball stays beside it (at its paws as often).
WITH_IN_MOUTH: frozenset[str] = frozenset({"frisbee", "bone", "stick"})


def verb_lemma(verb: str | None) -> str | None:
    """The lemma of a frame's verb as written ("reading", "eats", "talked", "waving") among :data:`HANDHELD`'s."""
    if not verb:
        return None
    v = verb.lower()
    stems = (v, v[:-1], v[:-2], v[:-3], v[:-3] + "e", v[:-2] + "e", v[:-4])  # eats, talked, waving, swinging
    return next((s for s in stems if s in HANDHELD), None)


#: Verbs of a thing's being on what it is on: "a man standing on a phone" is on top of it, not talking on it.
_ON_TOP_VERBS = frozenset({"sit", "stand", "lie", "lay", "rest", "perch", "step", "jump", "climb", "sleep", "put",
                           "place", "set", "kneel", "balance", "stomp", "tread"})
#: Verbs whose "on" a phone is the call: whoever talks on it holds it, in a sentence of the unexpected a thing too
#: ("a toaster talking on a cell phone").
_CALL_VERBS = frozenset({"talk", "chat", "speak", "call"})


def _on_the_phone(fr: RelationFrame, labels: dict[str, str]) -> bool:
    """Is ``fr`` a person "on" a phone with no verb of standing on it ("a woman on the phone", "a man walking on
    his cell phone"): the idiom of talking on it, the phone in the hand?"""
    if Relation(fr.relation) is not Relation.ON or len(fr.themes) != 1 or labels.get(fr.themes[0]) not in _PHONE:
        return False
    verb = (fr.verb or "").lower()
    stems = {verb, verb[:-1], verb[:-2], verb[:-3], verb[:-3] + "e", verb[:-4], verb[:-2] + "e"}
    return labels.get(fr.agent) in lx.PERSON_LABELS and not stems & _ON_TOP_VERBS


def held_in_hand(frames: Sequence[RelationFrame], labels: dict[str, str]) -> list[RelationFrame]:
    """The frames with each person's "next to" (or "on") a thing it uses in the hand (:data:`HANDHELD`) turned into the
    holding frame: the thing next to the person, verb "holding" (the layout's and the scene's holding). ``labels``:
    the entities' labels by id."""
    out = []
    for fr in frames:
        lemma = verb_lemma(fr.verb)
        # "on" too: "a girl texting on a cell phone" is not standing on it
        uses = lemma is not None and Relation(fr.relation) in (Relation.NEXT_TO, Relation.ON) and (
            len(fr.themes) == 1 and labels.get(fr.themes[0]) in HANDHELD[lemma]
        )
        if (uses and (labels.get(fr.agent) in lx.PERSON_LABELS or lemma in _CALL_VERBS)) or _on_the_phone(fr, labels):
            fr = replace(fr, agent=fr.themes[0], relation=Relation.NEXT_TO, themes=(fr.agent,), verb="holding",
                         agent_properties=fr.theme_properties[0] if fr.theme_properties else (),
                         theme_properties=(fr.agent_properties,))
        out.append(fr)
    return out


#: What one sits or stands "at" to eat or work: what is used there lies on it.
AT_SURFACES: frozenset[str] = frozenset({"table", "desk", "counter"})
#: Relations that already say where a thing is (on a plate, in a bowl, under a lamp...): it keeps them.
_PLACED = frozenset({Relation.ON, Relation.IN, Relation.ABOVE, Relation.UNDER, Relation.HANGING_FROM})


def used_at_table(frames: Sequence[RelationFrame], labels: dict[str, str],
                  at_labels: frozenset[str]) -> list[RelationFrame]:
    """The frames, with what one uses at a table on the table: "a family eating dinner at a table", "a woman
    working on a laptop at a desk", "two children eating cake at a table" put the eater beside the table and beside
    the food, and the food stood on the floor or in the air beside them; a viewer sees it on the table. For an agent
    beside a table (:data:`AT_SURFACES`, named after "at": ``at_labels``) by a verb, the thing beside it by the same
    verb is on that table, unless it is animate, held (:func:`held_in_hand` ran before: a sandwich eaten is in the
    hand) or already placed somewhere ("eating from a bowl on the floor" keeps the floor)."""
    frames = [_user_at(fr, frames, labels, at_labels) for fr in frames]
    placed = {fr.agent for fr in frames if Relation(fr.relation) in _PLACED or fr.verb == "holding"}
    out = list(frames)
    done: set[str] = set()
    for at in frames:
        if (Relation(at.relation) is not Relation.NEXT_TO or not at.verb or len(at.themes) != 1
                or labels.get(at.themes[0]) not in AT_SURFACES or labels.get(at.themes[0]) not in at_labels):
            continue
        table = at.themes[0]
        for fr in frames:
            if (fr.agent != at.agent or fr.verb != at.verb or Relation(fr.relation) is not Relation.NEXT_TO
                    or len(fr.themes) != 1):
                continue
            thing = fr.themes[0]
            if (thing == table or thing in done or thing in placed or labels.get(thing) in lx.ANIMATE_LABELS
                    or labels.get(thing) in AT_SURFACES):
                continue
            done.add(thing)
            out.append(RelationFrame(agent=thing, relation=Relation.ON, themes=(table,), sentence=fr.sentence,
                                     agent_properties=fr.theme_properties[0] if fr.theme_properties else (),
                                     theme_properties=at.theme_properties))
    return out


def _user_at(fr: RelationFrame, frames: Sequence[RelationFrame], labels: dict[str, str],
             at_labels: frozenset[str]) -> RelationFrame:
    """``fr``, or, when the parse hung "at the table" on the thing used ("a boy eating a pizza at the table": the
    pizza by the verb beside the table), the one using it beside the table (the boy, whose frame beside the pizza
    has the same verb)."""
    if (Relation(fr.relation) is not Relation.NEXT_TO or not fr.verb or len(fr.themes) != 1
            or labels.get(fr.themes[0]) not in AT_SURFACES or labels.get(fr.themes[0]) not in at_labels
            or labels.get(fr.agent) in lx.ANIMATE_LABELS):
        return fr
    user = next((u for u in frames if u.themes == (fr.agent,) and u.verb == fr.verb
                 and Relation(u.relation) is Relation.NEXT_TO and labels.get(u.agent) in lx.ANIMATE_LABELS), None)
    return fr if user is None else replace(fr, agent=user.agent, agent_properties=user.agent_properties)
