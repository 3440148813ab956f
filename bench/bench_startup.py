"""Start-up time of the `mage` command: median wall time of `mage --version`, `mage --help` and
`mage validate ONE_FILE`, each run as a fresh `python -m mage_cli` subprocess.

    python bench/bench_startup.py                       # this checkout
    python bench/bench_startup.py --runs 9 --baseline main

With `--baseline REV` the same commands are timed on a `git worktree` of REV (made in a temporary
folder and removed afterwards) and the ratio baseline/current is printed. Each process imports the
tree it is pointed at through PYTHONPATH, so an editable install elsewhere does not interfere.
The target (issue 11) is <= 0.5 s for `--version` and `validate`; on a loaded machine the figures
rise with the load, so the 1-minute load average is printed with them.
"""

from __future__ import annotations

import argparse
import os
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


def time_once(tree: Path, args: list[str]) -> float:
    """Wall time of one `python -m mage_cli ARGS` run against the code in TREE."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    begin = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "mage_cli", *args], cwd=tree, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    elapsed = time.perf_counter() - begin
    if result.returncode != 0:
        raise SystemExit(f"error: `mage {' '.join(args)}` failed in {tree}: {result.stderr.strip()[-300:]}")
    return elapsed


def measure(tree: Path, hag: str, runs: int) -> dict[str, float]:
    """Median wall time per command over RUNS runs (runs interleaved so load swings hit all alike)."""
    cmds = commands(hag)
    times: dict[str, list[float]] = {name: [] for name in cmds}
    for name, args in cmds.items():  # one warm-up each: the first run pays for cold .pyc and disk cache
        time_once(tree, args)
    for _ in range(runs):
        for name, args in cmds.items():
            times[name].append(time_once(tree, args))
    return {name: statistics.median(values) for name, values in times.items()}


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
    header = f"{'command':<12}{'current s':>11}"
    if baseline:
        header += f"{args.baseline + ' s':>14}{'speed-up':>10}"
    print(header)
    for name, seconds in current.items():
        line = f"{name:<12}{seconds:>11.3f}"
        if baseline:
            line += f"{baseline[name]:>14.3f}{baseline[name] / seconds:>9.1f}x"
        if name in ("--version", "validate"):
            line += "   ok" if seconds <= TARGET_S else f"   over the {TARGET_S} s target"
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
