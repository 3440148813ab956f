"""mage-bench: a frozen benchmark built only from the library's held-out instances, with checksums.

Rebuilt deterministically from (version, seed); `verify` compares the files with the committed
lock (`mage_cli/eval/mage_bench.lock.json`) so results are comparable across machines and versions.
"""

from __future__ import annotations

import json
import random
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mage_cli.errors import MageError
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
BENCH_VERSION = "mage-bench-2"  # 2: displays; a second disturbed step in 16% of tasks (943 steps)
BENCH_SEED = 1000  # a seed no training set uses by default
TASKS_PER_APPLIANCE = 10
LOCK = Path(__file__).with_name("mage_bench.lock.json")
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


def bench_instances() -> list[tuple[str, int]]:
    """(category, index) of every held-out benchmark instance (100)."""
    return [(cat, i) for cat in BENCHMARK_CATEGORIES for i in range(BENCH_PER_CATEGORY + BENCH_EXTRA.get(cat, 0))]


def _digest(path: Path) -> str:
    return sha256_file(path)


def build_bench(out: Path) -> dict[str, str]:
    """Write the benchmark into `out` (hags/, tasks.jsonl, closed_loop.jsonl); return file checksums."""
    out = Path(out)
    tasks: list[str] = []
    steps: list[str] = []
    ids = []
    from mage_cli.sim.bullet.annotate import annotate_hag  # pybullet: only needed to build the benchmark

    manual_sums: list[str] = []
    grounding: list[str] = []
    hag_sums: list[str] = []
    for cat, index in bench_instances():
        data, samples = annotate_hag(build_instance(cat, index, 0), out_dir=out / "views")
        grounding += [json_line(sample) for sample in samples]
        for view in sorted({sample["view"] for sample in samples}):
            manual_sums.append(f"{_digest(out / 'views' / data['id'] / f'{view}.png')}  views/{data['id']}/{view}.png")
        hag_file = out / "hags" / f"{data['id']}.yaml"
        save_hag(data, hag_file)
        hag_sums.append(f"{_digest(hag_file)}  hags/{data['id']}.yaml")
        written = render_manual(data, out / "manuals" / data["id"])
        for item in sorted(written.files, key=lambda f: str(f.path)):
            manual_sums.append(f"{_digest(Path(item.path))}  {Path(item.path).relative_to(out)}")
        hag = load_hag_dict(data, data["id"])
        ids.append(hag.id)
        records = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=TASKS_PER_APPLIANCE, seed=BENCH_SEED),
                                f"hags/{hag.id}.yaml")
        injector = Injector(hag, none_share=0.0, second_share=SECOND_DISTURBANCE_SHARE)
        for record in records:
            tasks.append(json_line(record))
            for step in injector.records(record, random.Random(f"bench:{record['id']}")):
                steps.append(json_line(step))
    write_text_atomic(out / "tasks.jsonl", "".join(t + "\n" for t in tasks))
    write_text_atomic(out / "closed_loop.jsonl", "".join(s + "\n" for s in steps))
    write_text_atomic(out / "grounding.jsonl", "".join(g + "\n" for g in grounding))
    write_text_atomic(out / "appliances.txt", "".join(i + "\n" for i in ids))
    write_text_atomic(out / "manuals.sha256", "".join(line + "\n" for line in manual_sums))
    write_text_atomic(out / "hags.sha256", "".join(line + "\n" for line in hag_sums))
    sums = {name: _digest(out / name) for name in FILES}
    write_json(out / "manifest.json", {"version": BENCH_VERSION, "files": sums})
    return sums


def verify(root: Path) -> None:
    """Raise BenchError unless the folder's files match the committed lock."""
    lock = json.loads(LOCK.read_text(encoding="utf-8"))
    for name, expected in lock["files"].items():
        path = Path(root) / name
        if not path.exists():
            raise BenchError(f"{name} is missing", where=str(root), fix="run `mage bench build --out DIR`")
        if _digest(path) != expected:
            raise BenchError(f"{name} differs from {lock['version']}", where=str(path),
                             fix="rebuild with `mage bench build` from this version of mage")
    for listing in LISTS:
        what = "an appliance's HAG file" if listing == "hags.sha256" else "a manual file"
        for line in (Path(root) / listing).read_text(encoding="utf-8").splitlines():
            digest, rel = line.split("  ", 1)
            path = Path(root) / rel
            if not path.is_file() or _digest(path) != digest:
                raise BenchError(f"{what} is missing or changed", where=str(path),
                                 fix="rebuild with `mage bench build` from this version of mage")


def load_bench(root: Path) -> Bench:
    """Load a built benchmark (checked against the lock)."""
    root = Path(root)
    verify(root)
    ids = (root / "appliances.txt").read_text(encoding="utf-8").split()
    hags = {i: load_hag(root / "hags" / f"{i}.yaml") for i in ids}
    return Bench(root, hags, read_record_file(str(root / "tasks.jsonl"), "task"),
                 read_record_file(str(root / "closed_loop.jsonl"), "closed_loop"),
                 read_record_file(str(root / "grounding.jsonl"), "grounding"))
