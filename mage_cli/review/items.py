"""The reviewable items of a HAG document, each with its layer, a title and its evidence.

Items are found generically (`address.provenance_paths`): whatever carries `provenance` is listed, so a
proposal of any layer (parts from `mage annotate`, states, edges, variables and logic rules from other
stages, boxes from `mage annotate HAG`) is reviewed the same way, whoever wrote it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from mage_cli.review.address import Path, get_at, key_of, provenance_paths

PROPOSED = "proposed"
VERIFIED = "verified"

# Layers in the order the page lists them, with their headings.
LAYERS: dict[str, str] = {
    "parts": "Parts",
    "states": "States and edges",
    "variables": "Variables",
    "logic": "Logic",
    "boxes": "Boxes",
    "objects": "Objects and locations",
    "pages": "Document and pages",
    "other": "Other",
}


@dataclass(frozen=True)
class Item:
    """One reviewable item: where it is, what it is, and what it was read from."""

    key: str
    path: Path
    layer: str
    title: str
    status: str
    by: str
    page: int | None  # the page its evidence is on
    span: tuple[int, int] | None
    quote: str | None
    part: str | None  # id of the part it belongs to (a part, its nodes, edges and boxes)
    removable: bool  # the document itself cannot be rejected

    @property
    def proposed(self) -> bool:
        """Whether the item still waits for review."""
        return self.status == PROPOSED

    @property
    def is_part(self) -> bool:
        """Whether the item is a part itself (edited by fields rather than as YAML)."""
        return self.layer == "parts"


def layer_of(path: Path) -> str:
    """The layer a JSON path belongs to."""
    head = path[0] if path else ""
    if head == "parts":
        if len(path) == 2:
            return "parts"
        return "boxes" if len(path) > 2 and path[2] == "boxes" else "states"
    if head in ("variables", "logic", "objects"):
        return head
    if head == "locations":
        return "objects"
    if head in ("pages", "document"):
        return "pages"
    return "other"


def _node_label(part: dict[str, Any], node_id: Any) -> str:
    for node in (part.get("states") or {}).get("nodes") or ():
        if node.get("id") == node_id:
            return str(node.get("label", node_id))
    return str(node_id)


def _title(data: dict[str, Any], path: Path, item: dict[str, Any]) -> str:
    """A one-line description of the item for the list."""
    layer = layer_of(path)
    if path == ("document",):
        return f"document: {item.get('brand', '?')} {item.get('model', '?')}"
    if path[0] == "pages":
        title = f" ({item['title']})" if item.get("title") else ""
        return f"page {item.get('number')}: {item.get('type')}{title}"
    if layer == "parts":
        return f"{item.get('name')} ({item.get('kind')})"
    if path[0] == "parts":
        part = data["parts"][path[1]]
        name = part.get("name", part.get("id"))
        if layer == "boxes":
            return f"{name}: box on {path[3]}"
        if len(path) > 3 and path[3] == "nodes":
            return f"{name}: state {item.get('label', item.get('id'))}"
        if len(path) > 3 and path[3] == "edges":
            action = item.get("action", "?")
            if "from" in item:
                return f"{name}: {_node_label(part, item['from'])} -> {_node_label(part, item.get('to'))} by {action}"
            return f"{name}: {action}"
    if layer == "variables":
        return f"{item.get('name', item.get('id'))} ({item.get('type')})"
    if layer == "logic":
        group = str(path[1]).rstrip("s")  # interlocks -> interlock, rules -> rule
        return f"{group} {item.get('id', '')}".strip()
    return str(item.get("name") or item.get("id") or "/".join(map(str, path)))


def _evidence_page(data: dict[str, Any], path: Path, item: dict[str, Any]) -> int | None:
    """The page an item's evidence is on: its provenance page, a page's own number, else its part's."""
    prov = item.get("provenance") or {}
    if isinstance(prov.get("page"), int):
        return prov["page"]
    if path[0] == "pages":
        return item.get("number")
    if path[0] == "parts" and len(path) > 2:
        part = data["parts"][path[1]]
        page = (part.get("provenance") or {}).get("page")
        return page if isinstance(page, int) else next(iter(part.get("pages") or ()), None)
    if path[0] == "parts":
        return next(iter(item.get("pages") or ()), None)
    return None


def items(data: dict[str, Any]) -> list[Item]:
    """Every reviewable item of `data`, in the order of LAYERS and then of the document."""
    found: list[Item] = []
    for path in provenance_paths(data):
        item = get_at(data, path)
        prov = item["provenance"]
        span = prov.get("span")
        found.append(Item(
            key=key_of(data, path), path=path, layer=layer_of(path), title=_title(data, path, item),
            status=str(prov.get("status", PROPOSED)), by=str(prov.get("by", "")),
            page=_evidence_page(data, path, item),
            span=(int(span[0]), int(span[1])) if isinstance(span, list) and len(span) == 2 else None,
            quote=prov.get("quote"),
            part=data["parts"][path[1]].get("id") if path[0] == "parts" else None,
            removable=path != ("document",)))
    order = list(LAYERS)
    return sorted(found, key=lambda it: order.index(it.layer))  # stable: document order within a layer


def proposed(data: dict[str, Any]) -> list[Item]:
    """The items still proposed."""
    return [it for it in items(data) if it.proposed]


def find(data: dict[str, Any], key: str) -> Item | None:
    """The item with `key`, or None."""
    return next((it for it in items(data) if it.key == key), None)


def by_layer(found: list[Item]) -> dict[str, list[Item]]:
    """Items grouped by layer, in the order of LAYERS; the parts layer is always there (for Add part)."""
    groups: dict[str, list[Item]] = {"parts": []}
    for it in found:
        groups.setdefault(it.layer, []).append(it)
    order = list(LAYERS)
    return dict(sorted(groups.items(), key=lambda kv: order.index(kv[0])))
