"""`mage validate FILE...`: schema and semantic checks, one `file:line: message` per problem."""

from __future__ import annotations

from typing import Annotated

import typer

from mage_cli.cli.console import NoInputError, expand_paths, log


def validate(
    files: Annotated[list[str], typer.Argument(help="HAG YAML files, folders or glob patterns (examples/**/*.yaml).")],
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="Print problems only, no summary.")] = False,
) -> int:
    """Check HAG files; print `file:line: message` for each problem and exit 1 if there are any."""
    from mage_cli.hag.io import problems_in_file

    paths = expand_paths(files)
    if not paths:  # an empty folder or a glob matching nothing: "0 files, 0 problems" would read as a pass
        raise NoInputError("no HAG files found (.yaml/.yml)", where=", ".join(files),
                           fix="pass HAG files, a folder holding them, or a glob such as examples/**/*.yaml")
    total = 0
    for path in paths:
        for line in problems_in_file(path):
            typer.echo(line)
            total += 1
    if not quiet:
        log(f"{len(paths)} file(s) checked, {total} problem(s)")
    return 1 if total else 0


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("validate")(validate)
