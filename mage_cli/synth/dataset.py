"""The UseAppliance-scale dataset in one call: library + tasks + closed-loop steps + manifest.

Layout::

    dataset.json        # manifest: schema_version, config, versions, counts, sha256 of every file
    library/            # `mage library generate` output (HAGs and manuals), resumable
    tasks.jsonl         # open-loop tasks (train / validation / bench)
    closed_loop.jsonl   # disturbance steps with corrective actions
    aux.jsonl           # auxiliary-objective samples (key steps, part states, alignment once boxes exist)
    observations/       # rendered observation images (pybullet): <appliance>/front-224-<state sha1>.png

With `observations`, every task's initial state and every closed-loop record's disturbed state is
rendered from the front (each distinct drawn state once, by the worker of its appliance) and the
records name their image by its path relative to the dataset folder (`image`); part-state aux
samples about one of those states get the same image. Images already on disk are reused, so an
interrupted build resumes, and the same state always gives the same bytes.
"""

from __future__ import annotations

import hashlib
import platform
import random
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mage_cli import __version__
from mage_cli.errors import MageError
from mage_cli.executor import Executor
from mage_cli.fileio import json_line, sha256_file, write_json, write_text_atomic
from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.library.build import finish_build, iter_build
from mage_cli.library.variants import build_instance, library_plan
from mage_cli.synth.aux import aux_samples
from mage_cli.synth.config import DatasetConfig
from mage_cli.synth.inject import Injector
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

DATASET_VERSION = 1
VALIDATION_SHARE = 0.05


def split_for(appliance: str, split: str, seed: int) -> str:
    """Train appliances go to validation with probability 5%, fixed by (seed, appliance); bench stays bench."""
    if split != "train":
        return split
    digest = hashlib.sha256(f"val:{seed}:{appliance}".encode()).digest()
    return "validation" if digest[0] / 256 < VALIDATION_SHARE else "train"


OBSERVATIONS = "observations"


def pybullet_available() -> bool:
    """Whether the pybullet simulator (the `sim` extra) can be imported."""
    import importlib.util

    return importlib.util.find_spec("pybullet") is not None


def _observe(hag: Hag, tasks: list[dict], steps: list[dict], aux: list[dict], root: Path, view: str,
             size: int) -> None:
    """Render the initial state of every task and the state of every closed-loop record (cached), and
    put each image's dataset-relative path into the records; part-state aux samples about one of
    those states get its image too."""
    from mage_cli.sim.bullet.cache import RenderCache

    drawn: set[Path] = set()
    with RenderCache(root / OBSERVATIONS) as cache:
        def image(state: dict) -> str:
            path = cache.image(hag, state, view, size)
            drawn.add(path)
            return path.relative_to(root).as_posix()

        for task in tasks:
            task["image"] = image(task["initial"])
        for step in steps:
            step["image"] = image(step["state"])
        for sample in aux:
            if sample.get("state") and sample.get("image") is None:
                path = cache.path(hag, sample["state"], view, size)
                if path in drawn:  # only states drawn above: aux samples add no renders
                    sample["image"] = path.relative_to(root).as_posix()


@dataclass(frozen=True)
class _ObserveJob:
    """Where and how a worker renders observation images."""

    root: str   # the dataset folder (images go under root/observations)
    view: str
    size: int


@dataclass(frozen=True)
class _ApplianceJob:
    """One appliance's records, as a (spawned, so pickled) worker receives the work."""

    category: str
    index: int
    seed: int
    tasks_per_appliance: int
    none_share: float
    library: str | None           # the built library folder (its HAGs carry rendered boxes); None: rebuild
    observe: _ObserveJob | None   # None: no observation images


def _appliance_records(job: _ApplianceJob) -> tuple[list[dict], list[dict], list[dict]]:
    """Worker: one appliance's tasks, closed-loop steps and auxiliary samples (and their images)."""
    seed = job.seed
    if job.library is not None:  # the library's HAG carries the rendered boxes the alignment samples need
        hag = load_hag(Path(job.library) / f"{job.category}_{job.index:05d}" / "hag.yaml")
    else:
        data = build_instance(job.category, job.index, seed)
        hag = load_hag_dict(data, data["id"])
    split = split_for(hag.id, hag.split, seed)
    tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=job.tasks_per_appliance, seed=seed),
                          f"library/{hag.id}/hag.yaml")
    injector = Injector(hag, none_share=job.none_share)
    steps = []
    for record in tasks:
        record["split"] = split
        steps += injector.records(record, random.Random(f"inject:{seed}:{record['id']}"))
    aux = aux_samples(hag, tasks, steps, random.Random(f"aux:{seed}:{hag.id}"))
    for sample in aux:
        sample["split"] = split
    if job.observe is not None:
        _observe(hag, tasks, steps, aux, Path(job.observe.root), job.observe.view, job.observe.size)
    return tasks, steps, aux


