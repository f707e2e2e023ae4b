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
