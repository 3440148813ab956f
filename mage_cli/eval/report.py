"""Evaluation reports: per-query JSONL, a summary JSON (config, planner, git hash, benchmark version,
figures), markdown in the layout of the paper's Tables 2 and 3 (categories as columns, `a/b` cells),
a per-category detail table, PNG bar charts, and side-by-side comparisons of runs."""

from __future__ import annotations

import io
import json
import platform
import subprocess
from pathlib import Path
from typing import Any, Sequence

from mage_cli import __version__
from mage_cli.errors import MageError
from mage_cli.eval.bench import BENCH_VERSION
from mage_cli.fileio import write_bytes_atomic, write_json, write_jsonl, write_text_atomic
from mage_cli.library.registry import BENCHMARK_CATEGORIES

# Column order per track for the detail table.
# The paper metrics follow the authors' rules; `*_strict` is mage's own reading of the same answers, and
# `n_left_out` counts grounding queries the authors' rules leave out of the paper averages (a count, not percent).
COLUMNS = {
    "grounding": [("iou", "avg IoU"), ("iou_50", "IoU>=0.5 (paper mAP@0.5)"), ("n_left_out", "left out (paper rule)"),
                  ("map_50", "mAP@0.5 (ranked AP)"), ("iou_strict", "avg IoU (mage strict)"),
                  ("iou_50_strict", "IoU>=0.5 (mage strict)")],
    "open_loop": [("task_completion", "TC (paper)"), ("task_success", "TS (paper)"),
                  ("sim_completion", "TC (sim)"), ("sim_success", "TS (sim)"),
                  ("task_completion_strict", "TC (mage strict)"), ("task_success_strict", "TS (mage strict)")],
    "closed_loop": [("step_success", "SS (paper)"), ("sim_step_success", "SS (sim)"),
                    ("step_success_strict", "SS (mage strict)")],
    "sequential": [("task_completion", "TC (sim)"), ("task_success", "TS (sim)")],
}

# The paper's tables: a title per track and rows of metrics printed together as `a/b` in one cell.
LAYOUT: dict[str, tuple[str, list[tuple[str, tuple[str, ...]]]]] = {
    "grounding": ("Appliance part grounding", [("avg IoU / IoU>=0.5 (paper \"mAP@0.5\")", ("iou", "iou_50")),
                                               ("mAP@0.5 (ranked AP)", ("map_50",))]),
    "open_loop": ("Open-loop manipulation planning", [("TC / TS (paper, string match)", ("task_completion", "task_success")),
                                                      ("TC / TS (simulator state)", ("sim_completion", "sim_success"))]),
    "closed_loop": ("Closed-loop planning adjustment", [("step success (paper rule)", ("step_success",)),
                                                        ("step success (simulator)", ("sim_step_success",))]),
    "sequential": ("Sequential planning and adjustment", [("TC / TS (simulator state)", ("task_completion", "task_success"))]),
}

TITLES = {"grounding": "part grounding", "open_loop": "open-loop planning", "closed_loop": "closed-loop adjustment",
          "sequential": "sequential planning + adjustment"}


class ReportError(MageError):
    """A summary to compare cannot be read."""


def git_hash() -> str | None:
    """The checkout's commit, when mage runs from a git clone."""
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5,
                             cwd=Path(__file__).resolve().parent)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return out.stdout.strip() or None


def git_dirty() -> bool | None:
    """Whether tracked files differ from that commit (None outside a git clone)."""
    try:
        out = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True,
                             timeout=10, cwd=Path(__file__).resolve().parent)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return bool(out.stdout.strip()) if out.returncode == 0 else None


def category_order(names: Sequence[str]) -> list[str]:
    """Categories in the paper's table order (others after, alphabetically), without `total`."""
    rank = {c: i for i, c in enumerate(BENCHMARK_CATEGORIES)}
    return sorted((n for n in names if n != "total"), key=lambda c: (rank.get(c, len(rank)), c))


def _cell(row: dict[str, float] | None, keys: tuple[str, ...]) -> str:
    if row is None or any(k not in row for k in keys):
        return "-"
    return "/".join(f"{row[k]:.2f}" for k in keys)