def iter_appliances(config: DatasetConfig, executor: Executor) -> Iterator[tuple[list[dict], list[dict], list[dict]]]:
    """(tasks, closed-loop steps, auxiliary samples) per appliance, in library order, made on `executor`."""
    lib = config.library
    library = str(Path(lib.out).resolve()) if lib.boxes else None
    observe = _ObserveJob(str(Path(config.out).resolve()), config.observation_view, config.observation_size) \
        if config.observations else None
    work = [_ApplianceJob(cat, index, lib.seed, config.tasks_per_appliance, config.none_share, library, observe)
            for cat, index in library_plan(lib.count, lib.categories, lib.split)]
    yield from executor.map(_appliance_records, work, chunksize=8)


def build_dataset(config: DatasetConfig, progress: Callable[[str, int], None] | None = None) -> dict[str, Any]:
    """Build (or resume) the dataset folder; returns the manifest. `progress(stage, n)` reports advances."""
    out = Path(config.out)
    if (config.observations or config.library.boxes) and not pybullet_available():
        raise MageError("rendering boxes and observation images needs pybullet, which is not installed",
                        fix="pip install 'mage-cli[sim]', or pass --no-boxes --no-observations")
    lib = config.library
    with lib.run.open(lib.jobs) as executor:  # one runtime for both stages (a Ray start takes seconds)
        records = []
        for record in iter_build(lib, executor=executor):
            records.append(record)
            if progress:
                progress("library", 1)
        finish_build(lib, records)
        tasks: list[str] = []
        steps: list[str] = []
        aux: list[str] = []
        counts = {"tasks": {}, "closed_loop": {}, "kinds": {}}
        images: set[str] = set()
        for appliance_tasks, appliance_steps, appliance_aux in iter_appliances(config, executor):
            for t in appliance_tasks:
                counts["tasks"][t["split"]] = counts["tasks"].get(t["split"], 0) + 1
            for s in appliance_steps:
                counts["closed_loop"][s["split"]] = counts["closed_loop"].get(s["split"], 0) + 1
                kind = s["disturbance"]["kind"]
                counts["kinds"][kind] = counts["kinds"].get(kind, 0) + 1
            images.update(r["image"] for r in (*appliance_tasks, *appliance_steps) if r.get("image"))
            tasks += [json_line(t) for t in appliance_tasks]
            steps += [json_line(s) for s in appliance_steps]
            aux += [json_line(a) for a in appliance_aux]
            if progress:
                progress("tasks", 1)
    write_text_atomic(out / "tasks.jsonl", "".join(line + "\n" for line in tasks))
    write_text_atomic(out / "closed_loop.jsonl", "".join(line + "\n" for line in steps))
    write_text_atomic(out / "aux.jsonl", "".join(line + "\n" for line in aux))
    grounding = "".join((out / "library" / r.id / "grounding.jsonl").read_text(encoding="utf-8")
                        for r in records if (out / "library" / r.id / "grounding.jsonl").exists())
    write_text_atomic(out / "grounding.jsonl", grounding)
    manifest = {
        "schema_version": DATASET_VERSION,
        "config": config.identity(),
        "versions": {"mage": __version__, "python": platform.python_version()},
        "counts": {"appliances": len(records), "pages": sum(r.pages for r in records),
                   "parts": sum(r.parts for r in records), "tasks": len(tasks), "closed_loop": len(steps), "aux": len(aux),
                   "grounding": grounding.count("\n"), "observations": len(images),
                   "tasks_by_split": dict(sorted(counts["tasks"].items())),
                   "closed_loop_by_split": dict(sorted(counts["closed_loop"].items())),
                   "disturbances": dict(sorted(counts["kinds"].items()))},
        "files": {name: sha256_file(out / name) for name in ("tasks.jsonl", "closed_loop.jsonl", "aux.jsonl",
                                                        "grounding.jsonl", "library/index.jsonl")},
    }
    write_json(out / "dataset.json", manifest)
    return manifest
