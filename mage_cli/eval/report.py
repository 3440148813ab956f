"""Evaluation reports: per-query JSONL, a summary JSON (config, planner, git hash, benchmark version), markdown."""

from __future__ import annotations

import json
import platform
import subprocess
from pathlib import Path
from typing import Any

from mage_cli import __version__
from mage_cli.eval.bench import BENCH_VERSION
from mage_cli.hag.io import write_text_atomic
from mage_cli.synth.jsonl import dumps

# Column order per track, as the paper's tables print them.
COLUMNS = {
    "grounding": [("iou", "avg IoU"), ("iou_50", "IoU>=0.5 (paper mAP@0.5)")],
    "open_loop": [("task_completion", "TC (paper)"), ("task_success", "TS (paper)"),
                  ("sim_completion", "TC (sim)"), ("sim_success", "TS (sim)")],
    "closed_loop": [("step_success", "SS (paper)"), ("sim_step_success", "SS (sim)")],
    "sequential": [("task_completion", "TC (sim)"), ("task_success", "TS (sim)")],
}


def git_hash() -> str | None:
    """The checkout's commit, when mage runs from a git clone."""
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5,
                             cwd=Path(__file__).resolve().parent)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return out.stdout.strip() or None


def markdown(track: str, summary: dict[str, dict[str, float]]) -> str:
    """One table: a row per category and the total, the track's metrics as columns (percent)."""
    cols = COLUMNS[track]
    lines = [f"### {track}", "", "| category | n | " + " | ".join(label for _, label in cols) + " |",
             "|---|---:|" + "---:|" * len(cols)]
    for name, row in summary.items():
        label = f"**{name}**" if name == "total" else name
        lines.append(f"| {label} | {int(row['n'])} | " + " | ".join(f"{row[k]:.2f}" for k, _ in cols) + " |")
    return "\n".join(lines) + "\n"


def write_report(out: Path, planner: str, config: dict[str, Any], results: dict[str, tuple[list, dict]]) -> Path:
    """Write records.jsonl per track, summary.json and report.md into `out`; return the summary path."""
    out = Path(out)
    for track, (records, _) in results.items():
        write_text_atomic(out / f"{track}.records.jsonl", "".join(dumps(r) + "\n" for r in records))
    summary = {"planner": planner, "config": config, "benchmark": BENCH_VERSION, "mage": __version__,
               "git": git_hash(), "python": platform.python_version(),
               "tracks": {track: summary for track, (_, summary) in results.items()}}
    write_text_atomic(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    text = f"# mage-bench results: planner `{planner}`\n\n" + "\n".join(markdown(t, s) for t, (_, s) in results.items())
    write_text_atomic(out / "report.md", text)
    return out / "summary.json"
