"""Chapter 4's scene-generation models over the events of Table 4.1 (section 4.4.3, Fig. 4.4–4.6).

How a scene generator uses them
-------------------------------
For each object of the layout the generator builds one runtime and steps it::

    rt = SupervisorRuntime(object_supervisor(max_attempts=3))
    rt.fire(RETRIEVE_IMG)                      # query the image source, take the top-ranked image
    while not rt.is_marked():
        ...                                    # do the action of the event it fires next:
        rt.fire(DETECT); rt.fire(COMPARE)      #   run the detector, compare labels
        rt.fire(AFFIRMATIVE if found else NEGATIVE)   # uncontrollable: fed from the detection result
        # after NEGATIVE: CHANGE_IMG while candidate images remain, else STOP (object goes missing)
        # after AFFIRMATIVE: SEGMENT, SAVE (to the verified library), then S2: RETRIEVE_IMG (from the
        # verified library), RESIZE, MERGE
    missing = rt.state == MISSING

``rt.enabled_controllable()`` lists what the generator may do next and ``rt.expected_uncontrollable()``
what it must feed back; a wrong call raises :class:`app.des.EventRefused`. When an object's image is
already in the verified library the generator runs :func:`synthesis_supervisor` (S2) alone. Edits
run :func:`tuning_supervisor`. Every supervisor here is controllable w.r.t. :func:`scene_plant`,
nonblocking, and reaches a marker state from every state (S1 ends in ``saved`` or in ``missing``
once its attempts are exhausted), so generation never blocks.

Events (Table 4.1; Greek letters as in the dissertation). ``add`` and ``remove`` are our additions for
the NL edits "add a bird ..." / "remove the cat" (the dissertation's tuning models are not listed).
"""

from __future__ import annotations

from app.des.automaton import Automaton
from app.des.ops import parallel

__all__ = [
    "ADD",
    "AFFIRMATIVE",
    "CHANGE_IMG",
    "COMPARE",
    "DETECT",
    "EVENTS",
    "GREEK",
    "MERGE",
    "MISSING",
    "MOVE",
    "NEGATIVE",
    "REMOVE",
    "RESIZE",
    "RETRIEVE_IMG",
    "SAVE",
    "SAVED",
    "SEGMENT",
    "STOP",
    "ZOOM_IN",
    "ZOOM_OUT",
    "MERGED",
    "READY",
    "object_supervisor",
    "partial_plant",
    "retrieval_supervisor",
    "scene_plant",
    "scene_plant_components",
    "synthesis_supervisor",
    "tuning_supervisor",
]

RETRIEVE_IMG = "retrieve_img"  # α
RESIZE = "resize"  # β
DETECT = "detect"  # γ
COMPARE = "compare"  # δ
SEGMENT = "segment"  # ϑ
MERGE = "merge"  # ζ
AFFIRMATIVE = "affirmative"  # η, uncontrollable
NEGATIVE = "negative"  # θ, uncontrollable
CHANGE_IMG = "change_img"  # κ
ZOOM_IN = "zoom_in"  # λ
ZOOM_OUT = "zoom_out"  # μ
MOVE = "move"  # ν
SAVE = "save"  # ρ
STOP = "stop"  # ξ
ADD = "add"  # extension
REMOVE = "remove"  # extension

#: Event -> controllable (Table 4.1, plus add/remove).
EVENTS: dict[str, bool] = {
    RETRIEVE_IMG: True,
    RESIZE: True,
    DETECT: True,
    COMPARE: True,
    SEGMENT: True,
    MERGE: True,
    AFFIRMATIVE: False,
    NEGATIVE: False,
    CHANGE_IMG: True,
    ZOOM_IN: True,
    ZOOM_OUT: True,
    MOVE: True,
    SAVE: True,
    STOP: True,
    ADD: True,
    REMOVE: True,
}

