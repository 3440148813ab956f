"""Dataset statistics in the paper's Table 1 layout, and distribution plots.

A dataset folder holds::

    library/index.jsonl      # one record per appliance instance (mage library generate)
    library/<id>/hag.yaml    # the instance's HAG (boxes are counted from its parts)
    tasks.jsonl              # open-loop task records (plans.jsonl is read when tasks.jsonl is absent)
    closed_loop.jsonl        # closed-loop records
    aux.jsonl                # auxiliary-objective records (optional)

Every instance stands for one manual, so #Manuals counts instances.
"""

from __future__ import annotations

import io
import json
import statistics
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

from mage_cli.errors import DatasetError, MageError
from mage_cli.fileio import read_jsonl, read_yaml, write_bytes_atomic
from mage_cli.synth.dataset import split_for

SPLIT_ORDER = ("train", "validation", "bench")
TOTAL = "total"
ROWS = (("manuals", "#Manuals"), ("pages", "#Pages"), ("parts", "#Parts"), ("boxes", "#Boxes"),
        ("tasks", "#Tasks"), ("mean_steps", "Mean steps"), ("median_steps", "Median steps"),
        ("closed_loop_steps", "#Closed-loop steps"), ("aux", "#Aux samples"))
PLOT_NAMES = ("actions_by_category.png", "part_frequency.png", "plan_lengths.png")


def count_boxes(hag: dict[str, Any]) -> int:
    """Boxes drawn in a HAG document: entries of parts' `boxes` with a `box` (hidden views excluded)."""
    total = 0
    for part in hag.get("parts") or ():
        for entry in (part.get("boxes") or {}).values():
            if isinstance(entry, dict) and entry.get("box") and not entry.get("hidden"):
                total += 1
    return total


class _Group:
    """Running counts of one column (a split, a category or the total)."""

    def __init__(self) -> None:
        self.counts: Counter[str] = Counter()
        self.steps: list[int] = []

    def row(self) -> dict[str, Any]:
        out: dict[str, Any] = {key: self.counts.get(key, 0) for key, _ in ROWS
                               if key not in ("mean_steps", "median_steps")}
        out["mean_steps"] = round(statistics.fmean(self.steps), 2) if self.steps else None
        out["median_steps"] = float(statistics.median(self.steps)) if self.steps else None
        return {key: out[key] for key, _ in ROWS}


def _ordered_splits(names: set[str]) -> list[str]:
    return [s for s in SPLIT_ORDER if s in names] + sorted(names - set(SPLIT_ORDER))


def dataset_stats(root: Path) -> dict[str, Any]:
    """Counts by split and by category, action and part distributions, plan lengths of a dataset folder."""
    root = Path(root)
    index_path = root / "library" / "index.jsonl"
    if not index_path.exists():
        raise DatasetError("no library/index.jsonl in the dataset folder", where=str(root),
                           fix="point at the folder holding library/ (built by `mage library generate`)")
    splits: dict[str, _Group] = defaultdict(_Group)
    categories: dict[str, _Group] = defaultdict(_Group)
    total = _Group()

    def groups(record: dict[str, Any]) -> tuple[_Group, ...]:
        return splits[str(record.get("split", "?"))], categories[str(record.get("category", "?"))], total

    manifest_path = root / "dataset.json"
    seed = None
    if manifest_path.exists():
        seed = json.loads(manifest_path.read_text(encoding="utf-8")).get("config", {}).get("seed")
    for record in read_jsonl(index_path):
        if seed is not None:  # a dataset moves some train appliances to validation; count their manuals there
            record = {**record, "split": split_for(record["id"], record["split"], seed)}
        hag_path = index_path.parent / record["hag"]
        boxes = 0
        if hag_path.exists():
            boxes = count_boxes(read_yaml(hag_path) or {})
        for group in groups(record):
            group.counts.update(manuals=1, pages=int(record.get("pages", 0)), parts=int(record.get("parts", 0)),
                                boxes=boxes)

    tasks_path = root / "tasks.jsonl"
    if not tasks_path.exists() and (root / "plans.jsonl").exists():
        tasks_path = root / "plans.jsonl"
    actions: dict[str, Counter[str]] = defaultdict(Counter)
    part_names: Counter[str] = Counter()
    lengths: Counter[int] = Counter()
    if tasks_path.exists():
        for record in read_jsonl(tasks_path):
            steps = int(record.get("steps", len(record.get("plan", ()))))
            for group in groups(record):
                group.counts["tasks"] += 1
                group.steps.append(steps)
            lengths[steps] += 1
            for action in record.get("plan", ()):
                actions[str(record.get("category", "?"))][action["name"]] += 1
                part = action.get("args", {}).get("part")
                if part is not None:
                    part_names[str(part)] += 1

    disturbances: Counter[str] = Counter()
    closed_path = root / "closed_loop.jsonl"
    if closed_path.exists():
        for record in read_jsonl(closed_path):
            for group in groups(record):
                group.counts["closed_loop_steps"] += 1
            disturbances[record.get("disturbance", {}).get("kind", "?")] += 1

    aux_kinds: Counter[str] = Counter()
    aux_path = root / "aux.jsonl"
    if aux_path.exists():
        for record in read_jsonl(aux_path):
            for group in groups(record):
                group.counts["aux"] += 1
            aux_kinds[str(record.get("kind", "?"))] += 1

    by_split = {name: splits[name].row() for name in _ordered_splits(set(splits))}
    by_split[TOTAL] = total.row()
    return {
        "files": {"index": True, "tasks": tasks_path.exists(), "closed_loop": closed_path.exists(),
                  "aux": aux_path.exists()},
        "splits": by_split,
        "categories": {name: categories[name].row() for name in sorted(categories)},
        "actions": {cat: dict(sorted(counter.items())) for cat, counter in sorted(actions.items())},
        "part_frequency": [[name, n] for name, n in sorted(part_names.items(), key=lambda kv: (-kv[1], kv[0]))],
        "plan_lengths": {str(n): lengths[n] for n in sorted(lengths)},
        "disturbances": dict(sorted(disturbances.items())),
        "aux_kinds": dict(sorted(aux_kinds.items())),
    }


