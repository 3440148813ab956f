"""`mage inject PLANS.jsonl`: closed-loop disturbance records with corrective actions."""

from __future__ import annotations

import random
import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import NoInputError, check_input_dir, check_output_file, log
from mage_cli.errors import MageError


class MissingHagError(MageError):
    """A task names an appliance whose HAG cannot be found."""


def inject(
    plans: Annotated[str, typer.Argument(help="Task JSONL from `mage synth-plans` ('-' for stdin).")] = "-",
    library: Annotated[Optional[Path], typer.Option(help="Library folder with <appliance>/hag.yaml (else each record's `hag` path).")] = None,
    seed: Annotated[int, typer.Option(help="Seed; same inputs and seed, same bytes.")] = 0,
    none_share: Annotated[float, typer.Option(min=0.0, max=1.0, help="Share of tasks that also give a no-disturbance step (0 to 1).")] = 0.3,
    out: Annotated[Optional[Path], typer.Option("--out", "-o", help="Write here (atomically) instead of stdout.")] = None,
) -> None:
    """For intermediate plan steps, inject a binary flip, mis-touch or rotation deviation and write the fix."""
    from mage_cli.hag.io import load_hag
    from mage_cli.synth.inject import Injector
    from mage_cli.synth.jsonl import read_record_file, write_records

    check_output_file(out)
    if library is not None:
        check_input_dir(library, "library", "pass the folder of `mage library generate --out`")
    if plans == "-" and (sys.stdin is None or sys.stdin.closed or sys.stdin.isatty()):
        raise NoInputError("no task JSONL given", fix="pass the file of `mage synth-plans --out`, or pipe it in")
    tasks = read_record_file(plans, "task")
    if not tasks:  # zero closed-loop steps is never what an empty input meant
        raise NoInputError("no tasks in the input", where="<stdin>" if plans == "-" else plans,
                           fix="pass the task JSONL written by `mage synth-plans`")
    injectors: dict[str, Injector] = {}
    records = []
    for task in tasks:
        key = task["appliance"]
        if key not in injectors:
            path = library / key / "hag.yaml" if library else Path(task.get("hag", ""))
            if not path.is_file():
                raise MissingHagError(f"no HAG for appliance {key!r} at {path}", where=f"{plans}:{task['id']}",
                                      fix="pass --library DIR, or keep the `hag` paths of synth-plans valid")
            injectors[key] = Injector(load_hag(path), none_share=none_share)
        records += injectors[key].records(task, random.Random(f"inject:{seed}:{task['id']}"))
    count = write_records(records, out)
    kinds: dict[str, int] = {}
    for record in records:
        kinds[record["disturbance"]["kind"]] = kinds.get(record["disturbance"]["kind"], 0) + 1
    log(f"{count} closed-loop steps from {len(tasks)} tasks: {kinds}")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("inject")(inject)
