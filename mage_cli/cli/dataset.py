"""`mage dataset build`: the UseAppliance-scale dataset (library, tasks, closed-loop steps) in one command."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import check_output_dir, check_output_file, confirm_size, log

MAX_COUNT = 100_000  # appliances one build makes without --yes (the paper: 2,120)
MAX_TASKS = 1_000_000  # tasks in all without --yes (the paper: about 55,000)

dataset_app = typer.Typer(help="Build datasets from the appliance library.", no_args_is_help=True)


@dataset_app.command("build")
def build(
    out: Annotated[Path, typer.Option("--out", "-o", help="Dataset folder (the library part resumes).")],
    count: Annotated[int, typer.Option(min=1, help="Appliance instances (the paper: 2,120).")] = 2120,
    tasks: Annotated[int, typer.Option(min=1, help="Tasks per appliance.")] = 26,
    seed: Annotated[int, typer.Option(help="Seed; same seed, same bytes.")] = 0,
    categories: Annotated[Optional[str], typer.Option(help="Comma-separated subset of categories.")] = None,
    jobs: Annotated[int, typer.Option(min=0, help="Worker processes (0: the CPU count).")] = 0,
    manuals: Annotated[bool, typer.Option("--manuals/--no-manuals", help="Render manuals.")] = True,
    images: Annotated[bool, typer.Option("--images/--no-images", help="Render page images.")] = True,
    boxes: Annotated[bool, typer.Option("--boxes/--no-boxes", help="Render views and write exact part boxes.")] = True,
    split: Annotated[str, typer.Option(help="all: from index 0 (a benchmark category's first instances are its held-out bench ones); train: leave those out, so a small library trains on every category.")] = "all",
    observations: Annotated[Optional[bool], typer.Option(
        "--observations/--no-observations",
        help="Render the observation image of every task's initial state and closed-loop state into "
             "DIR/observations (default: on when pybullet is installed and page images are on).")] = None,
    yes: Annotated[bool, typer.Option("--yes", help=f"Run even above {MAX_COUNT:,} appliances or {MAX_TASKS:,} tasks.")] = False,
) -> None:
    """Build library + tasks.jsonl + closed_loop.jsonl + dataset.json (counts, seed, versions, checksums)."""
    from tqdm import tqdm

    from mage_cli.library.registry import ALL_CATEGORIES, category_module
    from mage_cli.synth.dataset import DatasetConfig, build_dataset, pybullet_available

    check_output_dir(out)
    confirm_size(count, MAX_COUNT, "appliances", yes)
    confirm_size(count * tasks, MAX_TASKS, f"tasks ({count:,} appliances x {tasks:,})", yes, "--count x --tasks")
    names = tuple(c.strip() for c in categories.split(",") if c.strip()) if categories else ALL_CATEGORIES
    if not names:
        from mage_cli.errors import ResolveError

        raise ResolveError("--categories names no category", where="--categories", fix="see `mage library categories`")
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
    out: Annotated[Path, typer.Option("--out", "-o", help="ShareGPT/LLaVA JSON file to write (OUT.meta beside it).")],
    split: Annotated[str, typer.Option(help="Which split to export: train, validation, bench or all.")] = "train",
    pages: Annotated[bool, typer.Option("--pages/--no-pages", help="Attach each appliance's manual page images.")] = True,
    absolute_paths: Annotated[bool, typer.Option(
        "--absolute-paths", help="Write absolute image paths (default: relative to the dataset root, so pass "
                                 "DATASET as the trainer's --image_folder).")] = False,
) -> None:
    """Export open-loop, closed-loop, grounding and aux samples as the ShareGPT/LLaVA JSON list the authors'
    trainer reads. Image paths are relative to DATASET unless --absolute-paths; OUT.meta says which."""
    check_output_file(out)  # /proc/x or a path under a file: refused before the export reads anything
    from mage_cli.synth.export import export_dataset

    summary = export_dataset(dataset, out, split=split, pages=pages, absolute_paths=absolute_paths)
    counts = ", ".join(f"{n} {name}" for name, n in summary.objectives.items() if n)
    paths = "absolute image paths" if summary.absolute_paths else f"image paths relative to {dataset} (--image_folder)"
    log(f"wrote {summary.samples} ShareGPT samples ({split}: {counts}; {paths}) to {out}")


def register(app: typer.Typer) -> None:
    """Add the command group to the app."""
    app.add_typer(dataset_app, name="dataset")
