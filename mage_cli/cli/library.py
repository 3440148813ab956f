"""`mage library ...`: list categories, show one instance, generate a library with manuals."""

from __future__ import annotations

from typing import Annotated

import typer

from mage_cli.cli.console import check_output_dir, confirm_size, log
from mage_cli.cli.options import derive
from mage_cli.library.config import BuildConfig, parse_categories

MAX_INDEX = 99_999  # instance ids have five digits (microwave_00017)
MAX_COUNT = 100_000  # instances one `generate` makes without --yes (the paper's library: 2,120)
from mage_cli.fileio import json_line

library_app = typer.Typer(help="The appliance library: 22 categories, a variant generator, manuals.",
                          no_args_is_help=True)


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
    from mage_cli.fileio import dump_yaml
    from mage_cli.library.variants import build_instance

    name = parse_categories(category)[0]
    typer.echo(dump_yaml(build_instance(name, index, seed)), nl=False)


@library_app.command("generate")
@derive
def generate(
    config: BuildConfig,
    force: Annotated[bool, typer.Option(help="Rebuild even if the folder holds other settings.")] = False,
    yes: Annotated[bool, typer.Option("--yes", help=f"Run even above {MAX_COUNT:,} instances.")] = False,
) -> None:
    """Generate instances (HAG + manual each) with index.jsonl and library.json; interrupted runs resume."""
    from tqdm import tqdm

    from mage_cli.library.build import finish_build, iter_build

    out, count = config.out, config.count
    check_output_dir(out)
    config.run.check()
    confirm_size(count, MAX_COUNT, "instances (about 0.1 s and 0.2 MB each with manuals)", yes)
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

    typer.echo(split_of(parse_categories(category)[0], index))


def register(app: typer.Typer) -> None:
    """Add the command group to the app."""
    app.add_typer(library_app, name="library")
