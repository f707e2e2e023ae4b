"""Slip detection and slip velocity from tactile arrays (chapter 5 of the dissertation).

:mod:`app.tactile.slip` holds the algorithms (eq. 5.1-5.6 and the baselines), :mod:`app.tactile.recording`
reads and writes recordings, :mod:`app.tactile.plots` draws Fig. 5.6-5.17-like plots. Pure numpy/scipy: this
package never imports the workcell, the API or the CLI.
"""

from app.tactile.slip import (
    SlipParams,
    SlipTrack,
    StreamingDetector,
    correlation_coefficient,
    detect,
    detect_force_change,
    detect_optical_flow,
    detect_with,
    estimate_noise,
    first_frequency_component,
)

__all__ = [
    "SlipParams",
    "SlipTrack",
    "StreamingDetector",
    "correlation_coefficient",
    "detect",
    "detect_force_change",
    "detect_optical_flow",
    "detect_with",
    "estimate_noise",
    "first_frequency_component",
]
