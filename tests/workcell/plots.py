"""The V(k) plot the workcell tests keep in tests/artifacts/workcell (eq. 2.9 after every subtask)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path


def plot_v(v: Sequence[float], path: Path, title: str, *, phase_one: int = 0, xlabel: str = "subtask k") -> None:
    """V(k) against k, a dashed line where phase II starts when the plan unstacked first (``phase_one`` > 0)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    fig, ax = plt.subplots(figsize=(5, 3.2), dpi=100)
    ax.plot(range(len(v)), v, marker="o")
    if phase_one:
        ax.axvline(phase_one, color="grey", linestyle="--", linewidth=1)
        ax.text(phase_one + 0.1, max(v) * 0.95, "phase II", color="grey")
    ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    ax.set_xlabel(xlabel)
    ax.set_ylabel("V(k) = ||DRM_goal - DRM_temp||²")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
