"""Which way the text turns an object: towards another ("a horse faces the boy", "a girl looking at a kite",
"a dog runs toward the ball"), away from one ("a cat turned away from the dog"), or to a side of the picture
("a man looking to the left", "a bus facing right").

A facing is no place: it says nothing of where the object stands, so it is kept apart from the relation frames
(:class:`~app.language.model.Facing`). The layout turns it into the side the object faces on the canvas, and the
scene stage mirrors a picture drawn facing the other way.

Read from the dependency parse: a verb of looking or turning (:data:`FACE_VERBS`) with its direct object ("faces
the boy", "watches a bird") or its "at" / "toward" / "to" / "into" object; any verb with a "toward(s)" object (a
heading: "runs toward the kite"); "away from" after such a verb; "left" / "right" after one, bare or in "to the
left". The agent is the verb's subject, or the noun a participle modifies ("a chair facing the window").
"""

from __future__ import annotations

from collections.abc import Sequence

from spacy.tokens import Doc, Span, Token

from app.language.mentions import Mention, mention_at
from app.language.model import Facing
from app.language.relations import AT_AIMED_VERBS

#: Verbs whose object or "at"/"to" object is what the agent is turned towards.
FACE_VERBS: frozenset[str] = frozenset({
    "face", "look", "stare", "gaze", "glance", "peer", "watch", "eye", "observe", "turn", "glare", "point", "aim",
    "bark", "growl", "hiss", "wave", "smile", "grin", "sniff", "admire", "study", "view", "see", "spot", "notice",
    "photograph", "film",
})
#: Verbs aimed at their "at" object ("sprays water at a boy", "barks at the mailman") face it too.
_AIMED: frozenset[str] = AT_AIMED_VERBS | FACE_VERBS
#: Of those, the verbs whose direct object is what is looked at ("watches a bird"; "points a gun" is not).
_OBJECT_FACED: frozenset[str] = frozenset({"face", "watch", "eye", "observe", "admire", "study", "view", "see", "spot",
                                           "notice", "photograph", "film"})
#: Verbs of hauling: the one who pulls faces away from what it pulls, ahead of it, and what it pulls faces it (its
#: pole or its front towards it): "a horse pulling a wagon", "a truck towing a car", "a dog pulls a sled".
_HAUL_VERBS: frozenset[str] = frozenset({"pull", "tow", "haul", "drag"})
#: ... but what is pulled towards oneself: "a man pulls a rope", "a girl pulls the door".
_PULLED_TOWARDS: frozenset[str] = frozenset({
    "rope", "string", "cord", "lever", "handle", "door", "drawer", "chain", "hair", "tail", "ear", "trigger", "weed",
    "curtain", "blanket", "sheet", "plug", "tooth", "shirt", "sleeve", "leash", "kite", "net", "line", "thread",
})
#: Verbs of pushing: the one who pushes faces what it pushes, and what it pushes faces away from it, ahead of it (the
#: handle towards it): "a woman pushing a stroller", "a man pushing a wheelbarrow", "a boy pushes a cart".
_PUSH_VERBS: frozenset[str] = frozenset({"push", "wheel", "shove"})
_AT_WORDS = frozenset({"at", "to", "into", "toward", "towards"})
_HEADING_WORDS = frozenset({"toward", "towards"})
_SIDES = {"left": "left", "right": "right", "leftward": "left", "rightward": "right", "leftwards": "left",
          "rightwards": "right"}
_SUBJECTS = frozenset({"nsubj", "nsubjpass"})


def _lemma(tok: Token) -> str:
    # the small model tags "stares" after a noun a plural noun now and then: the word less its ending as well
    low = tok.lower_
    return next((w for w in (tok.lemma_.lower(), low, low[:-1], low[:-2], low[:-3], low[:-3] + "e")
                 if w in _AIMED), tok.lemma_.lower())


def verb_agent(verb: Token, mentions: Sequence[Mention]) -> Mention | None:
    """The subject of ``verb``; a participle's noun ("a chair facing the window"); a relative clause's noun; the
    first conjunct's subject ("a dog sits and watches a bird")."""
    for c in verb.children:
        if c.dep_ in _SUBJECTS:
            if c.lower_ in ("that", "which", "who") and verb.dep_ == "relcl":
                return mention_at(mentions, verb.head.i)
            return mention_at(mentions, c.i)
    if verb.dep_ in ("acl", "relcl", "advcl") and verb.head.pos_ in ("NOUN", "PROPN") and (
        mention_at(mentions, verb.head.i) is not None
    ):
        return mention_at(mentions, verb.head.i)
    head = verb.head
    if verb.dep_ in ("conj", "advcl", "xcomp") and head.i != verb.i:
        if head.pos_ in ("VERB", "AUX"):
            return verb_agent(head, mentions)  # ("bends down to look at a boy": the one who bends)
        if head.pos_ == "NOUN" and mention_at(mentions, head.i) is None and head.i > 0:
            return mention_at(mentions, head.i - 1)  # (that verb tagged a noun after its subject: "a giraffe bends")
    return None


