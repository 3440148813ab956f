"""Plan time for numeric goals on the hand-written HAG v2 panels: p50 and p95 seconds per plan.

For each `examples/hag_v2/*.yaml`, random tasks (seeded): a start reached by a few random presses from
the initial state, and a goal of one or two numeric variables at a random value of their range (an
exact value or a range), with `status=running` in half of them. Each task is planned twice: on a fresh
simulator (cold: the planner's tables built on the way) and on one kept across tasks (warm).

Then the task file (`bench/devset_tasks.yaml`, when it exists): a list of `{hag, goal, expect, why}`, goal
items being `mage plan --goal` clauses and `expect` the verdict (plan | unreachable). Per HAG: its lines of
YAML, plan p50/p95 and the slowest `unreachable` verdict (cold: a fresh simulator per task), and whether
every verdict matched `expect` (a miss is listed). Figures only; nothing here asserts a time.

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

import yaml

from mage_cli.errors import GoalUnreachableError, PlanBudgetError, SearchLimitError
from mage_cli.hag.io import load_hag
from mage_cli.hag.model import Hag
from mage_cli.plan.goal import parse_goal
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.goal_search import plan_for_goal
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.search import shortest_plan

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples" / "hag_v2"
TASK_FILE = ROOT / "bench" / "devset_tasks.yaml"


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


def _verdict(hag: Hag, goal_text: list[str], max_states: int, time_limit: float) -> tuple[str, float, str]:
    """Plan one task on a fresh simulator: (verdict, seconds, detail)."""
    tick = time.perf_counter()
    sim = Simulator(hag)
    goal = parse_goal(sim, goal_text)  # as `mage plan --goal` reads it: orderings and alternatives too
    try:
        plan = plan_for_goal(sim, sim.initial_state(), goal, max_expansions=max_states, time_limit=time_limit)
    except GoalUnreachableError as err:
        return "unreachable", time.perf_counter() - tick, f"{err.condition}: {err.why}"
    except PlanBudgetError as err:
        return "unknown", time.perf_counter() - tick, f"{err.budget} budget, {err.states} states"
    return "plan", time.perf_counter() - tick, f"{sum(presses(a) for a in plan)} presses"


def _task_file(path: Path, max_states: int, time_limit: float) -> None:
    """One line per HAG of the task file: lines of YAML, plan p50/p95, slowest unreachable verdict, matches."""
    tasks = yaml.safe_load(path.read_text(encoding="utf-8")) or []
    by_hag: dict[str, list[dict[str, Any]]] = {}
    for task in tasks:
        by_hag.setdefault(task["hag"], []).append(task)
    print(f"task file {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}: {len(tasks)} tasks, "
          f"budget {max_states} states / {time_limit:g} s each")
    for hag_path, group in sorted(by_hag.items()):
        file = ROOT / hag_path
        hag = load_hag(file)
        plans, proofs, misses, unknown = [], [], [], 0
        for task in group:
            verdict, seconds, detail = _verdict(hag, list(task["goal"]), max_states, time_limit)
            (plans if verdict == "plan" else proofs if verdict == "unreachable" else []).append(seconds)
            unknown += verdict == "unknown"
            if verdict != task["expect"]:
                misses.append(f"{task['goal']}: expected {task['expect']}, got {verdict} ({detail})")
        lines = len(file.read_text(encoding="utf-8").splitlines())
        plan_text = (f"plan p50 {_p(plans, .5) * 1e3:.1f} ms, p95 {_p(plans, .95) * 1e3:.1f} ms ({len(plans)})"
                     if plans else "no plan")
        proof_text = f"unreachable max {max(proofs) * 1e3:.1f} ms ({len(proofs)})" if proofs else "no unreachable"
        print(f"  {hag.id} ({lines} lines): {len(group)} tasks; {plan_text}; {proof_text}; {unknown} unknown; "
              f"verdicts {'all match' if not misses else f'{len(misses)} MISMATCH'}")
        for miss in misses:
            print(f"    mismatch: {miss}")


def main() -> None:
    """Print one line per example: tasks, plan time p50/p95/max cold and warm, presses and lines; then the
    task file's verdicts per HAG."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default=100, type=int)
    parser.add_argument("--seed", default=0, type=int)
    parser.add_argument("--examples", default=EXAMPLES, type=Path)
    parser.add_argument("--max-expansions", default=20_000, type=int,
                        help="search budget per plan; a task over it is counted as 'over budget', not timed")
    parser.add_argument("--task-file", default=TASK_FILE, type=Path, help="tasks with expected verdicts (skipped if absent)")
    parser.add_argument("--time-limit", default=10.0, type=float, help="seconds per task of the task file")
    args = parser.parse_args()
    print(f"machine: {platform.machine()} {platform.python_implementation()} {platform.python_version()}, "
          f"{args.tasks} tasks per panel, seed {args.seed}")
    for path in sorted(args.examples.glob("*.yaml")) if args.tasks else ():
        hag = load_hag(path)
        rng = random.Random(f"{args.seed}:{hag.id}")
        warm_sim = Simulator(hag)
        tasks = _tasks(hag, warm_sim, rng, args.tasks)
        cold, warm, press_counts, lines, proofs, over = [], [], [], [], [], 0
        for start, goal in tasks:
            tick = time.perf_counter()
            try:
                plan = shortest_plan(Simulator(hag), start, goal, max_expansions=args.max_expansions)
            except GoalUnreachableError:
                proofs.append(time.perf_counter() - tick)
                continue
            except SearchLimitError:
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
        proof_text = f"{len(proofs)} unreachable (max {max(proofs) * 1e3:.1f} ms)" if proofs else "0 unreachable"
        print(f"{hag.id} ({len(path.read_text(encoding='utf-8').splitlines())} lines): {len(cold)} plans, "
              f"{proof_text}, {over} over budget; cold p50 {_p(cold, .5) * 1e3:.1f} ms, p95 {_p(cold, .95) * 1e3:.1f} ms, "
              f"max {max(cold) * 1e3:.1f} ms; warm p50 {_p(warm, .5) * 1e3:.1f} ms, p95 {_p(warm, .95) * 1e3:.1f} ms; "
              f"{statistics.mean(press_counts):.1f} presses in {statistics.mean(lines):.1f} lines per plan")
    if args.task_file.exists():
        _task_file(args.task_file, args.max_expansions * 10, args.time_limit)


if __name__ == "__main__":
    main()
