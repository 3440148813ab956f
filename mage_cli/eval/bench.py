"""mage-bench: a frozen benchmark built only from the library's held-out instances, with checksums.

Rebuilt deterministically from (version, seed); `verify` compares the files with the committed
lock (`mage_cli/eval/mage_bench.lock.json`) so results are comparable across machines and versions.
Only the current version can be rebuilt (the library it comes from changed); a folder of an earlier
version, built by an earlier mage, still verifies and loads against that version's lock, kept as
`mage_bench-<N>.lock.json`: its manifest.json names its version, or pass `version=`
(`mage eval --bench-version`, `mage bench verify --version`).
"""

from __future__ import annotations

import json
import random
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mage_cli.errors import MageError
from mage_cli.executor import Executor, LocalExecutor
from mage_cli.fileio import json_line, sha256_file, write_json, write_text_atomic
from mage_cli.hag.io import load_hag, load_hag_dict, save_hag
from mage_cli.hag.model import Hag
from mage_cli.library.manual import render_manual
from mage_cli.library.registry import BENCHMARK_CATEGORIES
from mage_cli.library.variants import BENCH_EXTRA, BENCH_PER_CATEGORY, build_instance
from mage_cli.synth.inject import Injector
from mage_cli.synth.jsonl import read_record_file
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

SECOND_DISTURBANCE_SHARE = 0.16  # RealAppliance-Bench has 941 disturbance steps for 979 tasks
# 2: displays; a second disturbed step in 16% of tasks (943 steps)
# 3: HAG v2 library (numeric keypads and steppers: microwave, oven, bread machine, kettle), reference plans
#    without start/stop detours, keypad mis-touches (a neighbouring digit) among the disturbances
# 997 tasks, 944 closed-loop steps, 1,684 grounding queries; bench-4 is bench-3 with the manuals as the library now
# writes them (rules no part's section told, stepped settings as displayed, what a preset sets): same items
BENCH_VERSION = "mage-bench-4"
BENCH_SEED = 1000  # a seed no training set uses by default
TASKS_PER_APPLIANCE = 10
LOCK = Path(__file__).with_name("mage_bench.lock.json")  # the current version's
OLD_LOCKS = {"mage-bench-3": Path(__file__).with_name("mage_bench-3.lock.json"),  # earlier versions, still loadable
             "mage-bench-2": Path(__file__).with_name("mage_bench-2.lock.json")}
# hags.sha256 lists the appliances' HAG files: they define the ground truth, so a changed HAG must fail verify
FILES = ("tasks.jsonl", "closed_loop.jsonl", "grounding.jsonl", "appliances.txt", "manuals.sha256", "hags.sha256")
LISTS = ("manuals.sha256", "hags.sha256")  # files of `sha256  relative/path` lines, each line checked


class BenchError(MageError):
    """The benchmark folder is missing, incomplete or differs from the lock."""


@dataclass
class Bench:
    """A loaded benchmark: HAGs by id, open-loop tasks, closed-loop steps, grounding queries on rendered
    views (root/views/<id>/<view>.png); manuals under root/manuals/<id>/."""

    root: Path
    hags: dict[str, Hag]
    tasks: list[dict[str, Any]]
    steps: list[dict[str, Any]]
    grounding: list[dict[str, Any]] = field(default_factory=list)
    version: str = BENCH_VERSION


def bench_instances() -> list[tuple[str, int]]:
    """(category, index) of every held-out benchmark instance (100)."""
    return [(cat, i) for cat in BENCHMARK_CATEGORIES for i in range(BENCH_PER_CATEGORY + BENCH_EXTRA.get(cat, 0))]


def _digest(path: Path) -> str:
    return sha256_file(path)


@dataclass(frozen=True)
class _BenchItem:
    """One benchmark instance's lines, as a worker hands them back (its files are written by then)."""

    id: str
    tasks: list[str]
    steps: list[str]
    grounding: list[str]
    manual_sums: list[str]
    hag_sum: str


def _build_item(job: tuple[str, int, str]) -> _BenchItem:
    """Worker: write one instance's views, HAG and manual under the folder; return its lines."""
    from mage_cli.sim.bullet.annotate import annotate_hag  # pybullet: only needed to build the benchmark

    cat, index, folder = job
    out = Path(folder)
    data, samples = annotate_hag(build_instance(cat, index, 0), out_dir=out / "views")
    manual_sums = [f"{_digest(out / 'views' / data['id'] / f'{view}.png')}  views/{data['id']}/{view}.png"
                   for view in sorted({sample["view"] for sample in samples})]
    hag_file = out / "hags" / f"{data['id']}.yaml"
    save_hag(data, hag_file)
    written = render_manual(data, out / "manuals" / data["id"])
    for item in sorted(written.files, key=lambda f: str(f.path)):
        manual_sums.append(f"{_digest(Path(item.path))}  {Path(item.path).relative_to(out)}")
    hag = load_hag_dict(data, data["id"])
    records = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=TASKS_PER_APPLIANCE, seed=BENCH_SEED),
                            f"hags/{hag.id}.yaml")
    injector = Injector(hag, none_share=0.0, second_share=SECOND_DISTURBANCE_SHARE)
    steps = [json_line(step) for record in records
             for step in injector.records(record, random.Random(f"bench:{record['id']}"))]
    return _BenchItem(hag.id, [json_line(r) for r in records], steps, [json_line(x) for x in samples],
                      manual_sums, f"{_digest(hag_file)}  hags/{hag.id}.yaml")


