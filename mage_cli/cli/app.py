"""The `mage` command: a thin typer layer over the library; errors become one-line messages.

Start-up matters (every command pays it): the command modules imported here only import typer and
the light `mage_cli.cli.console`; each command imports the library it drives inside its function.
"""

from __future__ import annotations

import sys

import typer

from mage_cli import __version__
from mage_cli.cli import actions, annotate, collect, dataset, eval as eval_cmd, inject, library, observe, pending, plan, review, robot, sim, stats, synth_plans, train, validate, view
from mage_cli.errors import MageError, NotLandedError

app = typer.Typer(
    name="mage",
    help="Manual-grounded appliance manipulation: manuals -> HAGs -> data -> planner -> simulator -> robot.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)

for module in (validate, collect, library, actions, plan, sim, synth_plans, inject, dataset, stats, eval_cmd, train, annotate, review, view, observe, robot, pending):
    module.register(app)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"mage {__version__}")
        raise typer.Exit()


@app.callback()
def _root(version: bool = typer.Option(False, "--version", callback=_version, is_eager=True,
                                       help="Print the version and exit.")) -> None:
    """Manual-grounded appliance manipulation toolkit."""


def _missing_extra(err: ModuleNotFoundError) -> str | None:
    """One line naming the extra to install for a missing optional dependency, or None if it is not one."""
    from mage_cli.extras import missing_extra  # the one module -> extra mapping (pyproject's optional-dependencies)

    found = missing_extra(err)
    return None if found is None else f"error: {found.one_line()}"


def _cli_error_types() -> tuple[type[BaseException], ...]:
    """typer's own usage/command exceptions: recent typer bundles click as `typer._click` and exposes its
    base class publicly as `typer.TyperException`; older typer raised the `click` package's."""
    if hasattr(typer, "TyperException"):
        return (typer.TyperException,)
    import click  # typer < 0.26 depends on click

    return (click.exceptions.ClickException,)


def _usage_line(err: BaseException) -> str:
    """`error: message (see `mage CMD --help`)` for a usage error; the command path comes from its context."""
    message = err.format_message() if hasattr(err, "format_message") else str(err)
    ctx = getattr(err, "ctx", None)
    command = ctx.command_path if ctx is not None and getattr(ctx, "command_path", None) else "mage"
    if not command.startswith("mage"):
        command = "mage"
    return f"error: {' '.join(message.split())} (see `{command} --help`)"


def main(argv: list[str] | None = None) -> int:
    """Console entry point: run the app, turning every expected failure into one line on stderr and an exit
    code (0 ok, 1 a problem with the input or the work, 2 a usage error, 130 interrupted). Safe to call
    repeatedly in one process (the app holds no per-run state)."""
    cli_errors = _cli_error_types()
    try:
        result = app(args=argv, prog_name="mage", standalone_mode=False)
    except NotLandedError as err:
        typer.echo(f"not landed yet: {err.one_line()}", err=True)
        return 2
    except MageError as err:
        typer.echo(f"error: {err.one_line()}", err=True)
        return 1
    except cli_errors as err:
        code = getattr(err, "exit_code", 1)
        if type(err).__name__ == "NoArgsIsHelpError":  # bare `mage` / `mage library`: the help is the answer
            typer.echo(err.format_message())
            return 0
        if code == 2:  # UsageError and its subclasses (missing/bad parameter, no such option or command)
            typer.echo(_usage_line(err), err=True)
        else:
            typer.echo(f"error: {' '.join(err.format_message().split())}", err=True)
        return code
    except typer.Abort:
        typer.echo("aborted", err=True)
        return 130
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        return 130
    except BrokenPipeError:
        return 0
    except ModuleNotFoundError as err:
        line = _missing_extra(err)
        if line is None:
            raise
        typer.echo(line, err=True)
        return 1
    except UnicodeDecodeError as err:  # last resort: a binary input the command's own checks did not meet
        typer.echo(f"error: an input is not UTF-8 text ({err.reason} at byte {err.start}) (fix: pass text files)", err=True)
        return 1
    except OSError as err:  # last resort: the command's own path checks come first and say more
        if err.filename is None:
            raise
        typer.echo(f"error: {err.filename}: {err.strerror or err} (fix: check the path)", err=True)
        return 1
    return result if isinstance(result, int) else 0


def run() -> None:
    """`python -m mage_cli` and the console script."""
    sys.exit(main())
