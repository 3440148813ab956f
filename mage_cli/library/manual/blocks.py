"""The page model shared by the text, image and PDF renderers, and its plain-text form."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union


@dataclass(frozen=True)
class Heading:
    """A section heading (level 1) or a sub-heading (level 2)."""

    text: str
    level: int = 1


@dataclass(frozen=True)
class Paragraph:
    """A paragraph; style is body, lead (larger), center, brand (very large, centred), note or small."""

    text: str
    style: str = "body"


@dataclass(frozen=True)
class Items:
    """A bulleted (marker '-') or numbered (marker '1.') list."""

    items: tuple[str, ...]
    marker: str = "-"


@dataclass(frozen=True)
class Table:
    """A table with a header row; `widths` are column fractions of the text width."""

    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    widths: tuple[float, ...] = ()


@dataclass(frozen=True)
class Figure:
    """The appliance drawing: kind 'overview' (with callouts) or 'cover' (without)."""

    kind: str = "overview"
    height: float = 0.45  # fraction of the page height
    caption: str = ""


@dataclass(frozen=True)
class Legend:
    """The numbered key of the overview drawing."""

    items: tuple[tuple[int, str], ...]
    separator: str = "  "


Block = Union[Heading, Paragraph, Items, Table, Figure, Legend]


@dataclass(frozen=True)
class Page:
    """One page of the manual: its number, type, title, content and footer line."""

    number: int
    type: str
    title: str
    blocks: tuple[Block, ...] = field(default_factory=tuple)
    footer: str = ""


def item_marker(marker: str, index: int) -> str:
    """The marker printed before list item `index` (0-based)."""
    if marker == "1.":
        return f"{index + 1}."
    if marker == "1)":
        return f"{index + 1})"
    return marker


def block_lines(block: Block) -> list[str]:
    """The unwrapped text lines of one block, as the .txt file shows them."""
    if isinstance(block, Heading):
        return [block.text]
    if isinstance(block, Paragraph):
        return [block.text]
    if isinstance(block, Items):
        return [f"{item_marker(block.marker, k)} {text}" for k, text in enumerate(block.items)]
    if isinstance(block, Table):
        return [" | ".join(block.header)] + [" | ".join(row) for row in block.rows]
    if isinstance(block, Figure):
        return [block.caption] if block.caption else []
    if isinstance(block, Legend):
        return [f"{number}{block.separator}{text}" for number, text in block.items]
    raise TypeError(f"unknown block {block!r}")


def page_to_text(page: Page) -> str:
    """The page as plain text: title, blocks separated by blank lines, footer; ends with a newline."""
    chunks = [page.title]
    for block in page.blocks:
        lines = block_lines(block)
        if lines:
            chunks.append("\n".join(lines))
    if page.footer:
        chunks.append(page.footer)
    return "\n\n".join(chunks) + "\n"
