"""Benchmark: synthesize UseAppliance-scale tasks (with simulator verification) and closed-loop steps.

    python bench/bench_synth.py                   # 2,120 appliances x 26 tasks, all cores
    python bench/bench_synth.py --count 220 --jobs 1

Prints figures and a JSON line; nothing is asserted. Target (issue 3): 53,854 tasks in under 30 s on 2 cores.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import platform
import random
import statistics
import time

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance, library_plan
from mage_cli.synth.inject import Injector
from mage_cli.synth.plans import SynthConfig, tasks_for_hag


def _hags(item: tuple[str, int]) -> dict:
    return build_instance(*item)


def _tasks(args: tuple[dict, int]) -> list[dict]:
    data, per = args
    return tasks_for_hag(load_hag_dict(data, data["id"]), SynthConfig(tasks_per_appliance=per))


def _inject(args: tuple[dict, list[dict]]) -> int:
    data, tasks = args
    injector = Injector(load_hag_dict(data, data["id"]))
    return sum(len(injector.records(t, random.Random(t["id"]))) for t in tasks)


def main() -> None:
    """Time the three phases with a process pool."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=2120)
    parser.add_argument("--tasks", type=int, default=26)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    plan = list(library_plan(args.count))
    with multiprocessing.get_context("fork").Pool(args.jobs) as pool:
        t0 = time.perf_counter()
        hags = pool.map(_hags, plan, chunksize=16)
        t1 = time.perf_counter()
        tasks = pool.map(_tasks, [(h, args.tasks) for h in hags], chunksize=8)
        t2 = time.perf_counter()
        steps = sum(pool.map(_inject, list(zip(hags, tasks)), chunksize=8))
        t3 = time.perf_counter()
    flat = [t for group in tasks for t in group]
    lengths = [t["steps"] for t in flat]
    result = {"machine": f"{platform.machine()}, {os.cpu_count()} CPU(s), Python {platform.python_version()}",
              "jobs": args.jobs, "appliances": len(hags), "tasks": len(flat), "closed_loop_steps": steps,
              "hag_build_s": round(t1 - t0, 2), "synth_s": round(t2 - t1, 2), "inject_s": round(t3 - t2, 2),
              "tasks_per_s": round(len(flat) / (t2 - t1), 1), "mean_steps": round(statistics.mean(lengths), 2),
              "median_steps": statistics.median(lengths), "share_8_plus": round(sum(s >= 8 for s in lengths) / len(lengths), 3)}
    print(f"built {result['appliances']} HAGs in {result['hag_build_s']} s")
    print(f"synthesized + verified {result['tasks']} tasks in {result['synth_s']} s with {args.jobs} job(s) "
          f"({result['tasks_per_s']} tasks/s; target 53,854 in < 30 s: {'met' if result['synth_s'] < 30 and result['tasks'] >= 53854 else 'not met'})")
    print(f"injected {steps} closed-loop steps in {result['inject_s']} s")
    print(f"plan length: mean {result['mean_steps']}, median {result['median_steps']}, share >= 8 steps {result['share_8_plus']}")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
