"""`mage stats DATASET`: the paper's Table 1 (by split, by category), optionally as JSON and with plots."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import check_input_dir, check_output_dir, log


def stats(
    dataset: Annotated[Path, typer.Argument(help="Dataset folder: library/, tasks.jsonl, closed_loop.jsonl, "
                                                 "aux.jsonl (optional).")],
    plots: Annotated[Optional[Path], typer.Option("--plots", help="Also write PNG plots to this folder.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the statistics as JSON instead of tables.")] = False,
) -> int:
    """Print dataset statistics: manuals, pages, parts, boxes, tasks, plan lengths, closed-loop steps."""
    from mage_cli.synth.stats import dataset_stats, format_table, write_plots

    check_input_dir(dataset, "dataset", "pass the folder of `mage dataset build --out`")
    check_output_dir(plots, "--plots")
    result = dataset_stats(dataset)
    for name, found in result["files"].items():
        if not found:
            log(f"note: no {name} file in {dataset}; its counts are 0")
    if as_json:
        typer.echo(json.dumps(result, indent=2, ensure_ascii=False))
    else:
        typer.echo(format_table(result), nl=False)
    if plots is not None:
        written = write_plots(result, plots)
        log(f"wrote {len(written)} plot(s) to {plots}")
    return 0


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("stats")(stats)
