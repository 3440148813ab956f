"""Plan time for numeric goals on the hand-written HAG v2 panels: p50 and p95 seconds per plan.

For each `examples/hag_v2/*.yaml`, random tasks (seeded): a start reached by a few random presses from
the initial state, and a goal of one or two numeric variables at a random value of their range (an
exact value or a range), with `status=running` in half of them. Each task is planned twice: on a fresh
simulator (cold: the planner's tables built on the way) and on one kept across tasks (warm). Figures
only; nothing here asserts a time.

    python bench/bench_plan_v2.py --tasks 100 --seed 0
"""

from __future__ import annotations

import argparse
import platform
import random
import statistics
import time
from pathlib import Path
from typing import Any

from mage_cli.errors import SearchLimitError
from mage_cli.hag.io import load_hag
from mage_cli.hag.model import Hag
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.search import shortest_plan

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "hag_v2"


def _p(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q * (len(ordered) - 1))))]


def _tasks(hag: Hag, sim: Simulator, rng: random.Random, count: int) -> list[tuple[tuple, dict[str, Any]]]:
    numerics = sorted(hag.numerics)
    out = []
    for _ in range(count):
        start = sim.random_steps(rng, rng.randrange(0, 6))
        goal: dict[str, Any] = {}
        for comp in rng.sample(numerics, k=min(len(numerics), rng.choice((1, 2)))):
            spec = hag.numerics[comp]
            grid = list(spec.grid())
            value = rng.choice(grid)
            goal[comp] = value if rng.random() < 0.7 else {"ge": value, "le": min(spec.max, value + 5 * spec.step)}
        if "status" in sim.index and rng.random() < 0.5:
            goal["status"] = "running"
        out.append((start, goal))
    return out


def main() -> None:
    """Print one line per example: tasks, plan time p50/p95/max cold and warm, presses and lines."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default=100, type=int)
    parser.add_argument("--seed", default=0, type=int)
    parser.add_argument("--examples", default=EXAMPLES, type=Path)
    parser.add_argument("--max-expansions", default=20_000, type=int,
                        help="search budget per plan; a task over it is counted as 'over budget', not timed")
    args = parser.parse_args()
    print(f"machine: {platform.machine()} {platform.python_implementation()} {platform.python_version()}, "
          f"{args.tasks} tasks per panel, seed {args.seed}")
    for path in sorted(args.examples.glob("*.yaml")):
        hag = load_hag(path)
        rng = random.Random(f"{args.seed}:{hag.id}")
        warm_sim = Simulator(hag)
        tasks = _tasks(hag, warm_sim, rng, args.tasks)
        cold, warm, press_counts, lines, unreachable, over = [], [], [], [], 0, 0
        for start, goal in tasks:
            tick = time.perf_counter()
            try:
                plan = shortest_plan(Simulator(hag), start, goal, max_expansions=args.max_expansions)
            except SearchLimitError as err:
                if "unreachable" in err.message:
                    unreachable += 1
                else:
                    over += 1
                continue
            cold.append(time.perf_counter() - tick)
            tick = time.perf_counter()
            again = shortest_plan(warm_sim, start, goal, max_expansions=args.max_expansions)
            warm.append(time.perf_counter() - tick)
            assert again == plan  # deterministic whatever is cached
            press_counts.append(sum(presses(a) for a in plan))
            lines.append(len(plan))
        if not cold:
            print(f"{hag.id}: no reachable task")
            continue
        print(f"{hag.id} ({len(path.read_text(encoding='utf-8').splitlines())} lines): {len(cold)} plans, "
              f"{unreachable} unreachable, {over} over budget; cold p50 {_p(cold, .5) * 1e3:.1f} ms, p95 {_p(cold, .95) * 1e3:.1f} ms, "
              f"max {max(cold) * 1e3:.1f} ms; warm p50 {_p(warm, .5) * 1e3:.1f} ms, p95 {_p(warm, .95) * 1e3:.1f} ms; "
              f"{statistics.mean(press_counts):.1f} presses in {statistics.mean(lines):.1f} lines per plan")


if __name__ == "__main__":
    main()
