"""What each panel of the review page shows, as plain values the templates lay out.

Kept apart from the web framework so the page's content is tested without a server: the evidence of a
selection (page image, page text with the quoted span marked, the boxes drawn on that page), the list
grouped by layer with each item's edit form, the validation messages, what a save would write, and
Try-it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import PurePosixPath
from typing import Any

from mage_cli.fileio import dump_yaml
from mage_cli.review.changes import ADD_TARGETS, SPLITS, part_kinds
from mage_cli.review.items import LAYERS, Item, by_layer, find
from mage_cli.review.model import other_fields
from mage_cli.review.session import ReviewSession


@dataclass(frozen=True)
class PageBox:
    """A box drawn on the page shown: whose, where (fractions of the image), and whether it is the selection's."""

    part: str
    name: str
    box: tuple[float, float, float, float]
    selected: bool

    @property
    def style(self) -> str:
        """CSS placing the box over the image."""
        x1, y1, x2, y2 = self.box
        return (f"left:{x1 * 100:.2f}%;top:{y1 * 100:.2f}%;"
                f"width:{(x2 - x1) * 100:.2f}%;height:{(y2 - y1) * 100:.2f}%")


@dataclass(frozen=True)
class Evidence:
    """The left panel: the page of the selection with its evidence."""

    item: Item | None
    page: int | None
    page_label: str
    has_image: bool
    before: str
    marked: str
    after: str
    boxes: tuple[PageBox, ...]
    part: str | None  # the part a drag sets the box of
    part_name: str | None
    pages: tuple[tuple[int, str], ...]  # (number, label) of every page, for the page menu
    note: str
    image_size: tuple[int, int] | None = None  # pixels, so the page lays the image out without distorting it

    @property
    def wrap_style(self) -> str:
        """CSS sizing the image's frame to the image's shape, at most the column's width and 52% of the window's
        height (the boxes are placed in fractions of this frame)."""
        if not self.image_size:
            return "width:100%"
        w, h = self.image_size
        return f"aspect-ratio:{w}/{h};width:min(100%, calc(52vh * {w} / {h}))"


def highlight(text: str, span: tuple[int, int] | None, quote: str | None) -> tuple[str, str, str]:
    """(before, marked, after) of a page text: the span when it holds the quote, else the quote where it is."""
    if span is not None:
        start, end = span
        if 0 <= start < end <= len(text) and (not quote or text[start:end] == quote):
            return text[:start], text[start:end], text[end:]
    if quote and quote in text:
        start = text.index(quote)
        return text[:start], quote, text[start + len(quote):]
    return text, "", ""


def _page_label(page: dict[str, Any]) -> str:
    title = f": {page['title']}" if page.get("title") else ""
    return f"page {page['number']} ({page.get('type', '?')}){title}"


def evidence(session: ReviewSession, key: str | None, page: int | None) -> Evidence:
    """The evidence of item `key` (when it still exists) on `page` (default: the item's own page)."""
    data = session.data
    item = find(data, key) if key else None
    pages = [p for p in data.get("pages") or () if isinstance(p.get("number"), int)]
    numbers = [p["number"] for p in pages]
    if page not in numbers:
        page = item.page if item is not None and item.page in numbers else (numbers[0] if numbers else None)
    entry = next((p for p in pages if p["number"] == page), None)
    text = session.source.page_text(page) if page is not None else ""
    marked_here = item is not None and item.page == page
    before, marked, after = highlight(text, item.span if marked_here else None, item.quote if marked_here else None)
    view = PurePosixPath(str(entry["file"])).stem if entry and entry.get("file") else None
    part = item.part if item is not None else None
    boxes = []
    for p in data.get("parts") or ():
        found = (p.get("boxes") or {}).get(view) if view else None
        if isinstance(found, dict) and isinstance(found.get("box"), list) and len(found["box"]) == 4:
            boxes.append(PageBox(str(p["id"]), str(p.get("name", p["id"])), tuple(found["box"]), p.get("id") == part))
    part_name = next((str(p.get("name")) for p in data.get("parts") or () if p.get("id") == part), None)
    if item is None:
        note = "select an item of the list to see its evidence"
    elif item.quote and not marked:
        note = f"the quote {item.quote!r} is not on this page's text"
    elif not item.quote:
        note = "this item names no quote; its page is shown"
    else:
        note = ""
    return Evidence(item=item, page=page, page_label=_page_label(entry) if entry else "no pages",
                    has_image=bool(entry and entry.get("file")), before=before, marked=marked, after=after,
                    boxes=tuple(boxes), part=part, part_name=part_name,
                    pages=tuple((p["number"], _page_label(p)) for p in pages), note=note,
                    image_size=_image_size(session, page) if entry and entry.get("file") else None)


def _image_size(session: ReviewSession, page: int) -> tuple[int, int] | None:
    """The page image's size in pixels (None when it cannot be read: the browser still shows what it can)."""
    from PIL import Image, UnidentifiedImageError

    path = session.source.page_file(page, "file")
    try:
        with Image.open(path) as image:
            return image.size
    except (OSError, UnidentifiedImageError, TypeError):
        return None


@dataclass(frozen=True)
class Row:
    """One item of the list with what its edit form starts from."""

    item: Item
    name: str
    kind: str
    aliases: str  # one a line
    states: str  # YAML
    other: str  # YAML: a part's other fields (pages, description, shows ...)
    yaml: str  # the whole item without provenance, for items edited as YAML


@dataclass(frozen=True)
class Group:
    """A layer of the list."""

    layer: str
    title: str
    rows: tuple[Row, ...]
    proposed: int


def _yaml(value: Any) -> str:
    return dump_yaml(value) if value not in (None, {}, []) else ""


def _row(data: dict[str, Any], item: Item) -> Row:
    node = data
    for step in item.path:
        node = node[step]
    plain = {k: v for k, v in node.items() if k != "provenance"}
    if item.is_part:
        return Row(item, str(node.get("name", "")), str(node.get("kind", "")), "\n".join(node.get("aliases") or ()),
                   _yaml(node.get("states")), _yaml(other_fields(node)), "")
    return Row(item, "", "", "", "", "", _yaml(plain))


def groups(session: ReviewSession) -> tuple[Group, ...]:
    """The list, layer by layer."""
    data = session.data
    return tuple(Group(layer, LAYERS[layer], tuple(_row(data, it) for it in found), sum(it.proposed for it in found))
                 for layer, found in by_layer(session.review.items()).items())


def context(session: ReviewSession, key: str | None, page: int | None) -> dict[str, Any]:
    """Everything the templates need for the whole page."""
    session.tryit.load(session.data)
    result = session.review.outcome()
    return {
        "session": session,
        "evidence": evidence(session, key, page),
        "groups": groups(session),
        "problems": session.review.problems(),
        "outcome": result,
        "proposed": len(session.review.proposed()),
        "kinds": part_kinds(),
        "splits": SPLITS,
        "add_targets": list(ADD_TARGETS),
        "tryit": session.tryit.view(),
        "changes": len(session.review.changes),
        "page_numbers": [p["number"] for p in session.data.get("pages") or ()],
    }
