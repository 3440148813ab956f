"""The `mage` command: a thin typer layer over the library; errors become one-line messages."""

from __future__ import annotations

import sys

import click
import typer

from mage_cli import __version__
from mage_cli.cli import actions, annotate, dataset, eval as eval_cmd, inject, library, observe, pending, plan, sim, stats, synth_plans, train, validate, view
from mage_cli.errors import MageError, NotLandedError

app = typer.Typer(
    name="mage",
    help="Manual-grounded appliance manipulation: manuals -> HAGs -> data -> planner -> simulator -> robot.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)

for module in (validate, library, actions, plan, sim, synth_plans, inject, dataset, stats, eval_cmd, train, annotate, view, observe, pending):
    module.register(app)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"mage {__version__}")
        raise typer.Exit()


@app.callback()
def _root(version: bool = typer.Option(False, "--version", callback=_version, is_eager=True,
                                       help="Print the version and exit.")) -> None:
    """Manual-grounded appliance manipulation toolkit."""


def main(argv: list[str] | None = None) -> int:
    """Console entry point: run the app, turning library errors into one line on stderr."""
    try:
        result = app(args=argv, prog_name="mage", standalone_mode=False)
    except NotLandedError as err:
        typer.echo(f"not landed yet: {err.one_line()}", err=True)
        return 2
    except MageError as err:
        typer.echo(f"error: {err.one_line()}", err=True)
        return 1
    except click.exceptions.UsageError as err:
        typer.echo(f"error: {err.format_message()} (see `mage {err.ctx.info_name if err.ctx else ''} --help`)"
                   .replace("mage mage", "mage"), err=True)
        return 2
    except click.exceptions.ClickException as err:
        typer.echo(f"error: {err.format_message()}", err=True)
        return err.exit_code
    except click.exceptions.Abort:
        typer.echo("aborted", err=True)
        return 130
    except BrokenPipeError:
        return 0
    return result if isinstance(result, int) else 0


def run() -> None:
    """`python -m mage_cli` and the console script."""
    sys.exit(main())
