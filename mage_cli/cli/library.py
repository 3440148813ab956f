"""`mage library ...`: list categories, show one instance, generate a library with manuals."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import check_output_dir, confirm_size, log

MAX_INDEX = 99_999  # instance ids have five digits (microwave_00017)
MAX_COUNT = 100_000  # instances one `generate` makes without --yes (the paper's library: 2,120)
from mage_cli.fileio import json_line

library_app = typer.Typer(help="The appliance library: 22 categories, a variant generator, manuals.",
                          no_args_is_help=True)


def _categories(value: Optional[str]) -> tuple[str, ...]:
    """The chosen categories (all when none are named); unknown names raise with "did you mean"."""
    from mage_cli.library.registry import ALL_CATEGORIES, category_module

    if value is None:
        return ALL_CATEGORIES
    names = tuple(v.strip().replace("-", "_") for v in value.split(",") if v.strip())
    if not names:  # "--categories ," would build nothing and say it succeeded
        from mage_cli.errors import ResolveError

        raise ResolveError("--categories names no category", where="--categories", fix="see `mage library categories`")
    for name in names:
        category_module(name)  # unknown names raise with "did you mean"
    return names


@library_app.command("categories")
def categories(as_json: Annotated[bool, typer.Option("--json", help="One JSON record per line.")] = False) -> None:
    """List the library's categories (benchmark ones first)."""
    from mage_cli.library.registry import ALL_CATEGORIES, BENCHMARK_CATEGORIES, category_module

    for name in ALL_CATEGORIES:
        module = category_module(name)
        record = {"category": name, "benchmark": name in BENCHMARK_CATEGORIES,
                  "display_name": getattr(module, "DISPLAY_NAME", name)}
        if as_json:
            typer.echo(json_line(record, ensure_ascii=True))
        else:
            typer.echo(f"{name:<18} {'bench' if record['benchmark'] else 'train'}  {record['display_name']}")


@library_app.command("show")
def show(
    category: Annotated[str, typer.Argument(help="Category, e.g. microwave.")],
    index: Annotated[int, typer.Option(min=0, max=MAX_INDEX, help="Instance index within the category.")] = 0,
    seed: Annotated[int, typer.Option(help="Library seed.")] = 0,
) -> None:
    """Print one generated instance as HAG YAML (e.g. `mage library show toaster --index 9 > toaster.yaml`)."""
    from mage_cli.hag.yamlio import dump_yaml
    from mage_cli.library.variants import build_instance

    name = _categories(category)[0]
    typer.echo(dump_yaml(build_instance(name, index, seed)), nl=False)


@library_app.command("generate")
def generate(
    out: Annotated[Path, typer.Option("--out", "-o", help="Library folder to write (resumes if it exists).")],
    count: Annotated[int, typer.Option(min=1, help="Number of instances, spread evenly over the categories.")] = 2120,
    seed: Annotated[int, typer.Option(help="Library seed; same seed, same bytes.")] = 0,
    categories_: Annotated[Optional[str], typer.Option("--categories", help="Comma-separated subset.")] = None,
    jobs: Annotated[int, typer.Option(min=0, help="Worker processes (0: the CPU count).")] = 0,
    manuals: Annotated[bool, typer.Option("--manuals/--no-manuals", help="Render the PDF manual and pages.")] = True,
    images: Annotated[bool, typer.Option("--images/--no-images", help="Render PNG page images.")] = True,
    boxes: Annotated[bool, typer.Option("--boxes/--no-boxes", help="Render views and write exact part boxes (pybullet).")] = False,
    split: Annotated[str, typer.Option(help="all: from index 0 (a benchmark category's first instances are its held-out bench ones); train: leave those out, so a small library trains on every category.")] = "all",
    force: Annotated[bool, typer.Option(help="Rebuild even if the folder holds other settings.")] = False,
    yes: Annotated[bool, typer.Option("--yes", help=f"Run even above {MAX_COUNT:,} instances.")] = False,
) -> None:
    """Generate instances (HAG + manual each) with index.jsonl and library.json; interrupted runs resume."""
    from tqdm import tqdm

    from mage_cli.library.build import BuildConfig, finish_build, iter_build

    check_output_dir(out)
    confirm_size(count, MAX_COUNT, "instances (about 0.1 s and 0.2 MB each with manuals)", yes)
    config = BuildConfig(out=out, count=count, seed=seed, categories=_categories(categories_), manuals=manuals,
                         images=images, jobs=jobs or os.cpu_count() or 1, boxes=boxes, split=split)
    records = []
    for record in tqdm(iter_build(config, force=force), total=count, desc="library", unit="inst", file=None):
        records.append(record)
    manifest = finish_build(config, records)
    resumed = sum(r.resumed for r in records)
    size = sum(r.bytes for r in records)
    log(f"wrote {len(records)} instances ({resumed} resumed), {manifest['counts']['pages']} pages, "
        f"{size / 1e6:.1f} MB to {out}")


@library_app.command("split")
def split(category: Annotated[str, typer.Argument(help="Category.")],
          index: Annotated[int, typer.Argument(min=0, max=MAX_INDEX, help="Instance index.")]) -> None:
    """Print the split (train or bench) of one instance."""
    from mage_cli.library.variants import split_of

    typer.echo(split_of(_categories(category)[0], index))


def register(app: typer.Typer) -> None:
    """Add the command group to the app."""
    app.add_typer(library_app, name="library")
