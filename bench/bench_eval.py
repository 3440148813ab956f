"""Benchmark: a planner (the oracle by default) over the whole of mage-bench, all four tracks, timed.

    python bench/bench_eval.py                          # builds mage-bench into a temporary folder first
    python bench/bench_eval.py --bench build/mage-bench --jobs 2
    python bench/bench_eval.py --planner random --jobs 1

Times loading the benchmark (checksums, HAGs, records) and each track separately, in one run with one
planner object, as `mage eval --track all` runs them (so the oracle's memo carries from the open-loop
plans into the sequential track). With workers it also prints the CPU seconds each spent per track:
on an otherwise idle machine a track's wall time is about the largest of them; other processes on
the machine stretch the wall time (the load average is printed). Prints one figure per line and a
JSON summary; nothing is asserted.
The oracle renders nothing: it reads the true state, and the grounding track reads the views the
benchmark ships.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import sys
import tempfile
import time
from pathlib import Path

from mage_cli.eval.bench import build_bench, load_bench
from mage_cli.eval.planners import get_planner
from mage_cli.eval.runner import TrackRunner
from mage_cli.eval.tracks import summarize

TRACKS = ("grounding", "open_loop", "closed_loop", "sequential")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", type=Path, help="a built mage-bench folder (default: build one into a temp folder)")
    parser.add_argument("--planner", default="oracle")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes (default: CPU count)")
    parser.add_argument("--tracks", default=",".join(TRACKS))
    args = parser.parse_args()
    figures: dict[str, object] = {"machine": platform.machine(), "cores": os.cpu_count(),
                                  "python": platform.python_version(), "planner": args.planner, "jobs": args.jobs}
    with tempfile.TemporaryDirectory() as tmp:
        root = args.bench
        if root is None:
            root = Path(tmp) / "mage-bench"
            start = time.perf_counter()
            build_bench(root)
            figures["build_s"] = round(time.perf_counter() - start, 2)
            print(f"built mage-bench in {figures['build_s']:.1f} s (not counted in the total)", flush=True)
        start = time.perf_counter()
        bench = load_bench(root)
        figures["load_s"] = round(time.perf_counter() - start, 2)
        print(f"load: {figures['load_s']:.2f} s ({len(bench.hags)} appliances, {len(bench.tasks)} tasks, "
              f"{len(bench.steps)} steps, {len(bench.grounding)} grounding queries)", flush=True)
        total = figures["load_s"]
        cpu = time.process_time()
        with TrackRunner(bench, get_planner(args.planner), jobs=args.jobs) as runner:
            for name in args.tracks.split(","):
                start = time.perf_counter()
                records = runner.run(name)
                seconds = round(time.perf_counter() - start, 2)
                total += seconds
                row = summarize(records)["total"]
                figures[name] = {"seconds": seconds, **row}
                scores = ", ".join(f"{k} {v:.2f}" for k, v in row.items() if k != "n")
                busy = runner.worker_cpu.get(name)
                if busy:
                    figures[name]["worker_cpu_s"] = [round(b, 2) for b in busy]
                    scores += "; worker CPU-s " + " / ".join(f"{b:.1f}" for b in busy)
                print(f"{name}: {seconds:.2f} s for {int(row['n'])} queries; {scores}", flush=True)
        children = resource.getrusage(resource.RUSAGE_CHILDREN)  # the workers, once they have exited
        figures["tracks_cpu_s"] = round(time.process_time() - cpu + children.ru_utime + children.ru_stime, 2)
    figures["total_s"] = round(total, 2)
    print(f"total (load + tracks): {total:.1f} s on {platform.machine()}, {os.cpu_count()} cores, "
          f"{args.jobs} job(s); tracks used {figures['tracks_cpu_s']:.1f} CPU-s", flush=True)
    print(f"load average during the run: {os.getloadavg()[0]:.2f} (other processes on the machine slow it down)")
    json.dump(figures, sys.stdout, indent=2)
    print()


if __name__ == "__main__":
    main()
