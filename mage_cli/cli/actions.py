"""`mage actions`: the action vocabulary, as a table or as its JSON Schema."""

from __future__ import annotations

import json
from typing import Annotated

import typer


def actions(schema: Annotated[bool, typer.Option("--schema", help="Print the JSON Schema instead.")] = False) -> None:
    """List every action with its typed parameters."""
    from mage_cli.plan.vocabulary import VOCABULARY, action_schema

    if schema:
        typer.echo(json.dumps(action_schema(), indent=2))
        return
    for spec in VOCABULARY.values():
        params = ", ".join(f"{p}:{t}" for p, t in spec.params)
        typer.echo(f"{spec.name}({params})".ljust(52) + f"{spec.group:<10} {spec.description}")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("actions")(actions)
