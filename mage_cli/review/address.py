"""Where a reviewable item lies in a HAG document, as a key the page and the history can carry.

A reviewable item is any mapping with a `provenance` mapping (docs/hag-format.md, "Provenance"): the
document, pages, parts, nodes, edges, box entries, variables, logic entries. Its key is its JSON path
with list items named by their `id` where they have a unique one and by `#index` otherwise, e.g.
`parts/door`, `parts/door/states/edges/#1`, `parts/door/boxes/page-005`, `logic/rules/door_stops`,
`pages/#2`. Ids keep a key readable and stable while other items are removed; an index is unambiguous
because an id never starts with `#`.
"""

from __future__ import annotations

from typing import Any, Iterator

from mage_cli.errors import ReviewError

Path = tuple[Any, ...]  # a JSON path: mapping keys (str) and list indices (int)


def provenance_paths(data: Any, path: Path = ()) -> Iterator[Path]:
    """JSON paths of every mapping below the top that carries a `provenance` mapping, in document order."""
    if isinstance(data, dict):
        if path and isinstance(data.get("provenance"), dict):
            yield path
        for key, value in data.items():
            if key != "provenance":
                yield from provenance_paths(value, path + (key,))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            yield from provenance_paths(value, path + (index,))


def _list_segment(items: list[Any], index: int) -> str:
    """`id` when items[index] has an id no other item of the list shares, else `#index`."""
    item = items[index]
    ident = item.get("id") if isinstance(item, dict) else None
    if isinstance(ident, str) and ident and sum(isinstance(o, dict) and o.get("id") == ident for o in items) == 1:
        return ident
    return f"#{index}"


def key_of(data: Any, path: Path) -> str:
    """The key of the item at `path` (see the module docstring)."""
    segments: list[str] = []
    node = data
    for step in path:
        segments.append(_list_segment(node, step) if isinstance(node, list) else str(step))
        node = node[step]
    return "/".join(segments)


def path_of(data: Any, key: str) -> Path:
    """The JSON path a key names in `data`; ReviewError when it names nothing there."""
    path: list[Any] = []
    node = data
    for segment in key.split("/") if key else ():
        if isinstance(node, list):
            step = _find_in_list(node, segment)
        elif isinstance(node, dict) and segment in node:
            step = segment
        else:
            step = None
        if step is None:
            raise ReviewError(f"no item {key!r} in the draft", where=key,
                              fix="reload the page: the list may be out of date")
        path.append(step)
        node = node[step]
    return tuple(path)


def _find_in_list(items: list[Any], segment: str) -> int | None:
    if segment.startswith("#"):
        digits = segment[1:]
        return int(digits) if digits.isdigit() and int(digits) < len(items) else None
    found = [i for i, item in enumerate(items) if isinstance(item, dict) and item.get("id") == segment]
    return found[0] if len(found) == 1 else None


def get_at(data: Any, path: Path) -> Any:
    """The value at `path`."""
    node = data
    for step in path:
        node = node[step]
    return node


def set_at(data: Any, path: Path, value: Any) -> None:
    """Replace the value at a non-empty `path`."""
    get_at(data, path[:-1])[path[-1]] = value


def remove_at(data: Any, path: Path) -> None:
    """Remove the list item or mapping entry at a non-empty `path`."""
    container = get_at(data, path[:-1])
    if isinstance(container, list):
        del container[path[-1]]
    else:
        container.pop(path[-1])
