"""Benchmark: pybullet renders per second per core, and what the render cache saves on task rollouts.

    python bench/bench_render.py                  # 1,000 synthesized tasks
    python bench/bench_render.py --tasks 200 --size 224 --view front

Part 1 renders 224x224 images with segmentation masks in one process (TinyRenderer, CPU).
Part 2 renders every observation of N synthesized tasks (the initial state and the state after
each reference-plan action), once directly (one render per step) and once through `RenderCache`
(one render + PNG per distinct physical state), and prints total steps vs distinct states, and
how many distinct states there would be if displays did not show the variables they read.
Prints one figure per line and a JSON summary; nothing here is asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import random
import tempfile
import time
from pathlib import Path

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance, library_plan
from mage_cli.plan.text import parse_plan
from mage_cli.sim.bullet.cache import RenderCache, canonical_json
from mage_cli.sim.bullet.render import VIEWS, render
from mage_cli.sim.bullet.scene import ApplianceScene
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.synth.plans import SynthConfig, tasks_for_hag


def renders_per_second(size: int, frames: int) -> dict[str, float]:
    """Render `frames` images per view of varied states of one microwave (masks included)."""
    hag = load_hag_dict(build_instance("microwave", 3))
    sim = Simulator(hag)
    rng = random.Random(0)
    states = [sim.to_dict(sim.random_walk(rng, rng.randrange(12))) for _ in range(frames)]
    out = {}
    with ApplianceScene(hag) as scene:
        render(scene, "front", size)  # warm up
        for view in VIEWS:
            wall, cpu = time.perf_counter(), time.process_time()
            for state in states:
                scene.set_state(state)
                render(scene, view, size)
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
            out[view] = frames / wall
            out[f"{view}_cpu"] = frames / max(cpu, 1e-9)
    return out


def rollouts(count: int, per_appliance: int) -> list[tuple[dict, list[dict]]]:
    """(raw HAG, observation states) for `count` tasks: the initial state and each step's result."""
    out: list[tuple[dict, list[dict]]] = []
    appliances = -(-count // per_appliance)
    for category, index in library_plan(appliances * 2):
        if len(out) >= count:
            break
        raw = build_instance(category, index)
        hag = load_hag_dict(raw)
        sim = Simulator(hag)
        try:
            tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=per_appliance))
        except Exception:  # a category without applicable templates
            continue
        for task in tasks[: count - len(out)]:
            state = sim.from_dict(task["initial"])
            seen = [sim.to_dict(state)]
            for action in parse_plan(task["plan_text"]):
                result = sim.apply(state, action)
                if not result.ok:
                    break
                state = result.state
                seen.append(sim.to_dict(state))
            out.append((raw, seen))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tasks", type=int, default=1000)
    ap.add_argument("--per-appliance", type=int, default=10)
    ap.add_argument("--size", type=int, default=224)
    ap.add_argument("--view", default="front")
    ap.add_argument("--frames", type=int, default=200, help="frames per view for the renders/s figure")
    args = ap.parse_args()

    summary: dict = {"python": platform.python_version(), "cpus": os.cpu_count(), "size": args.size}
    rps = renders_per_second(args.size, args.frames)
    for view in VIEWS:
        print(f"renders/s {view} {args.size}x{args.size} +masks (1 process): {rps[view]:.1f} wall, "
              f"{rps[view + '_cpu']:.1f} per CPU-second")
    summary["renders_per_s"] = rps

    t0 = time.perf_counter()
    work = rollouts(args.tasks, args.per_appliance)
    synth_s = time.perf_counter() - t0
    steps = sum(len(states) for _, states in work)
    symbolic = {(raw["id"], canonical_json(s)) for raw, states in work for s in states}
    print(f"tasks: {len(work)} on {len({raw['id'] for raw, _ in work})} appliances (synthesis {synth_s:.1f}s)")

    # without cache: one render per observation, one scene per appliance
    t0 = time.perf_counter()
    scenes: dict[str, ApplianceScene] = {}
    for raw, states in work:
        if raw["id"] not in scenes:
            scenes[raw["id"]] = ApplianceScene(load_hag_dict(raw))
        scene = scenes[raw["id"]]
        for state in states:
            scene.set_state(scene.initial_state() | {k: v for k, v in state.items()})
            render(scene, args.view, args.size)
    for scene in scenes.values():
        scene.close()
    uncached_s = time.perf_counter() - t0

    with tempfile.TemporaryDirectory() as tmp:
        hags = {raw["id"]: load_hag_dict(raw) for raw, _ in work}
        t0 = time.perf_counter()
        with RenderCache(Path(tmp)) as cache:
            for raw, states in work:
                for state in states:
                    cache.image(hags[raw["id"]], state, args.view, args.size)
            drawn = cache.renders
        cached_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        with RenderCache(Path(tmp)) as warm:
            for raw, states in work:
                for state in states:
                    warm.image(hags[raw["id"]], state, args.view, args.size)
        warm_s = time.perf_counter() - t0
        disk = sum(p.stat().st_size for p in Path(tmp).rglob("*.png"))

    # what the cache would draw if displays did not show the variables they read (joints and objects only)
    joints = {raw["id"]: {p.id for p in hags[raw["id"]].parts if p.stateful} | {o.id for o in hags[raw["id"]].objects}
              for raw, _ in work}
    no_display = {(raw["id"], canonical_json({k: v for k, v in s.items() if k in joints[raw["id"]]}))
                  for raw, states in work for s in states}
    print(f"observations (initial + each step): {steps}")
    print(f"distinct symbolic states: {len(symbolic)}; distinct physical states drawn: {drawn} "
          f"({steps / max(drawn, 1):.2f} observations per render)")
    print(f"without drawing what displays show: {len(no_display)} distinct states "
          f"({steps / max(len(no_display), 1):.2f} observations per render)")
    print(f"time without cache: {uncached_s:.2f}s ({steps / uncached_s:.1f} obs/s)")
    print(f"time with cache (cold, PNG written): {cached_s:.2f}s ({steps / cached_s:.1f} obs/s); "
          f"speed-up x{uncached_s / cached_s:.2f}")
    print(f"time with cache (warm, all hits): {warm_s:.2f}s; cache size {disk / 1e6:.1f} MB")
    summary.update(tasks=len(work), observations=steps, distinct_symbolic=len(symbolic), drawn=drawn,
                   distinct_without_displays=len(no_display),
                   uncached_s=round(uncached_s, 3), cached_cold_s=round(cached_s, 3),
                   cached_warm_s=round(warm_s, 3), cache_mb=round(disk / 1e6, 2))
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
