"""Shared CLI helpers: stderr logging, exit codes, input path expansion."""

from __future__ import annotations

import glob
from pathlib import Path
from typing import Iterable

import typer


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
