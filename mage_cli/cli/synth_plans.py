"""`mage synth-plans HAG...`: open-loop tasks with verified plans, one JSON record per line."""

from __future__ import annotations

import random
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import check_output_file, confirm_size, hag_inputs, log, require_endpoint
from mage_cli.errors import MageError



class RewriteFailedError(MageError):
    """The chosen rewriter rewrote nothing."""


MAX_TASKS = 100_000  # tasks one run makes without --yes (the paper's dataset: about 55,000)


def synth_plans(
    hags: Annotated[Optional[list[str]], typer.Argument(help="HAG files, folders or globs; none or '-': read paths from stdin.")] = None,
    tasks: Annotated[int, typer.Option("--tasks", "-n", min=1, help="Tasks per appliance.")] = 25,
    seed: Annotated[int, typer.Option(help="Seed; the same inputs and seed give the same bytes.")] = 0,
    select: Annotated[Optional[list[str]], typer.Option(help="Only templates whose id matches (glob), repeatable.")] = None,
    templates: Annotated[Optional[Path], typer.Option(help="Template folder (default: the shipped templates/).")] = None,
    rewriter: Annotated[str, typer.Option(help="Instruction rewriter: none, builtin, openai.")] = "none",
    endpoint: Annotated[Optional[str], typer.Option(help="OpenAI-compatible endpoint for --rewriter openai.")] = None,
    model: Annotated[Optional[str], typer.Option(help="Model name for --rewriter openai.")] = None,
    out: Annotated[Optional[Path], typer.Option("--out", "-o", help="Write here (atomically) instead of stdout.")] = None,
    yes: Annotated[bool, typer.Option("--yes", help=f"Run even above {MAX_TASKS:,} tasks in all.")] = False,
) -> None:
    """Sample tasks per appliance, fill templates, verify every plan in the simulator, write JSONL."""
    from mage_cli.synth.jsonl import write_records
    from mage_cli.synth.plans import SynthConfig, synthesize_files
    from mage_cli.synth.templates import TEMPLATE_DIR

    check_output_file(out)
    if rewriter == "openai":
        require_endpoint("--rewriter", rewriter, endpoint)
    paths = hag_inputs(hags, "mage synth-plans examples/hag/*.yaml")
    confirm_size(tasks * len(paths), MAX_TASKS, f"tasks ({tasks:,} for each of {len(paths)} appliance(s))", yes, "--tasks")
    config = SynthConfig(tasks_per_appliance=tasks, seed=seed, templates_dir=templates or TEMPLATE_DIR, select=tuple(select or ()))
    records = list(synthesize_files(paths, config))
    if rewriter != "none":
        from mage_cli.synth.rewrite import get_rewriter

        options = {k: v for k, v in (("endpoint", endpoint), ("model", model)) if v}
        chosen = get_rewriter(rewriter, **options)
        fell_back = 0
        for record in records:
            before = getattr(chosen, "failures", 0)
            record["instruction"] = chosen.rewrite(record, random.Random(f"rewrite:{seed}:{record['id']}"))
            if getattr(chosen, "failures", 0) > before:  # the rewriter kept the template text: say so in the record
                fell_back += 1
            else:
                record["rewriter"] = rewriter
        if records and fell_back == len(records):  # not one rewrite: the endpoint is down or wrong
            last = getattr(chosen, "last_error", None)
            raise RewriteFailedError(f"--rewriter {rewriter}: every rewrite failed, nothing written"
                                     + (f"; last: {last.message}" if isinstance(last, MageError) else ""),
                                     where=endpoint or "--endpoint", fix="check --endpoint and --model, or use --rewriter builtin")
        if fell_back:
            log(f"note: {fell_back} of {len(records)} rewrites failed; those records keep the template text")
    count = write_records(records, out)
    steps = [r["steps"] for r in records]
    log(f"{count} tasks from {len(paths)} appliance(s); mean {sum(steps) / max(1, len(steps)):.2f} steps")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("synth-plans")(synth_plans)