def paper_table(track: str, runs: Sequence[tuple[str, dict[str, dict[str, float]]]]) -> str:
    """The paper's layout for one track: a row per (run, metric pair), categories and Total as columns."""
    title, rows = LAYOUT.get(track, (track, [(label, (key,)) for key, label in COLUMNS.get(track, [])]))
    cats = category_order({c for _, summary in runs for c in summary})
    lines = [f"### {title} ({track})", "",
             "| run | metric | " + " | ".join(cats) + " | **Total** |", "|---|---|" + "---:|" * (len(cats) + 1)]
    for label, summary in runs:
        for metric, keys in rows:
            cells = [_cell(summary.get(c), keys) for c in cats] + [f"**{_cell(summary.get('total'), keys)}**"]
            lines.append(f"| {label} | {metric} | " + " | ".join(cells) + " |")
    counts = [str(int(runs[0][1][c]["n"])) if c in runs[0][1] else "-" for c in cats] if runs else []
    if runs and "total" in runs[0][1]:
        lines.append("| | queries | " + " | ".join(counts) + f" | {int(runs[0][1]['total']['n'])} |")
    return "\n".join(lines) + "\n"


def markdown(track: str, summary: dict[str, dict[str, float]]) -> str:
    """The detail table: a row per category and the total, the track's metrics as columns (percent)."""
    cols = [(k, label) for k, label in COLUMNS.get(track, []) if any(k in row for row in summary.values())]
    if not cols:
        cols = [(k, k) for k in next(iter(summary.values()), {}) if k != "n"]
    lines = [f"#### {track}: per category", "", "| category | n | " + " | ".join(label for _, label in cols) + " |",
             "|---|---:|" + "---:|" * len(cols)]
    for name in [*category_order(list(summary)), "total"]:
        if name not in summary:
            continue
        row = summary[name]
        label = f"**{name}**" if name == "total" else name
        lines.append(f"| {label} | {int(row['n'])} | " + " | ".join(
            ("-" if k not in row else str(row[k]) if k.startswith("n_") else f"{row[k]:.2f}") for k, _ in cols) + " |")
    return "\n".join(lines) + "\n"