#: The dissertation's Greek encoding of the events (used in L(G_p)).
GREEK: dict[str, str] = {
    RETRIEVE_IMG: "α",
    RESIZE: "β",
    DETECT: "γ",
    COMPARE: "δ",
    SEGMENT: "ϑ",
    MERGE: "ζ",
    AFFIRMATIVE: "η",
    NEGATIVE: "θ",
    CHANGE_IMG: "κ",
    ZOOM_IN: "λ",
    ZOOM_OUT: "μ",
    MOVE: "ν",
    SAVE: "ρ",
    STOP: "ξ",
}

# Marker-state names the generator inspects.
SAVED = "saved"  # S1: an image with the object is in the verified library
MISSING = "missing"  # S1: attempts exhausted (or no candidate image), the object is reported missing
MERGED = "merged"  # S2: the object instance is in the scene
READY = "ready"  # tuning: no edit in progress


def _alphabet(names: list[str]) -> dict[str, bool]:
    return {n: EVENTS[n] for n in names}


def _supervisor_alphabet(used: list[str]) -> dict[str, bool]:
    """A supervisor observes every event of Table 4.1: what it has no transition for, it disables."""
    return {**_alphabet(used), **{e: c for e, c in EVENTS.items() if e not in used}}


# ---------------------------------------------------------------------------------------------- plants
def scene_plant_components() -> list[Automaton]:
    """The decentralized plants G1..G8 of one object (our reading of Fig. 4.4; each marked at rest).

    - G1 image slot: ``empty -α/κ-> loaded``, ``loaded -κ-> loaded`` (take / swap an image),
      ``loaded -ρ/ζ/ξ-> empty`` (saved, merged, dropped), ``empty -ζ/ξ-> empty`` (re-merge an instance
      already in the scene, nothing to stop). 2 states, 8 transitions.
    - G2 detector: ``idle -γ-> detected -δ-> compared -η/θ-> idle`` (the verdict is uncontrollable).
      3 states, 4 transitions.
    - G3 segmenter: ``idle -ϑ-> segmented -ρ-> idle``. 2 states, 2 transitions.
    - G4 resizer (β), G5 composer (ζ), G6 zoom (λ, μ), G7 mover (ν), G8 editor (add, remove): one state
      each with self-loops (always physically possible). 1 state; 1, 1, 2, 1, 2 transitions.
    """
    g1 = Automaton.from_transitions(
        "G1_image",
        _alphabet([RETRIEVE_IMG, CHANGE_IMG, SAVE, MERGE, STOP]),
        ["empty", "loaded"],
        "empty",
        ["empty"],
        [
            ("empty", RETRIEVE_IMG, "loaded"),
            ("empty", CHANGE_IMG, "loaded"),
            ("loaded", CHANGE_IMG, "loaded"),
            ("loaded", SAVE, "empty"),
            ("loaded", MERGE, "empty"),
            ("empty", MERGE, "empty"),
            ("loaded", STOP, "empty"),
            ("empty", STOP, "empty"),
        ],
    )
    g2 = Automaton.from_transitions(
        "G2_detector",
        _alphabet([DETECT, COMPARE, AFFIRMATIVE, NEGATIVE]),
        ["idle", "detected", "compared"],
        "idle",
        ["idle"],
        [
            ("idle", DETECT, "detected"),
            ("detected", COMPARE, "compared"),
            ("compared", AFFIRMATIVE, "idle"),
            ("compared", NEGATIVE, "idle"),
        ],
    )
    g3 = Automaton.from_transitions(
        "G3_segmenter",
        _alphabet([SEGMENT, SAVE]),
        ["idle", "segmented"],
        "idle",
        ["idle"],
        [("idle", SEGMENT, "segmented"), ("segmented", SAVE, "idle")],
    )

    def loops(name: str, evs: list[str]) -> Automaton:
        return Automaton.from_transitions(
            name, _alphabet(evs), ["ready"], "ready", ["ready"], [("ready", e, "ready") for e in evs]
        )

    return [
        g1,
        g2,
        g3,
        loops("G4_resizer", [RESIZE]),
        loops("G5_composer", [MERGE]),
        loops("G6_zoom", [ZOOM_IN, ZOOM_OUT]),
        loops("G7_mover", [MOVE]),
        loops("G8_editor", [ADD, REMOVE]),
    ]


