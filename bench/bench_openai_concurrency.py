"""Benchmark: the `openai` planner's queries in flight at once (`mage eval --concurrency N`), against a
loopback OpenAI-compatible stub server that answers each request after a fixed delay.

    python bench/bench_openai_concurrency.py                      # 200 open-loop queries, 50 ms a request
    python bench/bench_openai_concurrency.py --queries 200 --delay 0.1 --levels 1,4,16

The benchmark is built in memory from library instances (tasks and their manual text on disk), so
nothing else is needed. For each concurrency level it prints the wall time of the same queries, the
most requests the server saw at once, and the speed-up over one at a time; the records of every level
are checked to be equal (the stub's answer depends on the request only). Nothing is asserted.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

from mage_cli.eval.bench import Bench
from mage_cli.eval.planners import get_planner
from mage_cli.eval.runner import TrackRunner
from mage_cli.hag.io import load_hag_dict
from mage_cli.library.manual import render_manual
from mage_cli.library.variants import build_instance
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the checkout: the tests' loopback chat stub
from tests.eval.chat_stub import ChatStub  # noqa: E402

CATEGORIES = ("microwave", "kettle", "oven", "washing_machine", "air_fryer", "coffee_machine", "rice_cooker",
              "toaster", "dishwasher", "blender")


def reference_plans(plans: dict[str, str]):
    """The chat answer for a request: the reference plan of the task whose instruction it carries."""
    def answer(body: dict) -> str:
        text = body["messages"][1]["content"][-1]["text"]
        return next((plan for instruction, plan in plans.items() if f"Instruction: {instruction}\n" in text), "wait(1s)")

    return answer


def small_bench(root: Path, queries: int) -> Bench:
    """A benchmark of library instances with `queries` open-loop tasks in all (manual text on disk)."""
    per = -(-queries // len(CATEGORIES)) + 2  # an appliance may have fewer distinct tasks than asked for
    hags, tasks = {}, []
    for cat in CATEGORIES:
        hag = load_hag_dict(build_instance(cat, 200, 0))
        render_manual(dict(hag.raw), root / "manuals" / hag.id, images=False)
        hags[hag.id] = hag
        tasks += tasks_for_hag(hag, SynthConfig(tasks_per_appliance=per, seed=7), f"{hag.id}.yaml")
    return Bench(root, hags, tasks[:queries], [], [])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--queries", type=int, default=200)
    parser.add_argument("--delay", type=float, default=0.05, help="seconds the stub waits before each answer")
    parser.add_argument("--levels", default="1,16", help="comma-separated concurrency levels")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        bench = small_bench(Path(tmp), args.queries)
        server = ChatStub(reference_plans({t["instruction"]: t["plan_text"] for t in bench.tasks}), args.delay)
        planner = get_planner("openai", endpoint=server.url, model="stub")
        results, reference = {}, None
        for level in (int(x) for x in args.levels.split(",")):
            server.most, server.requests = 0, []
            started = time.perf_counter()
            records = TrackRunner(bench, planner, concurrency=level).run("open_loop")
            wall = time.perf_counter() - started
            reference = reference if reference is not None else records
            results[level] = {"wall_s": round(wall, 3), "requests": len(server.requests), "most_in_flight": server.most,
                              "same_records": records == reference,
                              "success": round(sum(r["scores"]["sim_success"] for r in records) / len(records), 3)}
            print(f"concurrency {level:3d}: {len(records)} queries in {wall:.2f} s "
                  f"({len(server.requests)} requests, at most {server.most} at once)")
        server.close()
    base = results[min(results)]["wall_s"]
    for level, figures in results.items():
        figures["speedup"] = round(base / figures["wall_s"], 2)
        print(f"concurrency {level:3d}: speed-up {figures['speedup']:.2f}x over {min(results)}")
    print(json.dumps({"queries": args.queries, "delay_s": args.delay, "python": platform.python_version(),
                      "levels": results}, indent=1))


if __name__ == "__main__":
    main()