def bar_chart(track: str, runs: Sequence[tuple[str, dict[str, dict[str, float]]]]) -> bytes | None:
    """A PNG bar chart of one track (a bar per run and metric, categories and Total along x), or None
    when matplotlib is not installed."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    cats = [*category_order({c for _, s in runs for c in s}), "total"]
    keys = [k for k, _ in COLUMNS.get(track, [])  # counts (n_*) are not percent: no bars for them
            if not k.startswith("n_") and any(k in s.get("total", {}) for _, s in runs)]
    labels = dict(COLUMNS.get(track, []))
    series = [(f"{run}: {labels.get(k, k)}" if len(runs) > 1 else labels.get(k, k), [s.get(c, {}).get(k, 0.0) for c in cats])
              for run, s in runs for k in keys]
    fig, ax = plt.subplots(figsize=(12.0 if len(series) <= 4 else 16.0, 4.2), dpi=100)
    width = 0.8 / max(1, len(series))
    for k, (label, values) in enumerate(series):
        ax.bar([i + (k - (len(series) - 1) / 2) * width for i in range(len(cats))], values, width, label=label)
    ax.set_xticks(range(len(cats)))
    ax.set_xticklabels([c.replace("_", " ") for c in cats], rotation=40, ha="right", fontsize=8)
    ax.set_ylim(0, 105)
    ax.set_ylabel("percent")
    ax.set_title(f"mage-bench: {TITLES.get(track, track)}")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def write_charts(out: Path, runs: Sequence[tuple[str, dict[str, dict[str, dict[str, float]]]]],
                 prefix: str = "") -> list[Path]:
    """One PNG per track under out/charts/ (atomically); empty when matplotlib is missing."""
    written = []
    tracks = list(dict.fromkeys(t for _, summary in runs for t in summary))
    for track in tracks:
        data = bar_chart(track, [(label, s[track]) for label, s in runs if track in s])
        if data is None:
            return []
        path = Path(out) / "charts" / f"{prefix}{track}.png"
        write_bytes_atomic(path, data)
        written.append(path)
    return written


def report_text(planner: str, results: dict[str, dict[str, dict[str, float]]]) -> str:
    """report.md: the paper-layout table and the detail table of every track."""
    parts = [f"# mage-bench results: planner `{planner}`\n"]
    for track, summary in results.items():
        parts.append(paper_table(track, [(planner, summary)]))
        parts.append(markdown(track, summary))
    return "\n".join(parts)


def write_report(out: Path, planner: str, config: dict[str, Any], results: dict[str, tuple[list, dict]],
                 benchmark: str = BENCH_VERSION) -> Path:
    """Write records.jsonl per track, summary.json, report.md and charts/ into `out`; return the summary path.
    `benchmark` is the mage-bench version the run was scored on."""
    out = Path(out)
    for track, (records, _) in results.items():
        write_jsonl(out / f"{track}.records.jsonl", records)
    summaries = {track: summary for track, (_, summary) in results.items()}
    summary = {"planner": planner, "config": config, "benchmark": benchmark, "mage": __version__,
               "git": git_hash(), "git_dirty": git_dirty(), "python": platform.python_version(), "machine": platform.machine(),
               "figures": {track: s.get("total", {}) for track, s in summaries.items()}, "tracks": summaries}
    write_json(out / "summary.json", summary)
    write_text_atomic(out / "report.md", report_text(planner, summaries))
    write_charts(out, [(planner, summaries)])
    return out / "summary.json"


def read_summary(path: Path) -> dict[str, Any]:
    """A summary.json (or the summary.json inside an eval --out folder)."""
    path = Path(path)
    if path.is_dir():
        path = path / "summary.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ReportError("no such summary", where=str(path), fix="pass the summary.json of a `mage eval --out` run") from None
    except UnicodeDecodeError:
        raise ReportError("not UTF-8 text", where=str(path), fix="pass a summary.json written by `mage eval`") from None
    except json.JSONDecodeError as err:
        raise ReportError(f"not JSON ({err.msg})", where=str(path), fix="pass a summary.json written by `mage eval`") from None
    if not isinstance(data, dict) or "tracks" not in data:
        raise ReportError("not a mage eval summary (no `tracks`)", where=str(path), fix="pass a summary.json written by `mage eval`")
    return data


def run_labels(summaries: Sequence[dict[str, Any]], paths: Sequence[Path]) -> list[str]:
    """A short label per run: the planner name, with the folder name when planners repeat."""
    planners = [str(s.get("planner", "?")) for s in summaries]
    return [p if planners.count(p) == 1 else f"{p} ({Path(path).parent.name if Path(path).suffix else Path(path).name})"
            for p, path in zip(planners, paths)]


def compare_text(summaries: Sequence[dict[str, Any]], labels: Sequence[str]) -> str:
    """Runs side by side in the paper's layout, and the change of each total from the first run to the others."""
    tracks = list(dict.fromkeys(t for s in summaries for t in s["tracks"]))
    parts = ["# mage-bench comparison: " + " vs ".join(f"`{label}`" for label in labels) + "\n"]
    for s, label in zip(summaries, labels):
        if s.get("benchmark") != summaries[0].get("benchmark"):
            parts.append(f"> note: `{label}` was scored on {s.get('benchmark')}, the first run on "
                         f"{summaries[0].get('benchmark')}\n")
    for track in tracks:
        runs = [(label, s["tracks"][track]) for s, label in zip(summaries, labels) if track in s["tracks"]]
        parts.append(paper_table(track, runs))
    lines = ["### Totals", "", "| track | metric | " + " | ".join(labels) +
             "".join(f" | {label} - {labels[0]}" for label in labels[1:]) + " |",
             "|---|---|" + "---:|" * (2 * len(labels) - 1)]
    for track in tracks:
        for key, name in COLUMNS.get(track, []):
            values = [s["tracks"].get(track, {}).get("total", {}).get(key) for s in summaries]
            if all(v is None for v in values):
                continue
            cells = ["-" if v is None else f"{v:.2f}" for v in values]
            deltas = ["-" if v is None or values[0] is None else f"{v - values[0]:+.2f}" for v in values[1:]]
            lines.append(f"| {track} | {name} | " + " | ".join(cells + deltas) + " |")
    parts.append("\n".join(lines) + "\n")
    return "\n".join(parts)
