"""Plot the loss curves of training runs that continue one another (stage one, two, ...) end to end.

    python scripts/plot_losses.py OUT.png RUN [RUN ...]

Each RUN is a `mage train --out` folder; its losses come from RUN/last/trainer_state.json.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv: list[str]) -> int:
    """Draw the runs' per-step losses one after another, with a running mean and stage boundaries."""
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    out, runs = Path(argv[0]), [Path(r) for r in argv[1:]]
    fig, ax = plt.subplots(figsize=(6.5, 3.5), dpi=100)
    start = 0
    for k, run in enumerate(runs):
        losses = json.loads((run / "last" / "trainer_state.json").read_text(encoding="utf-8"))["losses"]
        window = max(1, len(losses) // 40)
        smooth = [sum(losses[max(0, i - window + 1):i + 1]) / len(losses[max(0, i - window + 1):i + 1])
                  for i in range(len(losses))]
        steps = range(start + 1, start + len(losses) + 1)
        ax.plot(steps, losses, color="#bbbbbb", linewidth=0.5)
        ax.plot(steps, smooth, linewidth=1.6, label=f"stage {k + 1}: {run.name} ({len(losses)} steps)")
        if k:
            ax.axvline(start, color="#888888", linewidth=0.8, linestyle=":")
        start += len(losses)
    ax.set_xlabel("optimizer step (all stages)")
    ax.set_ylabel("cross-entropy (answer tokens)")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, metadata={"Software": None})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
