"""The robot co-worker of the dissertation's chapter 2: a physics-simulated tabletop, perception into Table 2.2
states, grounding of commands, a DRM task planner and a discrete-event supervisor (``app/des``)."""
