"""Benchmark: generate the paper-scale library (2,120 instances with manuals); time and disk size.

    python bench/bench_library.py                 # 2,120 instances, all CPU cores, into a temp folder
    python bench/bench_library.py --count 220 --jobs 1 --keep build/lib

Prints one figure per line and a JSON summary (stdout); nothing here is asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import tempfile
import time
from pathlib import Path

from mage_cli.library.build import BuildConfig, finish_build, iter_build


def _disk(root: Path) -> tuple[int, int, dict[str, int]]:
    total, files, by_kind = 0, 0, {}
    for path in root.rglob("*"):
        if path.is_file():
            size = path.stat().st_size
            total += size
            files += 1
            by_kind[path.suffix] = by_kind.get(path.suffix, 0) + size
    return total, files, by_kind


def run(count: int, jobs: int, manuals: bool, out: Path) -> dict:
    """Build `count` instances into `out` and measure."""
    config = BuildConfig(out=out, count=count, jobs=jobs, manuals=manuals)
    start = time.perf_counter()
    records = list(iter_build(config, force=True))
    manifest = finish_build(config, records)
    seconds = time.perf_counter() - start
    total, files, by_kind = _disk(out)
    return {"instances": len(records), "manuals": manuals, "jobs": jobs, "seconds": round(seconds, 2),
            "instances_per_s": round(len(records) / seconds, 2),
            "core_seconds_per_instance": round(seconds * jobs / len(records), 4),
            "pages": manifest["counts"]["pages"], "files": files, "bytes": total,
            "mb": round(total / 1e6, 1), "kb_per_instance": round(total / 1e3 / len(records), 1),
            "mb_by_kind": {k: round(v / 1e6, 1) for k, v in sorted(by_kind.items())}}


def main() -> None:
    """Parse options, run with and without manuals, print figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=2120)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--keep", type=Path, help="build here and keep the library (default: temp, removed)")
    args = parser.parse_args()
    base = args.keep or Path(tempfile.mkdtemp(prefix="mage-bench-"))
    try:
        hag_only = run(args.count, args.jobs, False, base / "hag-only")
        full = run(args.count, args.jobs, True, base / "with-manuals")
    finally:
        if args.keep is None:
            shutil.rmtree(base, ignore_errors=True)
    machine = f"{platform.machine()}, {os.cpu_count()} CPU(s), Python {platform.python_version()}"
    for label, result in (("HAGs only", hag_only), ("HAGs + manuals", full)):
        print(f"{label}: {result['instances']} instances in {result['seconds']} s with {result['jobs']} job(s) "
              f"= {result['instances_per_s']} instances/s, {result['core_seconds_per_instance']} core-s/instance; "
              f"{result['pages']} pages, {result['files']} files, {result['mb']} MB "
              f"({result['kb_per_instance']} kB/instance) {result['mb_by_kind']}")
    print(f"manuals cost: x{full['seconds'] / max(hag_only['seconds'], 1e-9):.1f} time, "
          f"x{full['bytes'] / max(hag_only['bytes'], 1):.1f} disk")
    print(json.dumps({"machine": machine, "hag_only": hag_only, "with_manuals": full}))


if __name__ == "__main__":
    main()
