"""Subcommands of the design whose issue has not landed yet: each says so in one line and exits 2."""

from __future__ import annotations

import typer

# command -> (issue number, what it will do)
PENDING: dict[str, tuple[int | None, str]] = {}


def _pending(name: str, issue: int | None, what: str) -> typer.models.CommandFunctionType:
    tracked = f"issue #{issue}" if issue else "no issue filed yet"

    def command(ctx: typer.Context) -> int:
        typer.echo(f"mage {name}: not landed yet ({what}; {tracked})", err=True)
        return 2

    command.__doc__ = f"{what[0].upper()}{what[1:]} [not landed yet: {tracked}]."
    return command


def register(app: typer.Typer) -> None:
    """Add every pending command to the app."""
    for name, (issue, what) in PENDING.items():
        app.command(name, context_settings={"allow_extra_args": True, "ignore_unknown_options": True},
                    add_help_option=False)(_pending(name, issue, what))
