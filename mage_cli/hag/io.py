"""Reading and writing HAG files."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mage_cli.errors import HagError
from mage_cli.fileio import dump_yaml, line_of, parse_yaml_with_lines, read_yaml_with_lines, write_text_atomic
from mage_cli.hag.model import Hag, hag_from_dict
from mage_cli.hag.validate import Problem, check_hag


def problems_in_file(path: Path) -> list[str]:
    """`file:line: message` for every problem of one HAG file (empty when valid)."""
    try:
        data, lines = read_yaml_with_lines(path)
    except HagError as err:
        return [err.one_line()]
    return [f"{path}:{line_of(lines, p.path)}: {p.message}" for p in check_hag(data)]


def load_hag(path: Path | str) -> Hag:
    """Load and validate a HAG file; raise HagError naming file and line of the first problem."""
    path = Path(path)
    data, lines = read_yaml_with_lines(path)
    return hag_from_text_data(data, lines, str(path))


def hag_from_text_data(data: Any, lines: dict[tuple, int], source: str) -> Hag:
    """Validate parsed data and build the Hag; errors name `source` and the line."""
    problems: list[Problem] = check_hag(data)
    if problems:
        first = problems[0]
        more = f" (and {len(problems) - 1} more problem(s))" if len(problems) > 1 else ""
        raise HagError(first.message + more, where=f"{source}:{line_of(lines, first.path)}",
                       fix=f"run `mage validate {source}` to list every problem")
    if "draft" in data:  # a draft validates, but planners, synthesis and the simulators need every layer
        lacks = ", ".join(data["draft"].get("lacks", ())) or "review"
        raise HagError(f"is a HAG draft (stage {data['draft']['stage']}; lacks {lacks}), not a finished HAG",
                       where=source, fix="finish it (mage annotate, then review) and remove its `draft:` key")
    return hag_from_dict(data, source)


def load_hag_text(text: str, source: str = "<text>") -> Hag:
    """Load a HAG from YAML text."""
    data, lines = parse_yaml_with_lines(text, source)
    return hag_from_text_data(data, lines, source)


def load_hag_dict(data: dict[str, Any], source: str = "<memory>") -> Hag:
    """Validate a HAG given as a dict (for generators); errors name the JSON path."""
    problems = check_hag(data)
    if problems:
        first = problems[0]
        raise HagError(first.message, where=f"{source}:{'.'.join(map(str, first.path)) or 'top'}",
                       fix="fix the generator or the file")
    if "split" not in data:  # only a draft may lack it (the validator passed): the model needs one
        raise HagError("a HAG draft without a split cannot be loaded for simulation", where=f"{source}:split",
                       fix="give the copy you simulate a split (train or bench), as mage review's Try it does")
    return hag_from_dict(data, source)


def save_hag(data: dict[str, Any], path: Path) -> None:
    """Write a HAG document as YAML atomically."""
    write_text_atomic(path, dump_yaml(data))