def scene_plant() -> Automaton:
    """G = ∥_{i=1..8} G_i (eq. 4.7) over our G1..G8: 12 states, 139 transitions, 16 events.

    (The dissertation reports 896 states / 4096 transitions for its own G1..G8, whose figure we do
    not have; ours is the composition of the components documented in :func:`scene_plant_components`.)
    """
    return parallel(scene_plant_components(), name="G_scene")


def partial_plant() -> Automaton:
    """The partial plant G_p of Fig. 4.5(b): L(G_p) = prefix closure of (αγδ(θκ)*)*(1 + ηϑζ),
    Lm(G_p) = (αγδ(θκ)*)*ηϑζ. 8 states, 10 transitions, marked {q7}.

    Every state can still reach q7, so G_p is coaccessible; the blocking the dissertation points out is
    the livelock of the (θκ)* loop: {q3, q4} is a cycle outside Qm whose only exit, η, is
    uncontrollable, so no supervisor can force the marker state. :func:`app.des.check_stability`
    reports it (``converges`` is False with that cycle as witness).
    """
    a, g, d, t, k, e, s, z = RETRIEVE_IMG, DETECT, COMPARE, NEGATIVE, CHANGE_IMG, AFFIRMATIVE, SEGMENT, MERGE
    return Automaton.from_transitions(
        "G_p",
        _alphabet([a, g, d, t, k, e, s, z]),
        [f"q{i}" for i in range(8)],
        "q0",
        ["q7"],
        [
            ("q0", a, "q1"),
            ("q0", e, "q5"),
            ("q1", g, "q2"),
            ("q2", d, "q3"),
            ("q3", t, "q4"),
            ("q3", a, "q1"),
            ("q3", e, "q5"),
            ("q4", k, "q3"),
            ("q5", s, "q6"),
            ("q6", z, "q7"),
        ],
    )


# ---------------------------------------------------------------------------------------------- supervisors
def _retrieval_transitions(n: int, done: str) -> tuple[list[str], list[tuple[str, str, str]]]:
    states = ["idle"]
    for k in range(1, n + 1):
        states += [f"image{k}", f"detected{k}", f"compared{k}", f"rejected{k}"]
    states += ["accepted", "segmented", done, MISSING]
    tr: list[tuple[str, str, str]] = [("idle", RETRIEVE_IMG, "image1"), ("idle", STOP, MISSING)]
    for k in range(1, n + 1):
        tr += [
            (f"image{k}", DETECT, f"detected{k}"),
            (f"detected{k}", COMPARE, f"compared{k}"),
            (f"compared{k}", AFFIRMATIVE, "accepted"),
            (f"compared{k}", NEGATIVE, f"rejected{k}"),
            (f"rejected{k}", STOP, MISSING),
        ]
        if k < n:
            tr.append((f"rejected{k}", CHANGE_IMG, f"image{k + 1}"))
    tr += [("accepted", SEGMENT, "segmented"), ("segmented", SAVE, done)]
    return states, tr


def retrieval_supervisor(max_attempts: int = 3) -> Automaton:
    """S1, retrieved-image evaluation into the verified (local) library (Fig. 4.6a), with N = max_attempts.

    Event sequences (marked: ``saved``, ``missing``):

    - success at attempt i ≤ N: α (γ δ θ κ)^{i-1} γ δ η ϑ ρ  -> ``saved``
    - give up: α (γ δ θ κ)^{i-1} γ δ θ ξ for i ≤ N  -> ``missing`` (at i = N only ξ is enabled after θ)
    - no candidate image at all: ξ -> ``missing``

    4N + 5 states and 6N + 3 transitions (N = 3: 17 states, 21 transitions). The attempt counter
    unrolls the (θκ)* loop of G_p, which removes its livelock: S1 is nonblocking and every trajectory
    ends in a marker state after at most N verdicts.
    """
    if not isinstance(max_attempts, int) or max_attempts < 1:
        from app.des.automaton import DESError

        raise DESError(f"retrieval_supervisor: max_attempts must be a positive integer, got {max_attempts!r}")
    states, tr = _retrieval_transitions(max_attempts, SAVED)
    names = [RETRIEVE_IMG, DETECT, COMPARE, AFFIRMATIVE, NEGATIVE, CHANGE_IMG, SEGMENT, SAVE, STOP]
    return Automaton.from_transitions(
        f"S1_retrieval_{max_attempts}", _supervisor_alphabet(names), states, "idle", [SAVED, MISSING], tr
    )


