"""The paper's real-robot table, in simulation: bench appliances, a few tasks each, closed-loop episodes
of the Panda for each planner and noise level; completion and success per appliance, and attempts and
success per primitive kind.

Episodes are independent work items (run through an executor, `--jobs N`), each appended to
`episodes.jsonl` as it finishes, so a killed run resumes where it stopped.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

from mage_cli.fileio import json_line, read_jsonl, write_text_atomic

TABLE_CATEGORIES = ("microwave", "air_fryer", "rice_cooker", "coffee_machine", "toaster", "blender")


@dataclass(frozen=True)
class TableItem:
    """One episode of the table: which bench appliance and task, which planner, which noise."""

    bench: str
    appliance: str
    task_id: str
    planner: str
    options: tuple[tuple[str, Any], ...]
    noise: str
    seed: int

    @property
    def key(self) -> str:
        """What identifies the episode in episodes.jsonl."""
        return f"{self.appliance}|{self.task_id}|{self.planner}|{self.noise}|{self.seed}"


def table_items(bench: Any, planners: list[tuple[str, dict[str, Any]]], noises: list[str], tasks: int,
                seed: int, categories: Iterable[str] = TABLE_CATEGORIES) -> list[TableItem]:
    """The first bench appliance of each category, its first `tasks` tasks, every planner x noise."""
    items = []
    for category in categories:
        appliance = next((a for a in sorted(bench.hags) if bench.hags[a].category == category), None)
        if appliance is None:
            continue
        ids = [t["id"] for t in bench.tasks if t["appliance"] == appliance][:tasks]
        for name, options in planners:
            for noise in noises:
                items += [TableItem(str(bench.root), appliance, tid, name, tuple(sorted(options.items())), noise, seed)
                          for tid in ids]
    return items


_PLANNERS: dict[tuple, Any] = {}


def run_item(item: TableItem) -> dict[str, Any]:
    """One episode (a worker's job): its record, without images or GIF."""
    from mage_cli.eval.planners import get_planner
    from mage_cli.robot.episode import EpisodeConfig, run_episode
    from mage_cli.robot.noise import noise_level

    bench = _bench(item.bench)
    key = (item.planner, item.options)
    if key not in _PLANNERS:
        _PLANNERS[key] = get_planner(item.planner, **dict(item.options))
    task = next(t for t in bench.tasks if t["id"] == item.task_id)
    config = EpisodeConfig(noise=noise_level(item.noise), noise_name=item.noise, seed=item.seed, frame_every=0)
    episode = run_episode(bench.hags[item.appliance], task, _PLANNERS[key], config)
    return {"key": item.key, **episode.record, "planner": item.planner,
            "results": [{"primitive": r.kind, "ok": r.ok, "failure": r.failure} for r in episode.results]}


_BENCHES: dict[str, Any] = {}


def _bench(root: str) -> Any:
    from mage_cli.eval.bench import load_bench

    if root not in _BENCHES:
        _BENCHES[root] = load_bench(Path(root), check=False)
    return _BENCHES[root]


def run_table(items: list[TableItem], out: Path, mapper: Callable[..., Iterable[dict[str, Any]]],
              progress: Callable[[int, int], None] | None = None) -> list[dict[str, Any]]:
    """Run the items not yet in OUT/episodes.jsonl (appending each as it finishes); all records."""
    out.mkdir(parents=True, exist_ok=True)
    path = out / "episodes.jsonl"
    done = {r["key"]: r for r in read_jsonl(path)} if path.exists() else {}
    todo = [i for i in items if i.key not in done]
    with path.open("a", encoding="utf-8") as sink:
        for k, record in enumerate(mapper(run_item, todo), 1):
            sink.write(json_line(record) + "\n")
            sink.flush()
            done[record["key"]] = record
            if progress is not None:
                progress(len(items) - len(todo) + k, len(items))
    return [done[i.key] for i in items if i.key in done]


def summarize(records: list[dict[str, Any]]) -> dict[str, Any]:
    """Completion and success per appliance x planner x noise, and per primitive kind x planner x noise."""
    cells: dict[tuple[str, str, str], list[dict[str, Any]]] = {}
    prims: dict[tuple[str, str, str], list[int]] = {}
    for r in records:
        cells.setdefault((r["appliance"], r["planner"], r["noise"]["level"]), []).append(r)
        for step in r["results"]:
            c = prims.setdefault((step["primitive"], r["planner"], r["noise"]["level"]), [0, 0])
            c[0] += 1
            c[1] += int(step["ok"])
    return {
        "episodes": [{"appliance": a, "planner": pl, "noise": n, "episodes": len(rs),
                      "success": round(sum(r["success"] for r in rs) / len(rs), 4),
                      "completion": round(sum(r["completion"] for r in rs) / len(rs), 4)}
                     for (a, pl, n), rs in sorted(cells.items())],
        "primitives": [{"primitive": k, "planner": pl, "noise": n, "attempts": c[0],
                        "success": round(c[1] / c[0], 4) if c[0] else 0.0}
                       for (k, pl, n), c in sorted(prims.items())],
    }


def markdown(summary: dict[str, Any]) -> str:
    """The two tables as Markdown."""
    columns = sorted({(e["planner"], e["noise"]) for e in summary["episodes"]})
    head = "| appliance | " + " | ".join(f"{p} noise {n}: completion / success" for p, n in columns) + " |"
    lines = [head, "|---|" + "---:|" * len(columns)]
    by = {(e["appliance"], e["planner"], e["noise"]): e for e in summary["episodes"]}
    apps = sorted({e["appliance"] for e in summary["episodes"]})
    for a in apps + ["all"]:
        cells = []
        for p, n in columns:
            rows = [e for e in summary["episodes"] if e["planner"] == p and e["noise"] == n and a in ("all", e["appliance"])]
            eps = sum(e["episodes"] for e in rows)
            comp = sum(e["completion"] * e["episodes"] for e in rows) / eps if eps else 0.0
            succ = sum(e["success"] * e["episodes"] for e in rows) / eps if eps else 0.0
            cells.append(f"{comp:.0%} / {succ:.0%}" if (a == "all" or (a, p, n) in by) else "-")
        lines.append(f"| {a} | " + " | ".join(cells) + " |")
    lines += ["", "| primitive | " + " | ".join(f"{p} noise {n}: attempts, success" for p, n in columns) + " |",
              "|---|" + "---:|" * len(columns)]
    kinds = sorted({e["primitive"] for e in summary["primitives"]})
    pb = {(e["primitive"], e["planner"], e["noise"]): e for e in summary["primitives"]}
    for k in kinds:
        cells = [f"{pb[(k, p, n)]['attempts']}, {pb[(k, p, n)]['success']:.0%}" if (k, p, n) in pb else "-"
                 for p, n in columns]
        lines.append(f"| {k} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_summary(out: Path, summary: dict[str, Any]) -> str:
    """summary.json and table.md in OUT; the Markdown."""
    text = markdown(summary)
    write_text_atomic(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    write_text_atomic(out / "table.md", text)
    return text
