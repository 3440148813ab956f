"""`mage dataset build`: the UseAppliance-scale dataset (library, tasks, closed-loop steps) in one command."""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Annotated

import typer

from mage_cli.cli.console import check_output_dir, check_output_file, confirm_size, log
from mage_cli.cli.options import derive
from mage_cli.errors import MageError
from mage_cli.extras import check_installed
from mage_cli.synth.config import DatasetConfig

EXPORT_FORMATS = ("sharegpt", "hf")
MAX_COUNT = 100_000  # appliances one build makes without --yes (the paper: 2,120)
MAX_TASKS = 1_000_000  # tasks in all without --yes (the paper: about 55,000)

dataset_app = typer.Typer(help="Build datasets from the appliance library.", no_args_is_help=True)


@dataset_app.command("build")
@derive
def build(
    config: DatasetConfig,
    yes: Annotated[bool, typer.Option("--yes", help=f"Run even above {MAX_COUNT:,} appliances or {MAX_TASKS:,} tasks.")] = False,
) -> None:
    """Build library + tasks.jsonl + closed_loop.jsonl + dataset.json (counts, seed, versions, checksums)."""
    from tqdm import tqdm

    from mage_cli.synth.dataset import build_dataset

    out, count, tasks = config.out, config.library.count, config.tasks_per_appliance
    check_output_dir(out)
    config.library.run.check()
    confirm_size(count, MAX_COUNT, "appliances", yes)
    confirm_size(count * tasks, MAX_TASKS, f"tasks ({count:,} appliances x {tasks:,})", yes, "--count x --tasks")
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
    out: Annotated[Path, typer.Option("--out", "-o", help="sharegpt: the JSON file to write (OUT.meta beside it); "
                                                          "hf: the folder to write (new or empty).")],
    format: Annotated[str, typer.Option("--format", help="sharegpt (the authors' trainer) or hf (a Hugging Face "
                                                          "datasets folder: Parquet shards, image features, card).")] = "sharegpt",
    split: Annotated[str, typer.Option(help="sharegpt: which split to export: train, validation, bench or all "
                                            "(hf writes every split).")] = "train",
    pages: Annotated[bool, typer.Option("--pages/--no-pages", help="sharegpt: attach each appliance's manual page images.")] = True,
    absolute_paths: Annotated[bool, typer.Option(
        "--absolute-paths", help="sharegpt: write absolute image paths (default: relative to the dataset root, so "
                                 "pass DATASET as the trainer's --image_folder).")] = False,
) -> None:
    """Export the dataset: as the ShareGPT/LLaVA JSON list the authors' trainer reads (open-loop, closed-loop,
    grounding and aux samples; image paths relative to DATASET unless --absolute-paths; OUT.meta says
    which), or with --format hf as a Hugging Face `datasets` folder that `datasets.load_dataset(OUT, CONFIG)`
    reads."""
    kind = format.strip().lower()
    if kind not in EXPORT_FORMATS:
        close = difflib.get_close_matches(kind, EXPORT_FORMATS, n=1)
        raise MageError(f"unknown export format {format!r}", where="--format",
                        fix=(f"did you mean {close[0]!r}? " if close else "") + f"use {' or '.join(EXPORT_FORMATS)}")
    if kind == "hf":
        check_output_dir(out)
        check_installed("mage dataset export --format hf", "datasets", "pyarrow")  # one line before any work
        from mage_cli.synth.hf_export import export_hf

        summary = export_hf(dataset, out)
        counts = "; ".join(f"{config}: " + ", ".join(f"{n} {split}" for split, n in by_split.items())
                           for config, by_split in summary.counts.items())
        log(f"wrote {len(summary.files)} Parquet shards ({counts}) and the dataset card to {out}")
        return
    check_output_file(out)  # /proc/x or a path under a file: refused before the export reads anything
    from mage_cli.synth.export import export_dataset

    summary = export_dataset(dataset, out, split=split, pages=pages, absolute_paths=absolute_paths)
    counts = ", ".join(f"{n} {name}" for name, n in summary.objectives.items() if n)
    paths = "absolute image paths" if summary.absolute_paths else f"image paths relative to {dataset} (--image_folder)"
    log(f"wrote {summary.samples} ShareGPT samples ({split}: {counts}; {paths}) to {out}")


def register(app: typer.Typer) -> None:
    """Add the command group to the app."""
    app.add_typer(dataset_app, name="dataset")
