"""Imported once by the fork server that starts the workcell sessions' physics processes
(:mod:`app.api.workcell_process`): what every session needs and would otherwise load for itself, each time —
the workcell's modules and pybullet (about 5 s of imports), the language model (about 1 s) and the synthesised
robot supervisor (SupCon, about 0.3 s). A session's process is forked from it with all of that in memory, shared
copy-on-write. Nothing here opens a physics client: pybullet connections are not to be forked.

A failure here must not stop the fork server (it would take every session with it, with no message): the error
is logged, and each session then loads for itself and reports the real error as its own."""

import logging

try:
    from app.api.workcell_runner import SessionRunner  # noqa: F401 - imported for the fork server's memory
    from app.language.nlp import load_nlp
    from app.workcell.controller import robot_supervisor

    load_nlp()
    robot_supervisor()
except Exception:  # noqa: BLE001 - see the module docstring
    logging.getLogger("sketchbot.workcell").exception("preloading the workcell for its sessions failed")