def synthesis_supervisor() -> Automaton:
    """S2, scene synthesis from the verified library (Fig. 4.6b): ``idle -α-> taken -β-> resized -ζ-> merged``.

    α here retrieves the saved instance from the verified library. Event sequence α β ζ; 4 states,
    3 transitions, marked {``merged``}.
    """
    return Automaton.from_transitions(
        "S2_synthesis",
        _supervisor_alphabet([RETRIEVE_IMG, RESIZE, MERGE]),
        ["idle", "taken", "resized", MERGED],
        "idle",
        [MERGED],
        [("idle", RETRIEVE_IMG, "taken"), ("taken", RESIZE, "resized"), ("resized", MERGE, MERGED)],
    )


def object_supervisor(max_attempts: int = 3) -> Automaton:
    """S1 followed by S2 for one object: evaluation into the verified library, then synthesis.

    Sequences: α (γδθκ)^{i-1} γδη ϑ ρ α β ζ -> ``merged``; or ... θ ξ -> ``missing`` (or ξ at once).
    4N + 8 states and 6N + 6 transitions (N = 3: 20 states, 24 transitions); marked {``merged``, ``missing``}.
    """
    s1 = retrieval_supervisor(max_attempts)
    states, tr = _retrieval_transitions(max_attempts, SAVED)
    states += ["taken", "resized", MERGED]
    tr += [(SAVED, RETRIEVE_IMG, "taken"), ("taken", RESIZE, "resized"), ("resized", MERGE, MERGED)]
    names = list(s1.events) + [RESIZE, MERGE]
    return Automaton.from_transitions(
        f"S_object_{max_attempts}", _supervisor_alphabet(names), states, "idle", [MERGED, MISSING], tr
    )


def tuning_supervisor() -> Automaton:
    """Interactive scene tuning (section 4.4.3, plants G6–G8): one edit at a time, back to ``ready``.

    Sequences from ``ready`` (the only marker state): λ ζ / μ ζ (zoom in/out, re-merge), ν ζ (move),
    κ β ζ (change the image from the verified library, resize, merge), add α β ζ (new object taken
    from the verified library), remove ζ (recompose without it); ξ cancels an edit in progress.
    7 states, 18 transitions.
    """
    names = [ZOOM_IN, ZOOM_OUT, MOVE, CHANGE_IMG, ADD, REMOVE, RETRIEVE_IMG, RESIZE, MERGE, STOP]
    states = [READY, "scaled", "moved", "taken", "adding", "resized", "removed"]
    tr = [
        (READY, ZOOM_IN, "scaled"),
        (READY, ZOOM_OUT, "scaled"),
        (READY, MOVE, "moved"),
        (READY, CHANGE_IMG, "taken"),
        (READY, ADD, "adding"),
        (READY, REMOVE, "removed"),
        ("scaled", MERGE, READY),
        ("moved", MERGE, READY),
        ("adding", RETRIEVE_IMG, "taken"),
        ("taken", RESIZE, "resized"),
        ("resized", MERGE, READY),
        ("removed", MERGE, READY),
    ]
    tr += [(s, STOP, READY) for s in states[1:]]
    return Automaton.from_transitions("S_tuning", _supervisor_alphabet(names), states, READY, [READY], tr)
