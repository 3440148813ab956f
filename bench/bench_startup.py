"""Start-up time of the `mage` command: median wall time of `mage --version`, `mage --help` and
`mage validate ONE_FILE`, each run as a fresh `python -m mage_cli` subprocess.

    python bench/bench_startup.py                       # this checkout
    python bench/bench_startup.py --runs 9 --baseline main

With `--baseline REV` the same commands are timed on a `git worktree` of REV (made in a temporary
folder and removed afterwards) and the ratio baseline/current is printed. Each process imports the
tree it is pointed at through PYTHONPATH, so an editable install elsewhere does not interfere.
The target (issue 11) is <= 0.5 s wall for `--version` and `validate`; on a loaded machine wall time
rises with the load, so the 1-minute load average is printed, and the child's CPU time (user +
system), which hardly depends on the load, is shown next to it.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TARGET_S = 0.5


def commands(hag: str) -> dict[str, list[str]]:
    """The timed command lines (arguments after `python -m mage_cli`)."""
    return {"--version": ["--version"], "--help": ["--help"], "validate": ["validate", hag]}


def time_once(tree: Path, args: list[str]) -> tuple[float, float]:
    """(wall, CPU) seconds of one `python -m mage_cli ARGS` run against the code in TREE. CPU time
    (user + system of the child) barely moves with the machine's load; wall time is what a user waits."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    begin = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "mage_cli", *args], cwd=tree, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    elapsed = time.perf_counter() - begin
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if result.returncode != 0:
        raise SystemExit(f"error: `mage {' '.join(args)}` failed in {tree}: {result.stderr.strip()[-300:]}")
    return elapsed, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def measure(tree: Path, hag: str, runs: int) -> dict[str, tuple[float, float]]:
    """Median (wall, CPU) per command over RUNS runs (interleaved so load swings hit all alike)."""
    cmds = commands(hag)
    times: dict[str, list[tuple[float, float]]] = {name: [] for name in cmds}
    for name, args in cmds.items():  # one warm-up each: the first run pays for cold .pyc and disk cache
        time_once(tree, args)
    for _ in range(runs):
        for name, args in cmds.items():
            times[name].append(time_once(tree, args))
    return {name: (statistics.median(v[0] for v in values), statistics.median(v[1] for v in values))
            for name, values in times.items()}


def main(argv: list[str] | None = None) -> int:
    """Print the figures (and the ratio against --baseline)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7, help="runs per command (median reported)")
    parser.add_argument("--hag", default="examples/hag/microwave.yaml", help="the file for `mage validate`")
    parser.add_argument("--baseline", help="a git revision to compare with (timed from a temporary worktree)")
    args = parser.parse_args(argv)
    if args.runs < 1:
        parser.error("--runs must be >= 1")

    current = measure(ROOT, args.hag, args.runs)
    baseline = None
    if args.baseline:
        with tempfile.TemporaryDirectory() as tmp:
            tree = Path(tmp) / "baseline"
            subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(tree), args.baseline],
                           check=True, capture_output=True)
            try:
                baseline = measure(tree, args.hag, args.runs)
            finally:
                subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)],
                               check=False, capture_output=True)

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"start-up, median of {args.runs} runs, {os.cpu_count()} CPUs, load {load:.2f}")
    header = f"{'command':<12}{'wall s':>9}{'cpu s':>8}"
    if baseline:
        header += f"{'base wall':>11}{'base cpu':>10}{'wall x':>8}{'cpu x':>7}"
    print(header)
    for name, (wall, cpu) in current.items():
        line = f"{name:<12}{wall:>9.3f}{cpu:>8.3f}"
        if baseline:
            bwall, bcpu = baseline[name]
            line += f"{bwall:>11.3f}{bcpu:>10.3f}{bwall / wall:>7.1f}x{bcpu / cpu:>6.1f}x"
        if name in ("--version", "validate"):
            line += "   ok" if wall <= TARGET_S else f"   wall over the {TARGET_S} s target"
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