def build_bench(out: Path, executor: Executor | None = None,
                instances: list[tuple[str, int]] | None = None) -> dict[str, str]:
    """Write the benchmark into `out` (hags/, tasks.jsonl, closed_loop.jsonl); return file checksums.
    Instances are built on `executor` (default: here, one after another); `instances` (default: all of
    them) is for building part of it, as the executor tests do."""
    out = Path(out)
    chosen = bench_instances() if instances is None else instances
    runner = executor if executor is not None else LocalExecutor(1)
    items = list(runner.map(_build_item, [(cat, index, str(out.resolve())) for cat, index in chosen]))
    tasks = [line for item in items for line in item.tasks]
    steps = [line for item in items for line in item.steps]
    grounding = [line for item in items for line in item.grounding]
    manual_sums = [line for item in items for line in item.manual_sums]
    hag_sums = [item.hag_sum for item in items]
    ids = [item.id for item in items]
    write_text_atomic(out / "tasks.jsonl", "".join(t + "\n" for t in tasks))
    write_text_atomic(out / "closed_loop.jsonl", "".join(s + "\n" for s in steps))
    write_text_atomic(out / "grounding.jsonl", "".join(g + "\n" for g in grounding))
    write_text_atomic(out / "appliances.txt", "".join(i + "\n" for i in ids))
    write_text_atomic(out / "manuals.sha256", "".join(line + "\n" for line in manual_sums))
    write_text_atomic(out / "hags.sha256", "".join(line + "\n" for line in hag_sums))
    sums = {name: _digest(out / name) for name in FILES}
    write_json(out / "manifest.json", {"version": BENCH_VERSION, "files": sums})
    return sums


def bench_versions() -> tuple[str, ...]:
    """The versions a folder may be verified and loaded as: the current one first, then the earlier ones."""
    return (BENCH_VERSION, *sorted(OLD_LOCKS, reverse=True))


def folder_version(root: Path) -> str | None:
    """The version a built folder says it is (its manifest.json), or None when it says nothing readable."""
    try:
        manifest = json.loads((Path(root) / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    version = manifest.get("version") if isinstance(manifest, dict) else None
    return version if isinstance(version, str) else None


def resolve_version(root: Path, version: str | None = None) -> str:
    """The version to check `root` as: `version` when given, else the folder's own, else the current one."""
    chosen = version or folder_version(root) or BENCH_VERSION
    if chosen not in bench_versions():
        raise BenchError(f"unknown mage-bench version {chosen!r}", where=str(root),
                         fix=f"use one of: {', '.join(bench_versions())}")
    return chosen


def lock_for(version: str) -> dict[str, Any]:
    """The committed lock of a version (read when asked, so a test may point LOCK elsewhere)."""
    path = LOCK if version == BENCH_VERSION else OLD_LOCKS[version]
    return json.loads(path.read_text(encoding="utf-8"))


def verify(root: Path, version: str | None = None) -> str:
    """Raise BenchError unless the folder's files match the committed lock of its version (`version`, else
    what its manifest says, else the current one); return the version it matched."""
    version = resolve_version(root, version)
    lock = lock_for(version)
    for name, expected in lock["files"].items():
        path = Path(root) / name
        if not path.exists():
            raise BenchError(f"{name} is missing", where=str(root), fix="run `mage bench build --out DIR`")
        if _digest(path) != expected:
            raise BenchError(f"{name} differs from {lock['version']}", where=str(path), fix=_rebuild_fix(version))
    for listing in LISTS:
        what = "an appliance's HAG file" if listing == "hags.sha256" else "a manual file"
        for line in (Path(root) / listing).read_text(encoding="utf-8").splitlines():
            digest, rel = line.split("  ", 1)
            path = Path(root) / rel
            if not path.is_file() or _digest(path) != digest:
                raise BenchError(f"{what} is missing or changed", where=str(path), fix=_rebuild_fix(version))
    return version


def _rebuild_fix(version: str) -> str:
    if version == BENCH_VERSION:
        return "rebuild with `mage bench build` from this version of mage"
    return f"{version} is an earlier version: rebuild it with the mage release that made it, or use {BENCH_VERSION}"


def load_bench(root: Path, version: str | None = None, *, check: bool = True) -> Bench:
    """Load a built benchmark, checked against the lock of its version (see `verify`). `check=False`
    skips the checksums: for an executor's workers, reading a folder the parent has just verified."""
    root = Path(root)
    version = verify(root, version) if check else resolve_version(root, version)
    ids = (root / "appliances.txt").read_text(encoding="utf-8").split()
    hags = {i: load_hag(root / "hags" / f"{i}.yaml") for i in ids}
    return Bench(root, hags, read_record_file(str(root / "tasks.jsonl"), "task"),
                 read_record_file(str(root / "closed_loop.jsonl"), "closed_loop"),
                 read_record_file(str(root / "grounding.jsonl"), "grounding"), version)
