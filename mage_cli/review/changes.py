"""The changes a reviewer makes to a draft, as JSON records applied in place.

Every change is one JSON-safe record (`{"op": ..., "by": ...}` plus its fields), so the review page, the
undo stack and the history file (`history.py`) hold the same thing and a resumed session replays it. A
record is complete when it is made (an added part carries its id), so replaying it gives the same
document. `apply_change` raises ReviewError (where + fix) for a record it cannot apply; `model.Review`
applies each record to a copy, so a refused change leaves nothing half-done.
"""

from __future__ import annotations

import re
from pathlib import PurePosixPath
from typing import Any, Callable

from mage_cli.errors import ReviewError
from mage_cli.review.address import get_at, path_of, remove_at, set_at
from mage_cli.review.items import VERIFIED
from mage_cli.schemas import load_schema

Change = dict[str, Any]

# The type a new part's states start from, by kind (the reviewer edits them before the HAG is finished).
STATES_BY_KIND: dict[str, str] = {"button": "momentary", "key": "momentary", "handle": "momentary",
                                  "knob": "discrete", "dial": "discrete", "slider": "discrete", "display": "display"}
SPLITS = ("train", "bench")
_EVIDENCE_KEYS = ("page", "span", "quote")  # what a verified item keeps of its proposal's provenance


def part_kinds() -> list[str]:
    """The part kinds the HAG schema allows."""
    return list(load_schema("hag")["$defs"]["part"]["properties"]["kind"]["enum"])


def verified(provenance: Any, by: str, page: int | None = None) -> dict[str, Any]:
    """A provenance mapping marked verified by `by`, keeping where the proposal was read from."""
    old = provenance if isinstance(provenance, dict) else {}
    page = old.get("page", page)
    out: dict[str, Any] = {} if page is None else {"page": page}
    out.update(status=VERIFIED, by=by)
    out.update((k, old[k]) for k in _EVIDENCE_KEYS[1:] if k in old)
    return out


def slug(name: str, taken: set[str]) -> str:
    """An id for `name` (`[a-z0-9_]+`), unique among `taken`."""
    base = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") or "part"
    ident, n = base, 2
    while ident in taken:
        ident, n = f"{base}_{n}", n + 1
    return ident


def page_view(data: dict[str, Any], number: int) -> tuple[str, str]:
    """(view name, image path) of page `number`: a box drawn on a page is stored under the stem of the page
    image's file name (`page-005` for pages/page-005.png), beside the rendered views' boxes."""
    page = next((p for p in data.get("pages") or () if p.get("number") == number), None)
    if page is None:
        raise ReviewError(f"the draft has no page {number}", where=f"page {number}", fix="pick a page the draft lists")
    if not page.get("file"):
        raise ReviewError(f"page {number} has no image to draw a box on", where=f"page {number}",
                          fix="draw the box on a page that has an image (pages[i].file)")
    return PurePosixPath(str(page["file"])).stem, str(page["file"])


def _item_path(data: dict[str, Any], change: Change) -> tuple[Any, ...]:
    key = change.get("key")
    if not isinstance(key, str):
        raise ReviewError("the change names no item", where=str(change.get("op")), fix="send the item's key")
    path = path_of(data, key)
    if not path or not isinstance(get_at(data, path), dict) or "provenance" not in get_at(data, path):
        raise ReviewError(f"{key!r} is not a reviewable item", where=key, fix="pick an item of the list")
    return path


def _accept(data: dict[str, Any], change: Change) -> None:
    keys = change.get("keys")
    if not isinstance(keys, list) or not keys:
        raise ReviewError("nothing to accept", where="accept", fix="name at least one item")
    paths = [_item_path(data, {"key": key}) for key in keys]  # all checked before any is changed
    for path in paths:
        item = get_at(data, path)
        item["provenance"] = verified(item["provenance"], change["by"])


def _reject(data: dict[str, Any], change: Change) -> None:
    path = _item_path(data, change)
    if path == ("document",):
        raise ReviewError("the document cannot be rejected", where="document",
                          fix="edit it instead (brand, model, language ...)")
    remove_at(data, path)


def _edit(data: dict[str, Any], change: Change) -> None:
    path = _item_path(data, change)
    new = change.get("item")
    if not isinstance(new, dict) or not new:
        raise ReviewError("the edited item is not a mapping", where=change["key"],
                          fix="write the item as YAML `key: value` lines")
    old = get_at(data, path)
    item = dict(new)
    item["provenance"] = verified(old.get("provenance"), change["by"])
    set_at(data, path, item)


