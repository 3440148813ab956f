"""`synth-plans` as a library: tasks for many appliances, deterministic per (seed, appliance, task)."""

from __future__ import annotations

import fnmatch
import random
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Iterator

from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.synth.tasks import TASK_VERSION, NotApplicable, TaskSynthesizer
from mage_cli.synth.templates import TEMPLATE_DIR, TemplateError, templates_for

MAX_DRAWS = 12


@dataclass(frozen=True)
class SynthConfig:
    """How many tasks per appliance, from which seed and templates."""

    tasks_per_appliance: int = 25
    seed: int = 0
    templates_dir: Path = TEMPLATE_DIR
    select: tuple[str, ...] = ()  # fnmatch patterns over template ids; empty = all


def tasks_for_hag(hag: Hag, config: SynthConfig, hag_path: str | None = None) -> list[dict[str, Any]]:
    """All task records of one appliance, in order."""
    # a HAG of a category without templates (a real panel's) gets the generic ones, drawn from the HAG itself
    tset = templates_for(hag.category, Path(config.templates_dir), generic=True)
    synth = TaskSynthesizer(hag, tset)
    usable = [t for t in tset.templates if synth.applicable(t)
              and (not config.select or any(fnmatch.fnmatch(t.id, p) for p in config.select))]
    if not usable:
        raise TemplateError(f"no template applies to {hag.id}", where=tset.source,
                            fix="check --select, or add templates for this category")
    weights = [t.weight for t in usable]
    records = []
    for k in range(config.tasks_per_appliance):
        rng = random.Random(f"synth:{config.seed}:{hag.id}:{k}")
        for _ in range(MAX_DRAWS):
            template = rng.choices(usable, weights)[0]
            try:
                body = synth.sample(rng, template)
                break
            except NotApplicable:
                continue
        else:
            continue  # this task slot found nothing to do; the slot stays empty (counted in stats)
        record = {"schema_version": TASK_VERSION, "id": f"{hag.id}-t{k:04d}", "appliance": hag.id,
                  "category": hag.category, "split": hag.split}
        if hag_path is not None:
            record["hag"] = hag_path
        record.update(body)
        records.append(record)
    return records


def synthesize_files(paths: Iterable[Path], config: SynthConfig) -> Iterator[dict[str, Any]]:
    """Task records for HAG files, file by file."""
    for path in paths:
        yield from tasks_for_hag(load_hag(path), config, str(path))


def synthesize_dicts(hags: Iterable[dict[str, Any]], config: SynthConfig) -> Iterator[dict[str, Any]]:
    """Task records for in-memory HAG documents (the library generator's)."""
    for data in hags:
        yield from tasks_for_hag(load_hag_dict(data, data.get("id", "<memory>")), config)
