"""The ground a scene stands on and the support an object rests on (section 4.4.2).

Ground objects stand with their foot in the context's ground band (matching the library backgrounds), near
its ground line; ``on`` rests the agent on the theme's support line, riders sit astride.
"""

from __future__ import annotations

import numpy as np

from app.language.model import IN_WATER_STATES
from app.layout.kinds import GROUND_BANDS, RIDEABLE, SEATS, SUPPORT_DEPTH, WATER_BAND, WATER_LABELS, label_group
from app.layout.priors import SpatialPriors

#: Spread (canvas heights) of a foot around the ground line / of an "on" agent's bottom around its support.
GROUND_SD = 0.035


def ground_band(context: str | None, label: str, state: str | None = None) -> tuple[float, float, float]:
    """(top, line, bottom) of the band a ground object's foot stays in (:data:`app.layout.kinds.GROUND_BANDS`): on
    the sea shore the sea band for a boat and the like (:data:`~app.layout.kinds.WATER_LABELS`) and for anything the
    text puts in the water (``state``, the entity's :attr:`~app.language.model.Entity.state`: "a man swimming in the
    ocean", "a swan floating on the water"), the sand for the rest."""
    if context == "sea shore" and (label.lower() in WATER_LABELS or state in IN_WATER_STATES):
        return WATER_BAND
    return GROUND_BANDS.get(context, GROUND_BANDS[None])


def support_target(agent_label: str, theme_label: str, agent_h: float, theme_box: np.ndarray,
                   standing: bool = False, priors: SpatialPriors | None = None) -> float:
    """Where the bottom edge of an object ``on`` a theme goes (canvas y): the theme's support line
    (:data:`app.layout.kinds.SUPPORT_DEPTH`: a table's top, a sofa's seat, a horse's back); a person riding a
    :data:`~app.layout.kinds.RIDEABLE` theme sits astride it, hips on the support, legs hanging (bottom half
    its height lower, at most nine tenths down the theme); a person on a :data:`~app.layout.kinds.SEATS` seat
    sits with the feet on the floor (the bottom at the seat's foot)."""
    _, by, _, bh = theme_box
    depth = SUPPORT_DEPTH.get(theme_label.lower(), 0.0)
    group = priors.group(agent_label) if priors is not None else label_group(agent_label)
    if not standing and group == "person" and theme_label.lower() in RIDEABLE:
        return float(by + min(0.9 * bh, depth * bh + 0.5 * agent_h))
    if not standing and group == "person" and theme_label.lower() in SEATS:
        return float(by + 0.97 * bh)  # seated: the feet on the floor, in front of the seat
    return float(by + depth * bh)

