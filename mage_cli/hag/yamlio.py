"""YAML reading that remembers the line of every value, and deterministic YAML writing."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from mage_cli.errors import HagError

Path_ = tuple  # a JSON path: tuple of keys and indices
_FAST_LOADER = getattr(yaml, "CSafeLoader", None)  # libyaml, when PyYAML was built with it


def _scalar(node: yaml.Node) -> Any:
    """The value of a scalar node, as safe_load reads it (the composer already resolved its tag)."""
    return yaml.constructor.SafeConstructor().construct_object(node, deep=True)


def _compose(text: str) -> yaml.Node | None:
    """The YAML node tree; libyaml when available, the pure parser for its error messages."""
    if _FAST_LOADER is not None:
        try:
            return yaml.compose(text, Loader=_FAST_LOADER)
        except yaml.YAMLError:
            pass  # parse again below, so errors read the same with or without libyaml
    return yaml.compose(text, Loader=yaml.SafeLoader)


def _build(node: yaml.Node, path: tuple, lines: dict[tuple, int]) -> Any:
    lines[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = _scalar(key_node) if isinstance(key_node, yaml.ScalarNode) else yaml.safe_load(yaml.serialize(key_node))
            if key in out:
                raise HagError(f"duplicate key {key!r}", where=f"line {key_node.start_mark.line + 1}",
                               fix="remove one of the two entries")
            lines[path + (key,)] = key_node.start_mark.line + 1
            out[key] = _build(value_node, path + (key,), lines)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_build(child, path + (i,), lines) for i, child in enumerate(node.value)]
    return _scalar(node) if isinstance(node, yaml.ScalarNode) else yaml.safe_load(yaml.serialize(node))


def parse_yaml_with_lines(text: str, source: str) -> tuple[Any, dict[tuple, int]]:
    """Parse YAML text; return the data and a map from JSON path to 1-based line."""
    try:
        root = _compose(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        line = mark.line + 1 if mark else 1
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        raise HagError(f"YAML syntax error: {problem}", where=f"{source}:{line}",
                       fix="fix the indentation or quoting on that line") from None
    if root is None:
        raise HagError("the file is empty", where=f"{source}:1", fix="write a HAG (see docs/hag-format.md)")
    lines: dict[tuple, int] = {}
    try:
        data = _build(root, (), lines)
    except HagError as err:
        raise HagError(err.message, where=f"{source}:{(err.where or 'line 1').split()[-1]}", fix=err.fix) from None
    return data, lines


def line_of(lines: dict[tuple, int], path: tuple) -> int:
    """Line of the deepest known prefix of `path`."""
    path = tuple(path)
    while path and path not in lines:
        path = path[:-1]
    return lines.get(path, 1)


def read_yaml_with_lines(path: Path) -> tuple[Any, dict[tuple, int]]:
    """Read a YAML file with its line map; errors name the file."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise HagError("no such file", where=str(path), fix="check the path") from None
    except UnicodeDecodeError:
        raise HagError("not UTF-8 text", where=str(path), fix="save the file as UTF-8 YAML") from None
    except IsADirectoryError:
        raise HagError("is a folder; a HAG file is expected", where=str(path), fix="pass a HAG YAML file") from None
    except OSError as err:
        raise HagError(f"cannot be read ({err.strerror})", where=str(path), fix="check the path") from None
    return parse_yaml_with_lines(text, str(path))


class _Dumper(yaml.SafeDumper):
    pass


def _str_presenter(dumper: yaml.SafeDumper, value: str) -> yaml.Node:
    style = "|" if "\n" in value else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", value, style=style)


_Dumper.add_representer(str, _str_presenter)


def dump_yaml(data: Any) -> str:
    """Deterministic YAML text (key order kept, unicode kept)."""
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=110, default_flow_style=None)
