"""Typer options derived from config dataclasses, so each option is written once, on its field.

    @app.command("train")
    @derive
    def train(config: TrainConfig, max_minutes: Annotated[Optional[float], typer.Option()] = None) -> None:
        ...

`derive` replaces every parameter whose type is a config dataclass by one option (or argument) per
field declared with `mage_cli.config.setting` (nested config fields are offered as their own
fields), keeps the other parameters as they are, and calls the function with the constructed config:
typed-in values go through each field's `parse`, then the class's `from_cli(values)` when it has one
(for defaults that depend on other options), else the constructor. Typer reads a command's
parameters through `inspect.signature` and `typing.get_type_hints`, so the generated function
carries a `__signature__` and `__annotations__` of `Annotated[type, typer.Option(...)]` parameters;
ranges become typer's own checks (a one-line usage error), choices a `click.Choice` through an enum.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import inspect
import types
import typing
from dataclasses import dataclass
from typing import Annotated, Any, Callable, Optional, Union

import typer

from mage_cli.config import UNSET, Setting, field_default, fields_with_settings
from mage_cli.library.config import parse_categories

__all__ = ["build", "derive", "leaves", "parse_categories"]


@dataclass(frozen=True)
class Leaf:
    """One command-line parameter derived from a config field."""

    name: str                      # the Python parameter name typer sees (the field's name)
    setting: Setting
    annotation: Any                # Annotated[type, typer.Option(...) or typer.Argument(...)]
    default: Any                   # inspect.Parameter.empty for a required one


def _is_config(kind: Any) -> bool:
    return isinstance(kind, type) and dataclasses.is_dataclass(kind)


def _optional(kind: Any) -> Any:
    """`X | None` as `Optional[X]`, the spelling typer reads in every version."""
    if typing.get_origin(kind) in (Union, types.UnionType):
        args = [a for a in typing.get_args(kind) if a is not type(None)]
        if len(args) == 1 and len(typing.get_args(kind)) == 2:
            return Optional[args[0]]
    return kind


def _names(name: str, setting: Setting, kind: Any) -> tuple[str, ...]:
    if setting.names:
        return setting.names
    flag = "--" + name.replace("_", "-")
    base = typing.get_args(kind)[0] if typing.get_origin(kind) is Union else kind
    return (f"{flag}/--no-{flag[2:]}",) if base is bool else (flag,)


def _leaf(name: str, setting: Setting, kind: Any, default: Any) -> Leaf:
    kind = _optional(setting.cli_type if setting.cli_type is not None else kind)
    if setting.choices:  # typer turns an Enum into click's Choice: a bad value is a usage error
        choices = enum.Enum(f"{name}_choices", {c: c for c in setting.choices}, type=str)
        optional = typing.get_origin(kind) is Union
        kind = Optional[choices] if optional else choices
        if default not in (None, inspect.Parameter.empty):
            default = choices(default)
    ranges = {k: v for k, v in (("min", setting.min), ("max", setting.max)) if v is not None}
    if setting.argument:
        info = typer.Argument(help=setting.help, **ranges)
    else:
        info = typer.Option(*_names(name, setting, kind), help=setting.help, **ranges)
    return Leaf(name, setting, Annotated[kind, info], default)


def leaves(cls: type, *, _defaults: Any = None, _exclude: tuple[str, ...] = ()) -> list[Leaf]:
    """The command-line parameters of config class `cls`, in field order (nested configs inline)."""
    hints = typing.get_type_hints(cls)
    out: list[Leaf] = []
    for field, setting in fields_with_settings(cls):
        if not setting.cli or field.name in _exclude:
            continue
        kind = hints[field.name]
        default = getattr(_defaults, field.name) if _defaults is not None else field_default(field)
        if _is_config(kind):
            out += leaves(kind, _defaults=default, _exclude=setting.exclude)
            continue
        if setting.cli_default is not UNSET:
            default = setting.cli_default
        elif default is dataclasses.MISSING:
            default = inspect.Parameter.empty
        out.append(_leaf(field.name, setting, kind, default))
    return out


def _build(cls: type, values: dict[str, Any], defaults: Any, exclude: tuple[str, ...], top: bool) -> Any:
    """The config of class `cls` from the typed-in `values` (by leaf name)."""
    hints = typing.get_type_hints(cls)
    given: dict[str, Any] = {}
    for field, setting in fields_with_settings(cls):
        if not setting.cli or field.name in exclude:
            continue  # the class's (or the nested default's) own default
        kind = hints[field.name]
        if _is_config(kind):
            inner = getattr(defaults, field.name) if defaults is not None else field_default(field)
            given[field.name] = _build(kind, values, inner, setting.exclude, top=False)
            continue
        value = values[field.name]
        if isinstance(value, enum.Enum):
            value = value.value
        given[field.name] = setting.parse(value) if setting.parse else value
    if not top and defaults is not None:  # a nested config keeps what the command does not offer
        return dataclasses.replace(defaults, **given)
    from_cli = getattr(cls, "from_cli", None)
    return from_cli(given) if from_cli is not None else cls(**given)


def build(cls: type, values: dict[str, Any]) -> Any:
    """The config of class `cls` from command-line values by parameter name (as `derive` passes them)."""
    return _build(cls, values, None, (), top=True)


def derive(func: Callable[..., Any]) -> Callable[..., Any]:
    """A typer command function: `func` with each config-dataclass parameter replaced by its fields'
    options; the command builds the configs and calls `func` with them (see the module docstring)."""
    hints = typing.get_type_hints(func, include_extras=True)
    signature = inspect.signature(func)
    params: list[inspect.Parameter] = []
    annotations: dict[str, Any] = {}
    configs: dict[str, type] = {}
    plain: list[str] = []

    def add(name: str, annotation: Any, default: Any) -> None:
        if name in annotations:
            raise TypeError(f"{func.__qualname__}: two command-line parameters are called {name!r}")
        annotations[name] = annotation
        params.append(inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=annotation))

    for param in signature.parameters.values():
        kind = hints.get(param.name, param.annotation)
        if _is_config(kind):
            configs[param.name] = kind
            for leaf in leaves(kind):
                add(leaf.name, leaf.annotation, leaf.default)
        else:
            plain.append(param.name)
            add(param.name, kind, param.default)

    @functools.wraps(func)
    def command(**values: Any) -> Any:
        built = {name: build(cls, values) for name, cls in configs.items()}
        return func(**{name: values[name] for name in plain}, **built)

    derived = inspect.Signature(params, return_annotation=signature.return_annotation)
    command.__signature__ = derived  # type: ignore[attr-defined]
    command.__annotations__ = {**annotations, "return": signature.return_annotation}
    del command.__wrapped__  # typer must read the derived signature, not the original function's
    return command
