"""Benchmark: how fast the simulated Panda runs (`mage robot`), headless, on one core.

    python bench/bench_robot.py                  # a 10-step episode per appliance, noise off, no GIF
    python bench/bench_robot.py --gif            # the same with the GIF frames recorded (5 per simulated s)

For each appliance an open-loop plan of exactly 10 actions (the oracle's plans of its synthesized tasks,
joined until there are 10; waits count as actions but simulate at most a second of physics) is run once.
It prints the world build time (scene, placement search, IK client), the episode's wall time, the
simulated seconds of physics and their ratio (simulated seconds per wall second), and the same over all
appliances. The issue's targets are >= 5x real time and <= 20 s for a 10-step episode. Nothing is asserted.
"""

from __future__ import annotations

import argparse
import os
import platform
import time

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.plan.action import Action
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

CATEGORIES = ("kettle", "rice_cooker", "toaster", "air_fryer", "microwave", "blender")


def ten_actions(hag) -> tuple[dict, list[Action]]:
    """A task record and an open-loop plan of 10 actions from the appliance's synthesized tasks."""
    from mage_cli.sim.symbolic.engine import Simulator

    sim = Simulator(hag)
    tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=10))
    plan: list[Action] = []
    state = sim.from_dict(tasks[0]["initial"])
    for task in tasks:
        for record in task["plan"]:
            action = Action.from_json(record)
            result = sim.apply(state, action)
            if result.ok and len(plan) < 10:
                plan.append(action)
                state = result.state
    return {"id": "bench", "instruction": "ten actions", "initial": tasks[0]["initial"], "goal_conditions": {}}, plan


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gif", action="store_true", help="record GIF frames (5 per simulated second)")
    parser.add_argument("--categories", default=",".join(CATEGORIES))
    args = parser.parse_args()
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    from mage_cli.robot.backend import PandaBackend
    from mage_cli.robot.episode import EpisodeConfig, _run

    print(f"# {platform.machine()}, {os.cpu_count()} CPUs, Python {platform.python_version()}, one process, headless, "
          f"GIF {'on' if args.gif else 'off'}")
    print("| appliance | actions | build s | episode wall s | physics sim s | sim s / wall s | ok actions |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    totals = [0.0, 0.0, 0.0]
    for category in args.categories.split(","):
        hag = load_hag_dict(build_instance(category, 0), category)
        task, plan = ten_actions(hag)
        start = time.perf_counter()
        backend = PandaBackend(hag, frame_every=48 if args.gif else 0, observe=True)
        built = time.perf_counter() - start
        config = EpisodeConfig(frame_every=48 if args.gif else 0)
        begin = time.perf_counter()
        episode = _run(backend, hag, task, None, config, None, plan, begin)
        wall = time.perf_counter() - begin
        sim_s = backend.world.time
        backend.close()
        ok = sum(r.ok for r in episode.results)
        totals = [totals[0] + built, totals[1] + wall, totals[2] + sim_s]
        print(f"| {hag.id} | {len(episode.results)} | {built:.2f} | {wall:.2f} | {sim_s:.1f} | {sim_s / wall:.1f}x | {ok} |")
    print(f"| all | | {totals[0]:.2f} | {totals[1]:.2f} | {totals[2]:.1f} | {totals[2] / totals[1]:.1f}x | |")


if __name__ == "__main__":
    main()
