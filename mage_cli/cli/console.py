"""Shared CLI helpers: stderr logging, exit codes, input path expansion."""

from __future__ import annotations

import glob
import sys
from pathlib import Path
from typing import Iterable

import typer

from mage_cli.errors import MageError


class NoInputError(MageError):
    """No input files were given."""


def log(message: str) -> None:
    """A log line on stderr (data goes to stdout)."""
    typer.echo(message, err=True)


def expand_paths(items: Iterable[str], suffixes: tuple[str, ...] = (".yaml", ".yml")) -> list[Path]:
    """Files named directly, by a glob pattern (`**` included, even unexpanded by the shell), or under a folder."""
    out: list[Path] = []
    for item in items:
        path = Path(item)
        if path.is_dir():
            out.extend(sorted(p for p in path.rglob("*") if p.suffix in suffixes and p.is_file()))
        elif any(ch in item for ch in "*?[") and not path.exists():
            matches = sorted(glob.glob(item, recursive=True))
            out.extend(Path(m) for m in matches if Path(m).is_file())
            if not matches:
                out.append(path)  # reported as missing by the caller
        else:
            out.append(path)
    return list(dict.fromkeys(out))


def hag_inputs(items: list[str] | None, example: str) -> list[Path]:
    """HAG paths from arguments, or from stdin when none (or '-') are given; refuses an empty input."""
    given = list(items or [])
    if not given or given == ["-"]:
        given = [line.strip() for line in sys.stdin if line.strip()]
    paths = expand_paths(given)
    if not paths:
        raise NoInputError("no HAG files given", fix=f"pass HAG paths, e.g. `{example}`")
    return paths
