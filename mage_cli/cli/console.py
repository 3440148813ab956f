"""Shared CLI helpers: stderr logging, exit codes, input path expansion."""

from __future__ import annotations

import glob
import os
import sys
import tempfile
from pathlib import Path
from typing import Iterable

import typer

from mage_cli.errors import MageError


class NoInputError(MageError):
    """No input files were given."""


class OutputPathError(MageError):
    """An output path cannot be written (checked before any work starts)."""


class InputPathError(MageError):
    """An input path is missing, of the wrong kind, or not text."""


class TooLargeError(MageError):
    """A run would be far larger than anyone means by accident; `--yes` confirms it."""


def _nearest_existing(path: Path) -> Path:
    """PATH itself or its closest ancestor that exists (the folder the first mkdir will write in)."""
    current = Path(os.path.abspath(path))
    while not current.exists() and current != current.parent:
        current = current.parent
    return current


def _probe(folder: Path, path: Path, option: str) -> None:
    """Create and remove a file in FOLDER: the only reliable test (root passes os.access on /proc)."""
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".mage-probe-")
        os.close(fd)
        os.unlink(tmp)
    except OSError as err:
        raise OutputPathError(f"{option} cannot be written: {folder} does not accept new files ({err.strerror})",
                              where=str(path), fix=f"pass a {option} path in a writable folder") from None


def check_output_file(path: Path | None, option: str = "--out") -> None:
    """Refuse an output file path that cannot be written: a folder, a path under a file, an unwritable place."""
    if path is None:
        return
    if path.is_dir():
        raise OutputPathError(f"{option} is a folder; a file is expected", where=str(path),
                              fix=f"name a file, e.g. {option} {path / 'out.jsonl'}")
    base = _nearest_existing(path.parent)
    if not base.is_dir():
        raise OutputPathError(f"{option} lies under {base}, which is a file, not a folder", where=str(path),
                              fix=f"pass a {option} path whose folders are folders")
    _probe(base, path, option)


def check_output_dir(path: Path | None, option: str = "--out") -> None:
    """Refuse an output folder that cannot be written: an existing file, a path under a file, an unwritable place."""
    if path is None:
        return
    if path.exists() and not path.is_dir():
        raise OutputPathError(f"{option} is an existing file; a folder is expected", where=str(path),
                              fix=f"pass a new or existing folder as {option}")
    base = _nearest_existing(path)
    if not base.is_dir():
        raise OutputPathError(f"{option} lies under {base}, which is a file, not a folder", where=str(path),
                              fix=f"pass a {option} path whose folders are folders")
    _probe(base, path, option)


def check_input_dir(path: Path, what: str, fix: str) -> None:
    """Refuse a missing input folder (or a file given where a folder is expected)."""
    if not path.exists():
        raise InputPathError(f"no such {what} folder", where=str(path), fix=fix)
    if not path.is_dir():
        raise InputPathError(f"not a folder; a {what} folder is expected", where=str(path), fix=fix)


def read_text_input(path: Path | None, what: str) -> tuple[str, str]:
    """(text, source name) of a text input file, or of stdin when PATH is None; missing, folder, binary
    and (for stdin) terminal or closed inputs are one-line errors."""
    if path is None:
        if sys.stdin is None or sys.stdin.closed:
            raise NoInputError(f"no {what} given and stdin is closed", fix=f"pass a {what} file or pipe one in")
        if sys.stdin.isatty():  # waiting on a terminal looks like a hang to a new user
            raise NoInputError(f"no {what} given", fix=f"pass a {what} file or pipe one in")
        source = "<stdin>"
        try:
            return sys.stdin.read(), source
        except UnicodeDecodeError:
            raise InputPathError(f"the {what} is not UTF-8 text", where=source, fix=f"pipe in a UTF-8 {what}") from None
    source = str(path)
    if path.is_dir():
        raise InputPathError(f"is a folder; a {what} file is expected", where=source, fix=f"pass a {what} file")
    try:
        return path.read_text(encoding="utf-8"), source
    except FileNotFoundError:
        raise InputPathError("no such file", where=source, fix="check the path") from None
    except UnicodeDecodeError:
        raise InputPathError(f"not UTF-8 text; a {what} is expected", where=source, fix=f"pass a UTF-8 {what} file") from None
    except OSError as err:
        raise InputPathError(f"cannot be read ({err.strerror})", where=source, fix="check the path") from None


class EndpointError(MageError):
    """An LLM-backed choice was made without saying where the model is served."""


def require_endpoint(option: str, choice: str, endpoint: str | None) -> None:
    """Refuse `OPTION openai` without --endpoint or OPENAI_BASE_URL: the silent default (api.openai.com,
    no key) fails every call, and the run would record empty or template answers as if they were the model's."""
    if not endpoint and not os.environ.get("OPENAI_BASE_URL"):
        raise EndpointError(f"{option} {choice} needs an endpoint", where=option,
                            fix="pass --endpoint URL (an OpenAI-compatible base URL) or set OPENAI_BASE_URL")


def confirm_size(amount: int, limit: int, what: str, yes: bool, option: str = "--count") -> None:
    """Refuse a run of more than LIMIT units of WHAT unless --yes was given (a typo should not mean days)."""
    if amount > limit and not yes:
        raise TooLargeError(f"{amount:,} {what} is more than {limit:,}", where=option,
                            fix="pass --yes to run it anyway, or ask for less")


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
        if sys.stdin is None or sys.stdin.closed or sys.stdin.isatty():  # closed, or a terminal: nothing to read
            raise NoInputError("no HAG files given", fix=f"pass HAG paths, e.g. `{example}`")
        try:
            given = [line.strip() for line in sys.stdin if line.strip()]
        except UnicodeDecodeError:
            raise NoInputError("stdin is not UTF-8 text", where="<stdin>", fix="pipe in HAG paths, one a line") from None
    paths = expand_paths(given)
    if not paths:
        where = ", ".join(given) if given else None
        raise NoInputError("no HAG files given" if not given else "no HAG files found", where=where,
                           fix=f"pass HAG paths, e.g. `{example}`")
    return paths
