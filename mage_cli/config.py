"""Config dataclasses as the one source of each option: `setting()` declares a field together with what
the command line needs to offer it (help text, option names, range, choices, how a typed-in value
becomes the field's value).

The library's configs (`TrainConfig`, `BuildConfig`, `DatasetConfig`, `EvalConfig`, the planners'
options) declare their fields with `setting()`; `mage_cli.cli.options` turns those fields into typer
options, so a default or a help text is written once, next to the field it describes. This module is
standard library only: the CLI reads these declarations when it starts, before any heavy import.
"""

from __future__ import annotations

import dataclasses
from dataclasses import MISSING, dataclass
from typing import Any, Callable, Iterator

KEY = "mage.setting"  # the field-metadata key that holds a field's `Setting`


class _Unset:
    """`cli_default` not given: the command line's default is the field's."""

    def __repr__(self) -> str:
        return "UNSET"


UNSET: Any = _Unset()  # not dataclasses.MISSING, which a dataclass default cannot be


@dataclass(frozen=True)
class Setting:
    """How one config field is offered on the command line.

    `names` are the option's spellings (default `--field-name`, and `--x/--no-x` for a bool);
    `cli_type` and `cli_default` are what the command line reads when they differ from the field's
    type and default (a `Path` for a `str` field, `None` for "decided from other options");
    `parse` turns the value typed in into the field's value (it may raise a `MageError`).
    A nested config field (a dataclass) is offered as its own fields, less those in `exclude`.
    """

    help: str = ""
    names: tuple[str, ...] = ()
    argument: bool = False
    min: float | None = None
    max: float | None = None
    choices: tuple[str, ...] = ()
    cli: bool = True
    cli_type: Any = None
    cli_default: Any = UNSET
    parse: Callable[[Any], Any] | None = None
    exclude: tuple[str, ...] = ()


def setting(default: Any = MISSING, *, help: str = "", names: tuple[str, ...] = (), argument: bool = False,
            min: float | None = None, max: float | None = None, choices: tuple[str, ...] = (), cli: bool = True,
            cli_type: Any = None, cli_default: Any = UNSET, parse: Callable[[Any], Any] | None = None,
            exclude: tuple[str, ...] = (), default_factory: Callable[[], Any] | Any = MISSING,
            compare: bool = True) -> Any:
    """A dataclass field carrying its command-line `Setting` (see there for the arguments)."""
    meta = {KEY: Setting(help=help, names=tuple(names), argument=argument, min=min, max=max, choices=tuple(choices),
                         cli=cli, cli_type=cli_type, cli_default=cli_default, parse=parse, exclude=tuple(exclude))}
    return dataclasses.field(default=default, default_factory=default_factory, metadata=meta, compare=compare)


def setting_of(field: dataclasses.Field) -> Setting:
    """The field's `Setting`; a field declared without one is not offered on the command line."""
    return field.metadata.get(KEY) or Setting(cli=False)


def fields_with_settings(cls: type) -> Iterator[tuple[dataclasses.Field, Setting]]:
    """(field, setting) of every field of a config dataclass, in declaration order."""
    for field in dataclasses.fields(cls):
        yield field, setting_of(field)


def field_default(field: dataclasses.Field) -> Any:
    """The field's default value (MISSING for a required field)."""
    if field.default is not MISSING:
        return field.default
    if field.default_factory is not MISSING:
        return field.default_factory()
    return MISSING