def _agents(tok: Token, agent: Mention, sent: Span, mentions: Sequence[Mention]) -> list[str]:
    """The entities the verb at ``tok`` turns: its subject's and those joined to it; for a verb tagged a noun and
    hung in the subjects' list ("a cat, a dog and a goat stare"), the list's."""
    agents = with_conjuncts(sent.doc, agent, mentions)
    if tok.pos_ == "NOUN":
        up = tok
        while up.dep_ in ("conj", "appos") and up.head.i != up.i:
            up = up.head
            m = mention_at(mentions, up.i)
            if m is not None and m.kind == "object":
                agents.extend(e for e in m.entity_ids if e not in agents)
    return agents


def _face_to_face(verb: Token) -> bool:
    """ "Two horses stand face to face", "nose to nose": the verb's subjects face each other."""
    doc = verb.doc
    for k in range(verb.i + 1, min(verb.i + 5, len(doc) - 2)):
        if doc[k].lower_ in _MUTUAL and doc[k + 1].lower_ == "to" and doc[k + 2].lower_ == doc[k].lower_:
            return True
    return False


#: Body words of "X to X" that say two face each other.
_MUTUAL = frozenset({"face", "nose", "eye", "head"})


def _at_each_other(verb: Token, mentions: Sequence[Mention]) -> bool:
    for c in verb.children:
        if c.dep_ == "prep" and c.lower_ in _AT_WORDS:
            for g in c.children:
                m = mention_at(mentions, g.i)
                if m is not None and m.kind == "each_other":
                    return True
    return False


def with_conjuncts(doc: Doc, agent: Mention, mentions: Sequence[Mention]) -> list[str]:
    """The agent's entities and those of the subjects joined to it by "and" ("a boy and his dog run toward ...")."""
    ids = list(agent.entity_ids)
    stack = [c for c in doc[agent.head].children if c.dep_ == "conj"]
    while stack:
        c = stack.pop(0)
        m = mention_at(mentions, c.i)
        if m is not None and m.kind == "object" and m is not agent:
            ids.extend(e for e in m.entity_ids if e not in ids)
        stack.extend(g for g in c.children if g.dep_ == "conj")
    return ids


def _object(tok: Token, mentions: Sequence[Mention]) -> Mention | None:
    m = mention_at(mentions, tok.i)
    return m if m is not None and m.kind in ("object", "pronoun") and m.entity_ids else None  # ("away from it")


def _side_word(tok: Token) -> str | None:
    """ "left" / "right" as an adverb or object of the verb, bare or in "to the left" / "towards the right"."""
    for c in tok.children:
        if c.lower_ in _SIDES and c.dep_ not in ("nsubj", "nsubjpass", "prep", "conj", "cc") and not any(
            g.lower_ == "of" for g in c.children
        ):  # ("faces left" may be parsed a participle: "left" an adverbial clause)
            return _SIDES[c.lower_]
        if c.dep_ == "prep" and c.lower_ in _AT_WORDS:
            obj = next((g for g in c.children if g.dep_ == "pobj"), None)
            if obj is not None and obj.lower_ in _SIDES and not any(g.lower_ == "of" for g in obj.children):
                return _SIDES[obj.lower_]  # ("to the left of the tree" is a place, read by the frames)
    return None