def _cell(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.2f}"
    return f"{value:,}"


def _table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] + ["---:"] * (len(header) - 1)) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def format_table(stats: dict[str, Any]) -> str:
    """Markdown: the Table 1 rows by split (columns), then one row per category."""
    columns = list(stats["splits"])
    first = _table([""] + columns,
                   [[label] + [_cell(stats["splits"][c][key]) for c in columns] for key, label in ROWS])
    cats = stats["categories"]
    second = _table(["Category"] + [label for _, label in ROWS],
                    [[name] + [_cell(cats[name][key]) for key, _ in ROWS] for name in cats])
    return f"{first}\n\n{second}\n"


def _figure(width: float, height: float) -> Any:
    try:
        from matplotlib.figure import Figure
    except ImportError:
        raise MageError("plots need matplotlib, which is not installed",
                        fix="pip install matplotlib, or leave out --plots") from None
    return Figure(figsize=(width, height), dpi=100, layout="constrained")


def _save(fig: Any, path: Path) -> Path:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    write_bytes_atomic(path, buffer.getvalue())
    return path


def write_plots(stats: dict[str, Any], out_dir: Path) -> list[Path]:
    """PNG plots of `dataset_stats` output: actions per category, part-name long tail, plan lengths.

    Byte-identical for the same statistics (no dates or software versions in the files).
    """
    out_dir = Path(out_dir)
    written = []

    actions: dict[str, dict[str, int]] = stats["actions"]
    cats = list(actions)
    names = sorted({name for counter in actions.values() for name in counter})
    fig = _figure(max(6.0, 0.5 * len(cats) + 3), 5)
    ax = fig.add_subplot()
    colours = _colours(len(names))
    bottoms = [0] * len(cats)
    for name, colour in zip(names, colours):
        heights = [actions[c].get(name, 0) for c in cats]
        ax.bar(range(len(cats)), heights, bottom=bottoms, label=name, color=colour)
        bottoms = [b + h for b, h in zip(bottoms, heights)]
    ax.set_xticks(range(len(cats)), cats, rotation=60, ha="right")
    ax.set_ylabel("actions in plans")
    ax.set_title("Action distribution per category")
    if names:
        ax.legend(fontsize="small", ncols=2)
    written.append(_save(fig, out_dir / PLOT_NAMES[0]))

    freq = stats["part_frequency"]
    fig = _figure(8, 4)
    ax = fig.add_subplot()
    counts = [n for _, n in freq]
    ax.bar(range(1, len(counts) + 1), counts, width=0.85, color="#4c72b0")
    if counts:
        ax.set_yscale("log")
    if 0 < len(freq) <= 40:
        ax.set_xticks(range(1, len(freq) + 1), [name for name, _ in freq], rotation=70, ha="right",
                      fontsize="small")
    ax.set_xlabel("part names, by frequency rank")
    ax.set_ylabel("occurrences in plans")
    ax.set_title(f"Part frequency ({len(counts)} distinct part names)")
    written.append(_save(fig, out_dir / PLOT_NAMES[1]))

    lengths = {int(k): v for k, v in stats["plan_lengths"].items()}
    fig = _figure(6, 4)
    ax = fig.add_subplot()
    ax.bar(list(lengths), list(lengths.values()), width=0.9, color="#55a868")
    ax.set_xlabel("plan length (steps)")
    ax.set_ylabel("tasks")
    ax.set_title("Plan length histogram")
    written.append(_save(fig, out_dir / PLOT_NAMES[2]))
    return written


def _colours(n: int) -> list[Any]:
    from matplotlib import colormaps

    cmap = colormaps["tab20"]
    return [cmap(i % 20) for i in range(n)]
