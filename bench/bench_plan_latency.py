"""Plan latency of a checkpoint on this machine: median and p95 seconds per open-loop plan and per
next action, over mage-bench tasks spread across the categories, for each decoding constraint.

    python bench/bench_plan_latency.py --model runs/tiny-main --bench build/mage-bench --tasks 60
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from pathlib import Path

from mage_cli.eval.bench import load_bench
from mage_cli.eval.planners import PlanQuery, StepQuery
from mage_cli.hag.manual import read_page_texts
from mage_cli.train.planner import HFPlanner


def _p95(values: list[float]) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(0.95 * (len(ordered) - 1))))]


def main() -> None:
    """Time plan() and next_action() per task; print one line per constraint."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True, type=Path)
    parser.add_argument("--bench", default=Path("build/mage-bench"), type=Path)
    parser.add_argument("--tasks", default=60, type=int)
    parser.add_argument("--threads", default=2, type=int)
    parser.add_argument("--constraints", default="none,grammar,state")
    args = parser.parse_args()
    bench = load_bench(args.bench)
    tasks = [bench.tasks[k * len(bench.tasks) // args.tasks] for k in range(args.tasks)]
    print(f"machine: {platform.machine()}, {args.threads} threads, model {args.model}, {len(tasks)} tasks")
    pages = {a: read_page_texts(hag, bench.root / "manuals" / a) for a, hag in bench.hags.items()}
    for constrain in args.constraints.split(","):
        planner = HFPlanner(str(args.model), constrain=constrain, threads=args.threads, monitor=False)  # time the model, not the monitoring shortcut
        plans, steps, lines = [], [], []
        for task in tasks:
            hag = bench.hags[task["appliance"]]
            query = PlanQuery(hag=hag, instruction=task["instruction"], manual_pages=pages[hag.id],
                              initial=task["initial"])
            tick = time.perf_counter()
            text = planner.plan(query)
            plans.append(time.perf_counter() - tick)
            lines.append(len([line for line in text.splitlines() if line.strip()]))
            step = StepQuery(hag=hag, instruction=task["instruction"], reference_plan=task["plan_text"], history=(),
                             manual_pages=pages[hag.id], initial=task["initial"], state=task["initial"])
            tick = time.perf_counter()
            planner.next_action(step)
            steps.append(time.perf_counter() - tick)
        print(f"{constrain:8s} plan: median {statistics.median(plans):.3f} s, p95 {_p95(plans):.3f} s "
              f"({statistics.mean(lines):.1f} lines); next action: median {statistics.median(steps):.3f} s, "
              f"p95 {_p95(steps):.3f} s")


if __name__ == "__main__":
    main()