def sentence_facings(sent: Span, mentions: Sequence[Mention], s_index: int) -> list[Facing]:
    """The facings one sentence states, at most one per agent entity (the first)."""
    out: list[Facing] = []
    for tok in sent:
        if tok.pos_ not in ("VERB", "AUX", "NOUN"):
            continue
        word = _lemma(tok)
        facing_verb = word in _AIMED
        passive = _passive_haul(tok, mentions)
        if passive is not None:
            doers, done, away = passive  # "a stroller pushed by a woman", "a wagon pulled by two horses"
            for doer in doers:
                if not any(f.agent == doer for f in out):
                    out.append(Facing(agent=doer, toward=done, away=away, verb=tok.text, sentence=s_index))
            if not any(f.agent == done for f in out):
                out.append(Facing(agent=done, toward=doers[0], away=not away, verb=tok.text, sentence=s_index))
            continue
        agent = verb_agent(tok, mentions) if tok.pos_ != "NOUN" else None
        if agent is None and tok.pos_ == "NOUN" and facing_verb and tok.i > sent.start:
            # "A fox stares at a rabbit" tagged a noun after its subject: the subject is the mention before it
            agent = mention_at(mentions, tok.i - 1)
        if agent is None or agent.kind not in ("object", "pronoun") or not agent.entity_ids:
            continue
        toward: Mention | None = None
        away = False
        side = _side_word(tok) if facing_verb else None
        moved = _moved(tok, mentions) if tok.pos_ != "NOUN" else None
        if moved is not None:
            toward, away = moved
        agents = _agents(tok, agent, sent, mentions)
        if (facing_verb and _at_each_other(tok, mentions)) or _face_to_face(tok):
            # "a pig and a sheep look at each other": each faces the next of them, the last the first
            for k, a in enumerate(agents if len(agents) > 1 else ()):
                if not any(f.agent == a for f in out):
                    out.append(Facing(agent=a, toward=agents[(k + 1) % len(agents)], verb=tok.text,
                                      sentence=s_index))
            continue
        for c in tok.children:
            if facing_verb and c.dep_ == "dobj" and word in _OBJECT_FACED:
                toward = toward or _object(c, mentions)
            if c.dep_ == "prep" and (c.lower_ in _HEADING_WORDS or (facing_verb and c.lower_ in _AT_WORDS)):
                obj = next((g for g in c.children if g.dep_ == "pobj"), None)
                if obj is not None:
                    toward = toward or _object(obj, mentions)
            if c.lower_ == "away" and c.dep_ in ("advmod", "prt"):
                frm = next((g for g in c.children if g.dep_ == "prep" and g.lower_ == "from"), None)
                if frm is None:
                    frm = next((g for g in tok.children if g.dep_ == "prep" and g.lower_ == "from"), None)
                obj = next((g for g in frm.children if g.dep_ == "pobj"), None) if frm is not None else None
                if obj is not None and _object(obj, mentions) is not None:
                    toward, away = _object(obj, mentions), True
        if toward is None and side is None:
            continue
        theme = toward.entity_ids[0] if toward is not None else None
        if toward is not None and toward.kind == "pronoun" and theme in agent.entity_ids:
            # "a cat beside a dog, turned away from it": "it" is not the cat itself ("itself" would be)
            theme = next((c for c in toward.candidates if c not in agent.entity_ids), None)
            if theme is None and side is None:
                continue
        for agent_id in agents:
            if agent_id == theme or any(f.agent == agent_id for f in out):
                continue
            out.append(Facing(agent=agent_id, toward=theme, away=away, side=side, verb=tok.text, sentence=s_index))
        if moved is not None and theme is not None and theme not in agents and not any(f.agent == theme for f in out):
            # what is pulled faces its puller (its pole to it), what is pushed faces away from its pusher (ahead)
            out.append(Facing(agent=theme, toward=agents[0], away=not moved[1], verb=tok.text, sentence=s_index))
    return out


def _moved(verb: Token, mentions: Sequence[Mention]) -> tuple[Mention, bool] | None:
    """(what a verb of hauling or pushing moves along, whether its agent turns away from it): the direct object of
    one of :data:`_HAUL_VERBS` (pulled along behind the agent, who turns away from it: not a thing pulled towards
    oneself, :data:`_PULLED_TOWARDS`) or of :data:`_PUSH_VERBS` (pushed ahead of the agent, who faces it)."""
    word = verb.lemma_.lower()
    if word not in _HAUL_VERBS and word not in _PUSH_VERBS:
        return None
    obj = next((c for c in verb.children if c.dep_ == "dobj"), None)
    hauled = word in _HAUL_VERBS
    if obj is None or (hauled and obj.lemma_.lower() in _PULLED_TOWARDS):
        return None
    m = _object(obj, mentions)
    return None if m is None else (m, hauled)


def _passive_haul(verb: Token, mentions: Sequence[Mention]) -> tuple[tuple[str, ...], str, bool] | None:
    """(those who pull or push, what it pulls or pushes, whether the one turns away from it) of a verb of hauling
    or pushing in the passive, its doer after "by": "a wagon pulled by a horse" (the horse turned away from the
    wagon, the wagon to the horse), "a child in a stroller pushed by a woman" (she faces the stroller, which faces
    away from her)."""
    word = verb.lemma_.lower()
    if word not in _HAUL_VERBS and word not in _PUSH_VERBS:
        return None
    by = next((c for c in verb.children if c.dep_ == "agent"), None)
    obj = next((g for g in by.children if g.dep_ == "pobj"), None) if by is not None else None
    subj = next((c for c in verb.children if c.dep_ == "nsubjpass"), None)
    done_tok = subj if subj is not None else (verb.head if verb.dep_ == "acl" else None)
    if obj is None or done_tok is None or done_tok.lemma_.lower() in _PULLED_TOWARDS:
        return None
    doer, done = _object(obj, mentions), _object(done_tok, mentions)
    if doer is None or done is None or set(doer.entity_ids) & set(done.entity_ids):
        return None
    return tuple(doer.entity_ids), done.entity_ids[0], word in _HAUL_VERBS