def _add_part(data: dict[str, Any], change: Change) -> None:
    part = change.get("part")
    if not isinstance(part, dict) or not part.get("id") or not part.get("name"):
        raise ReviewError("the new part has no id or name", where="add part", fix="give the part a name")
    if any(p.get("id") == part["id"] for p in data["parts"]):
        raise ReviewError(f"a part {part['id']!r} exists already", where="add part", fix="give the part another name")
    data["parts"].append(dict(part))


def _box(data: dict[str, Any], change: Change) -> None:
    part = next((p for p in data["parts"] if p.get("id") == change.get("part")), None)
    if part is None:
        raise ReviewError(f"no part {change.get('part')!r} to draw a box for", where="box",
                          fix="select a part (or one of its states or edges) first")
    view, image = page_view(data, int(change.get("page") or 0))
    box = check_box(change.get("box"))
    boxes = part.setdefault("boxes", {})
    boxes[view] = {"box": box, "image": image,
                   "provenance": {"page": int(change["page"]), "status": VERIFIED, "by": change["by"]}}


def check_box(box: Any) -> list[float]:
    """A page box `[x1, y1, x2, y2]` in fractions of the image (0..1, x1 < x2, y1 < y2), rounded to 4 places."""
    if not (isinstance(box, list) and len(box) == 4 and all(isinstance(v, (int, float)) for v in box)):
        raise ReviewError("a box is four numbers [x1, y1, x2, y2]", where="box", fix="drag on the page image")
    x1, y1, x2, y2 = (min(1.0, max(0.0, float(v))) for v in box)
    if x2 - x1 < 0.002 or y2 - y1 < 0.002:
        raise ReviewError("the box is empty", where="box", fix="drag across the part on the page image")
    return [round(x1, 4), round(y1, 4), round(x2, 4), round(y2, 4)]


def _meta(data: dict[str, Any], change: Change) -> None:
    if "category" in change:
        category = change["category"]
        if not isinstance(category, str) or not re.fullmatch(r"[a-z0-9_]+", category):
            raise ReviewError(f"category {category!r} is not an id", where="category",
                              fix="write lowercase letters, digits and _ (mage library categories lists the library's)")
        data["category"] = category
    if "split" in change:
        split = change["split"]
        if split in (None, ""):
            data.pop("split", None)
        elif split not in SPLITS:
            raise ReviewError(f"split {split!r} is neither train nor bench", where="split", fix="choose train or bench")
        else:
            data["split"] = split


# Where "add" puts an item the draft missed (key -> the schema's definition of it); logic/program is one
# mapping, the others are lists.
ADD_TARGETS: dict[str, str] = {"variables": "variable", "logic/interlocks": "interlock", "logic/rules": "rule",
                               "logic/program": "program", "logic/timers": "timer", "logic/events": "event",
                               "logic/chords": "chord", "objects": "object", "locations": "location"}


def _add(data: dict[str, Any], change: Change) -> None:
    target, item = change.get("target"), change.get("item")
    if target not in ADD_TARGETS:
        raise ReviewError(f"cannot add to {target!r}", where="add", fix=f"add to one of: {', '.join(ADD_TARGETS)}")
    if not isinstance(item, dict) or not item:
        raise ReviewError("the new item is not a mapping", where=str(target), fix="write it as YAML `key: value` lines")
    item = dict(item)
    if "provenance" in load_schema("hag")["$defs"][ADD_TARGETS[target]].get("properties", {}):
        item["provenance"] = verified(item.get("provenance"), change["by"])  # added by hand: verified as written
    *parents, last = target.split("/")
    node = data
    for name in parents:
        node = node.setdefault(name, {})
    if last == "program":
        node[last] = item
    else:
        node.setdefault(last, []).append(item)


APPLY: dict[str, Callable[[dict[str, Any], Change], None]] = {
    "accept": _accept, "reject": _reject, "edit": _edit, "add_part": _add_part, "add": _add, "box": _box,
    "meta": _meta}


def apply_change(data: dict[str, Any], change: Change) -> None:
    """Apply one change record to `data` in place; ReviewError when it cannot (`data` may then be half-changed)."""
    op = change.get("op") if isinstance(change, dict) else None
    if op not in APPLY:
        raise ReviewError(f"unknown change {op!r}", where="change", fix=f"use one of: {', '.join(APPLY)}")
    if not isinstance(change.get("by"), str) or not change["by"]:
        raise ReviewError("the change names no reviewer", where=str(op), fix="pass --by NAME")
    APPLY[op](data, change)
