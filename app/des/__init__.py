"""Discrete-event supervisory control (dissertation chapter 2; used by the scene stage of chapter 4).

Model: :class:`Automaton`, a deterministic finite automaton over integer ids with numpy transition
arrays. Operations named after the theory: :func:`accessible`, :func:`coaccessible`, :func:`trim`,
:func:`parallel`, :func:`product`, :func:`is_controllable`, :func:`check_nonblocking`, :func:`supcon`,
:func:`language_included`, :func:`language_equal`, :func:`check_stability`, :func:`lyapunov`.
Execution: :class:`SupervisorRuntime` (current state, control pattern, ``fire``, ``plan``).
Files: :mod:`app.des.io` (JSON, Supremica XML, libFAUDES .gen, Graphviz DOT).
"""

from app.des.automaton import Automaton, DESError, EventRefused
from app.des.ops import (
    ControllabilityResult,
    NonblockingResult,
    StabilityResult,
    accessible,
    check_nonblocking,
    check_stability,
    coaccessible,
    is_controllable,
    is_nonblocking,
    language_equal,
    language_included,
    monolithic_supcon,
    parallel,
    product,
    supcon,
    trim,
)
from app.des.runtime import SupervisorRuntime, lyapunov, shortest_path_to_marked

__all__ = [
    "Automaton",
    "ControllabilityResult",
    "DESError",
    "EventRefused",
    "NonblockingResult",
    "StabilityResult",
    "SupervisorRuntime",
    "accessible",
    "check_nonblocking",
    "check_stability",
    "coaccessible",
    "is_controllable",
    "is_nonblocking",
    "language_equal",
    "language_included",
    "lyapunov",
    "monolithic_supcon",
    "parallel",
    "product",
    "shortest_path_to_marked",
    "supcon",
    "trim",
]
