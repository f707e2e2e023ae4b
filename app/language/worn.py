"""Worn things drawn on their wearer (issue 12): "a man wearing a tie", "a woman in a hat and sunglasses", "a boy
with a backpack on", "a dog wearing a hat".

A worn thing the library draws (:data:`~app.language.lexicon.WORN_PLACES`) is one relation frame: the thing
``on`` its wearer, verb ``wearing``. The frame is what the scene stage draws it by (at the body place, sized to the
wearer: :mod:`app.scene.worn`) and what the fidelity report judges; without it the thing was an object of its own
and the layout put it on the ground beside the wearer. Every other frame the sentence's phrases made for the worn
thing is dropped: it goes where the wearer goes ("a man wearing a hat next to a car": the man is next to the car,
his hat on his head). Worn things the library does not draw (clothes) are reported, not mentioned
(:func:`app.language.mentions._build_mention`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from app.language import lexicon as lx
from app.language.mentions import Mention, is_worn, lemma, mention_at, wearer_token
from app.language.model import Relation, RelationFrame
from app.language.nlp import Doc, Span, Token
from app.language.reference import Discourse

#: The verb of a worn frame: the scene draws it on the wearer, the report judges it so.
WEARING = "worn"


def is_worn_frame(frame: RelationFrame) -> bool:
    """Is this the frame of a thing worn by its theme ("a hat on the man", verb ``wearing``)?"""
    return frame.verb == WEARING and frame.relation is Relation.ON and len(frame.themes) == 1


def _phrase_head(doc: Doc, m: Mention) -> Token:
    """The word the parse hangs the mention's phrase by: its head, or the word its head is a compound of where the
    tagger took the verb after it for a noun ("a schoolboy wearing a backpack waits": "backpack waits")."""
    tok = doc[m.head]
    while tok.dep_ == "compound" and tok.head.i > tok.i:
        tok = tok.head
    return tok


def _alive(m: Mention, state: Discourse) -> bool:
    return m.kind in ("object", "pronoun") and bool(m.entity_ids) and all(
        state.by_id(e).label in lx.ANIMATE_LABELS for e in m.entity_ids)


def _wearers(doc: Doc, sent: Span, m: Mention, mentions: Sequence[Mention], state: Discourse) -> list[str]:
    """The entity ids of who wears ``m``: the word the parse names (:func:`wearer_token`; a pronoun's referent)
    and the people and animals joined to it by "and" ("a man and a woman wearing hats"); else, when the parse
    names no one, the one person or animal of the sentence; [] when none is known."""
    tok = wearer_token(_phrase_head(doc, m))
    found = mention_at(mentions, tok.i) if tok is not None else None
    if found is not None and found is not m and found.kind in ("object", "pronoun") and found.entity_ids:
        # whoever the parse names, in a sentence of the unexpected a thing too ("a car in a tiny hat")
        out: list[str] = []
        for t in (*sorted(tok.conjuncts, key=lambda t: t.i), tok) if tok is not None else ():
            x = mention_at(mentions, t.i)
            if x is not None and x is not m and x.kind in ("object", "pronoun") and (x is found or _alive(x, state)):
                out.extend(e for e in x.entity_ids if e not in out)
        return out
    alive = [x for x in mentions if x is not m and x.kind == "object" and sent.start <= x.head < sent.end
             and _alive(x, state)]
    return list(alive[0].entity_ids) if len(alive) == 1 else []


def _listed_after_worn(doc: Doc, m: Mention, mentions: Sequence[Mention]) -> bool:
    """Is ``m`` listed right after a worn thing ("a man in a suit and tie", "a woman in a dress, hat and
    gloves")? The parse may join the last one to the wearer ("tie" a verb joined to "man"); a list of things worn
    is worn."""
    k = m.start - 1
    if k < 1 or doc[k].lower_ not in ("and", ",", "&"):
        return False
    before = doc[k - 1]
    said = mention_at(mentions, before.i)
    return before.pos_ in ("NOUN", "PROPN") and (
        lemma(before) in lx.WORN_NOUNS or (said is not None and said.label in lx.WORN_PLACES)) and is_worn(before)


def worn_frames(doc: Doc, sent: Span, mentions: Sequence[Mention], state: Discourse,
                frames: Sequence[RelationFrame]) -> list[RelationFrame]:
    """``frames`` of one sentence with each drawn worn thing's frames replaced by one: it ``on`` its wearer, verb
    :data:`WEARING`. A worn thing whose wearer the sentence does not show (no person or animal) keeps its frames:
    it is where the text puts it."""
    worn: dict[str, tuple[str, int]] = {}
    beside: list[tuple[str, str, int]] = []
    for m in mentions:
        if m.kind != "object" or m.label not in lx.WORN_PLACES or not (sent.start <= m.head < sent.end):
            continue
        if not is_worn(_phrase_head(doc, m)) and not _listed_after_worn(doc, m, mentions):
            continue
        wearers = _wearers(doc, sent, m, mentions, state)
        if not wearers:
            continue
        if len(m.entity_ids) > len(wearers):
            # no one wears several backpacks: "a boy with several backpacks" has them by him
            beside.extend((e, wearers[0], m.sentence) for e in m.entity_ids
                          if not any(f.agent == e for f in frames))
            continue
        # "two men wearing hats": one each
        for e, wearer in zip(m.entity_ids, wearers, strict=False):
            worn[e] = (wearer, m.sentence)
    extra = [RelationFrame(agent=e, relation=Relation.NEXT_TO, themes=(w,), agent_properties=state.by_id(e).properties,
                           theme_properties=(state.by_id(w).properties,), sentence=k) for e, w, k in beside]
    if not worn:
        return [*frames, *extra]
    kept: list[RelationFrame] = []
    for f in frames:
        if any(t in worn for t in f.themes):
            continue  # where a worn thing is, is where its wearer is
        if f.agent in worn:
            # "a man wearing a tie riding a horse": the parse may hang the -ing form on the worn thing, but a tie
            # does not ride; its wearer does (unless the wearer's own frame says so already)
            wearer = worn[f.agent][0]
            if wearer in f.themes or any(g.agent == wearer and g.themes == f.themes for g in frames):
                continue
            f = replace(f, agent=wearer, agent_properties=state.by_id(wearer).properties)
        kept.append(f)
    for thing, (wearer, s_index) in worn.items():
        kept.append(RelationFrame(agent=thing, relation=Relation.ON, themes=(wearer,), verb=WEARING,
                                  agent_properties=state.by_id(thing).properties,
                                  theme_properties=(state.by_id(wearer).properties,), sentence=s_index))
    return [*kept, *extra]
