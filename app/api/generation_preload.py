"""Imported once by the fork server (:mod:`app.api.forkserver`) for the generation workers
(:mod:`app.api.generation`): the drawing stages' modules, the default language model, the pen-path solver and the
spatial priors, which every worker would otherwise load for itself (about 3 s). A worker still builds its own
pipeline from the settings (library, verified library) and warms it up; what was preloaded is then already there.

A failure here must not stop the fork server: it is logged, and each worker loads for itself and reports the
real error as its own."""

import logging

try:
    from app import pipeline  # noqa: F401 - imported for the fork server's memory
    from app.language.nlp import load_nlp
    from app.layout.priors import SpatialPriors
    from app.motion.paths.matching import load_solvers

    load_nlp()
    load_solvers()
    SpatialPriors.default()
except Exception:  # noqa: BLE001 - see the module docstring
    logging.getLogger("sketchbot.generation").exception("preloading the drawing stages for the workers failed")
