"""`mage dataset build`: the UseAppliance-scale dataset (library, tasks, closed-loop steps) in one command."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Optional

import typer
from tqdm import tqdm

from mage_cli.cli.console import log
from mage_cli.library.registry import ALL_CATEGORIES, category_module
from mage_cli.synth.dataset import DatasetConfig, build_dataset

dataset_app = typer.Typer(help="Build datasets from the appliance library.", no_args_is_help=True)


@dataset_app.command("build")
def build(
    out: Annotated[Path, typer.Option("--out", "-o", help="Dataset folder (the library part resumes).")],
    count: Annotated[int, typer.Option(help="Appliance instances (the paper: 2,120).")] = 2120,
    tasks: Annotated[int, typer.Option(help="Tasks per appliance.")] = 26,
    seed: Annotated[int, typer.Option(help="Seed; same seed, same bytes.")] = 0,
    categories: Annotated[Optional[str], typer.Option(help="Comma-separated subset of categories.")] = None,
    jobs: Annotated[int, typer.Option(help="Worker processes (default: CPU count).")] = 0,
    manuals: Annotated[bool, typer.Option("--manuals/--no-manuals", help="Render manuals.")] = True,
    images: Annotated[bool, typer.Option("--images/--no-images", help="Render page images.")] = True,
    boxes: Annotated[bool, typer.Option("--boxes/--no-boxes", help="Render views and write exact part boxes.")] = True,
    split: Annotated[str, typer.Option(help="all: from index 0 (a benchmark category's first instances are its held-out bench ones); train: leave those out, so a small library trains on every category.")] = "all",
    observations: Annotated[Optional[bool], typer.Option(
        "--observations/--no-observations",
        help="Render the observation image of every task's initial state and closed-loop state into "
             "DIR/observations (default: on when pybullet is installed and page images are on).")] = None,
) -> None:
    """Build library + tasks.jsonl + closed_loop.jsonl + dataset.json (counts, seed, versions, checksums)."""
    from mage_cli.synth.dataset import pybullet_available

    names = tuple(c.strip() for c in categories.split(",")) if categories else ALL_CATEGORIES
    for name in names:
        category_module(name)
    if observations is None:
        observations = images and pybullet_available()
    config = DatasetConfig(out=out, count=count, tasks_per_appliance=tasks, seed=seed, categories=names,
                           manuals=manuals, images=images, jobs=jobs or os.cpu_count() or 1, boxes=boxes,
                           observations=observations, split=split)
    bars = {"library": tqdm(total=count, desc="library", unit="inst"),
            "tasks": tqdm(total=count, desc="tasks", unit="appl")}
    manifest = build_dataset(config, lambda stage, n: bars[stage].update(n))
    for bar in bars.values():
        bar.close()
    c = manifest["counts"]
    log(f"{c['appliances']} appliances, {c['tasks']} tasks {c['tasks_by_split']}, "
        f"{c['closed_loop']} closed-loop steps {c['disturbances']}, {c['observations']} observation images -> {out}")


@dataset_app.command("export")
def export(
    dataset: Annotated[Path, typer.Argument(help="Dataset folder from `mage dataset build`.")],
    out: Annotated[Path, typer.Option("--out", "-o", help="ShareGPT/LLaVA JSON file to write.")],
    split: Annotated[str, typer.Option(help="Which split to export: train, validation, bench or all.")] = "train",
    pages: Annotated[bool, typer.Option("--pages/--no-pages", help="Attach each appliance's manual page images.")] = True,
) -> None:
    """Export tasks, closed-loop steps and aux samples as the ShareGPT/LLaVA JSON list the authors release."""
    from mage_cli.synth.export import export_sharegpt
    from mage_cli.synth.jsonl import read_record_file

    records = []
    for name, schema in (("tasks.jsonl", "task"), ("closed_loop.jsonl", "closed_loop"), ("aux.jsonl", "aux")):
        path = dataset / name
        if path.exists():
            records += [r for r in read_record_file(str(path), schema) if split == "all" or r["split"] == split]

    for record in records:  # alignment samples name a view; export the rendered image's path
        image = record.get("image")
        if image and "kind" in record and "/" not in image:
            record["image"] = str(dataset / "library" / record["appliance"] / "views" / record["appliance"] / f"{image}.png")
        elif image and not Path(image).is_absolute():  # observations are stored relative to the dataset
            record["image"] = str(dataset / image)

    def pages_for(record: dict) -> list[str]:
        folder = dataset / "library" / record["appliance"] / "pages"
        return [str(p) for p in sorted(folder.glob("page-*.png"))] if pages else []

    count = export_sharegpt(records, out, pages_for=pages_for)
    log(f"wrote {count} ShareGPT samples ({split}) to {out}")


def register(app: typer.Typer) -> None:
    """Add the command group to the app."""
    app.add_typer(dataset_app, name="dataset")
