"""Page layout in points (US letter, 612 x 792 pt), shared by the PNG and the PDF renderer.

`fit_page` wraps the blocks of a page with the renderer's own text metrics and returns drawing
operations; when the content does not fit, every size shrinks step by step until it does.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Protocol, Union

from mage_cli.library.manual.blocks import Figure, Heading, Items, Legend, Page, Paragraph, Table, item_marker

PAGE_W = 612.0
PAGE_H = 792.0
MARGIN_X = 54.0
MARGIN_TOP = 46.0
MARGIN_BOTTOM = 52.0
FOOTER_Y = PAGE_H - 34.0
SCALES = (1.0, 0.92, 0.85, 0.78, 0.72, 0.66, 0.6, 0.55, 0.5, 0.45, 0.4)


class Metrics(Protocol):
    """Text measurement of one renderer, in points."""

    def width(self, text: str, size: float, bold: bool) -> float:
        """Advance width of `text` at `size` points."""
        ...


@dataclass(frozen=True)
class TextOp:
    """One line of text; `y` is the top of the line box."""

    x: float
    y: float
    text: str
    size: float
    bold: bool = False
    gray: int = 0


@dataclass(frozen=True)
class LineOp:
    """A straight line."""

    x0: float
    y0: float
    x1: float
    y1: float
    width: float = 0.6
    gray: int = 0


@dataclass(frozen=True)
class RectOp:
    """A rectangle, filled and/or outlined (gray levels 0..255)."""

    x0: float
    y0: float
    x1: float
    y1: float
    fill: int | None = None
    outline: int | None = None
    width: float = 0.6


@dataclass(frozen=True)
class FigureOp:
    """The appliance drawing inside a box."""

    kind: str
    x: float
    y: float
    w: float
    h: float


Op = Union[TextOp, LineOp, RectOp, FigureOp]


def wrap(text: str, width: float, size: float, bold: bool, metrics: Metrics) -> list[str]:
    """Greedy word wrap of `text` into lines no wider than `width` (over-long words are split)."""
    words = text.split()
    if not words:
        return [""]
    space = metrics.width(" ", size, bold)
    lines: list[str] = []
    current: list[str] = []
    used = 0.0
    for word in words:
        w = metrics.width(word, size, bold)
        while w > width and len(word) > 1:  # split a word longer than the line
            cut = max(1, int(len(word) * width / w) - 1)
            if current:
                lines.append(" ".join(current))
                current, used = [], 0.0
            lines.append(word[:cut])
            word = word[cut:]
            w = metrics.width(word, size, bold)
        extra = w if not current else used + space + w
        if current and extra > width:
            lines.append(" ".join(current))
            current, used = [word], w
        else:
            current.append(word)
            used = extra
    if current:
        lines.append(" ".join(current))
    return lines


class _Flow:
    """Places lines top to bottom in one or two columns."""

    def __init__(self, metrics: Metrics, scale: float, columns: int) -> None:
        self.m = metrics
        self.s = scale
        self.ops: list[Op] = []
        self.y = MARGIN_TOP
        self.columns = columns
        self.col = 0
        self.gap = 18.0
        self.body_top = MARGIN_TOP
        self.limit = PAGE_H - MARGIN_BOTTOM
        self.left = MARGIN_X
        self.right = PAGE_W - MARGIN_X
        self.lowest = 0.0
        self.on_break: list[Callable[[], None]] = []

    @property
    def width(self) -> float:
        """Width of the current column."""
        return self.right - self.left

    def start_columns(self) -> None:
        """The body starts here: switch to the first of the columns."""
        self.body_top = self.y
        if self.columns == 2:
            self.right = self.left + (PAGE_W - 2 * MARGIN_X - self.gap) / 2

    def need(self, height: float) -> bool:
        """Move to the next column if `height` does not fit in this one; True when it moved."""
        if self.columns == 2 and self.col == 0 and self.y + height > self.limit and self.y > self.body_top:
            for hook in list(self.on_break):
                hook()
            self.lowest = max(self.lowest, self.y)
            self.col = 1
            self.y = self.body_top
            self.left = MARGIN_X + (PAGE_W - 2 * MARGIN_X + self.gap) / 2
            self.right = PAGE_W - MARGIN_X
            return True
        return False

    def text_lines(self, text: str, size: float, bold: bool = False, align: str = "left", gray: int = 0,
                   indent: float = 0.0, lead: float = 1.3, marker: str = "", marker_bold: bool = False) -> None:
        """Wrap and place `text`, optionally with a list marker on the first line."""
        for k, line in enumerate(wrap(text, self.right - self.left - indent, size, bold, self.m)):
            self.need(size * lead)
            if k == 0 and marker:
                self.ops.append(TextOp(self.left + 2 * self.s, self.y, marker, size, marker_bold, gray))
            if align == "center":
                x = self.left + (self.width - self.m.width(line, size, bold)) / 2
            else:
                x = self.left + indent
            self.ops.append(TextOp(x, self.y, line, size, bold, gray))
            self.y += size * lead


def layout_page(page: Page, metrics: Metrics, scale: float = 1.0, columns: int = 1) -> tuple[list[Op], float]:
    """Operations for one page at one scale in 1 or 2 columns, and the lowest y the content reaches."""
    f = _Flow(metrics, scale, columns)
    s = scale
    body = 10.0 * s
    if page.type == "cover":
        f.y += 30 * s
        f.text_lines(page.title, 24 * s, True, "center")
        f.y += 6 * s
        f.ops.append(LineOp(MARGIN_X + 120, f.y, PAGE_W - MARGIN_X - 120, f.y, 1.2, 0))
        f.y += 18 * s
    else:
        f.text_lines(page.title, 18 * s, True)
        f.y += 1 * s
        f.ops.append(LineOp(MARGIN_X, f.y, PAGE_W - MARGIN_X, f.y, 1.0, 0))
        f.y += 10 * s
    f.start_columns()
    content_h = PAGE_H - MARGIN_TOP - MARGIN_BOTTOM
    for block in page.blocks:
        if isinstance(block, Heading):
            size = (12.5 if block.level == 1 else 11.0) * s
            f.need(size * 1.3 + 5 * s + body * 2.6)  # keep a heading with the start of its section
            f.y += 5 * s
            f.text_lines(block.text, size, True)
            f.y += 2 * s
        elif isinstance(block, Paragraph):
            style = block.style
            if style == "brand":
                f.text_lines(block.text, 30 * s, True, "center")
            elif style == "lead":
                f.text_lines(block.text, 16 * s, False, "center")
            elif style == "center":
                f.text_lines(block.text, body, False, "center")
            elif style == "note":
                f.text_lines(block.text, body, True)
            elif style == "small":
                f.text_lines(block.text, 8.5 * s, False, gray=60)
            else:
                f.text_lines(block.text, body)
            f.y += 5 * s
        elif isinstance(block, Items):
            for k, item in enumerate(block.items):
                f.text_lines(item, body, indent=16 * s, marker=item_marker(block.marker, k),
                             marker_bold=block.marker != "-")
                f.y += 2.5 * s
            f.y += 3 * s
        elif isinstance(block, Table):
            _table(f, block, 9.0 * s)
            f.y += 6 * s
        elif isinstance(block, Legend):
            _legend(f, block, body)
            f.y += 4 * s
        elif isinstance(block, Figure):
            h = block.height * content_h * s
            f.need(h)
            f.ops.append(FigureOp(block.kind, f.left, f.y, f.width, h))
            f.y += h + 4 * s
            if block.caption:
                f.text_lines(block.caption, 8.5 * s, False, "center", gray=60)
            f.y += 4 * s
    bottom = max(f.y, f.lowest) if f.col == 0 else f.y
    if page.footer:
        size = 8.0
        w = metrics.width(page.footer, size, False)
        f.ops.append(LineOp(MARGIN_X, FOOTER_Y - 4, PAGE_W - MARGIN_X, FOOTER_Y - 4, 0.4, 120))
        f.ops.append(TextOp(PAGE_W - MARGIN_X - w, FOOTER_Y, page.footer, size, False, 70))
    return f.ops, bottom


def _table(f: _Flow, table: Table, size: float) -> None:
    cols = len(table.header)
    fracs = list(table.widths) if len(table.widths) == cols else [1.0 / cols] * cols
    total = sum(fracs) or 1.0
    pad = 3.0 * f.s
    lead = size * 1.25

    def columns() -> list[float]:
        """Column x positions of the table in the current column."""
        xs = [f.left]
        for w in fracs:
            xs.append(xs[-1] + f.width * w / total)
        return xs

    def cells_of(row: tuple[str, ...], bold: bool, xs: list[float]) -> list[list[str]]:
        """A row's cells, wrapped."""
        return [wrap(str(cell), xs[c + 1] - xs[c] - 2 * pad, size, bold, f.m) if str(cell) else [""]
                for c, cell in enumerate(row[:cols])]

    def draw_row(cells: list[list[str]], bold: bool, xs: list[float]) -> None:
        """Place one table row."""
        height = max(len(c) for c in cells) * lead + 2 * pad
        top = f.y
        if bold:
            f.ops.append(RectOp(xs[0], top, xs[-1], top + height, fill=205))
        for c, lines in enumerate(cells):
            y = top + pad
            for line in lines:
                f.ops.append(TextOp(xs[c] + pad, y, line, size, bold))
                y += lead
        f.ops.append(LineOp(xs[0], top, xs[-1], top, 0.5, 0))
        f.y = top + height

    segment = {"top": f.y, "xs": columns()}

    def close_segment() -> None:
        """Bottom and vertical rules of the table part in this column."""
        xs = segment["xs"]
        f.ops.append(LineOp(xs[0], f.y, xs[-1], f.y, 0.5, 0))
        for x in xs:
            f.ops.append(LineOp(x, segment["top"], x, f.y, 0.5, 0))

    header_cells = cells_of(table.header, True, segment["xs"])
    header_h = max(len(c) for c in header_cells) * lead + 2 * pad
    first = table.rows[0] if table.rows else table.header
    first_h = max(len(c) for c in cells_of(first, False, segment["xs"])) * lead + 2 * pad
    f.need(header_h + first_h)
    segment = {"top": f.y, "xs": columns()}
    draw_row(cells_of(table.header, True, segment["xs"]), True, segment["xs"])
    for row in table.rows:
        cells = cells_of(row, False, segment["xs"])
        height = max(len(c) for c in cells) * lead + 2 * pad
        if f.columns == 2 and f.col == 0 and f.y + height > f.limit:
            close_segment()
            f.need(f.limit)  # force the column break
            segment = {"top": f.y, "xs": columns()}
            draw_row(cells_of(table.header, True, segment["xs"]), True, segment["xs"])
            cells = cells_of(row, False, segment["xs"])
        draw_row(cells, False, segment["xs"])
    close_segment()


def _legend(f: _Flow, legend: Legend, size: float) -> None:
    count = len(legend.items)
    wide = f.width > 400
    ncols = (1 if count <= 6 else 2 if count <= 16 else 3) if wide else (1 if count <= 10 else 2)
    rows = -(-count // ncols)
    col_w = f.width / ncols
    f.need(rows * size * 1.45)
    top = f.y
    lowest = top
    base_left, base_right = f.left, f.right
    for c in range(ncols):
        f.y = top
        for number, text in legend.items[c * rows:(c + 1) * rows]:
            label = f"{number}{legend.separator}"
            x = base_left + c * col_w
            f.ops.append(TextOp(x, f.y, label.rstrip(), size, True))
            indent = f.m.width(label, size, True) + 2
            lines = wrap(text, col_w - 8 - indent, size, False, f.m)
            for line in lines:
                f.ops.append(TextOp(x + indent, f.y, line, size))
                f.y += size * 1.3
            f.y += 1.5 * f.s
        lowest = max(lowest, f.y)
    f.left, f.right = base_left, base_right
    f.y = lowest


def fit_page(page: Page, metrics: Metrics) -> tuple[list[Op], float]:
    """Operations for the page: one column at full or slightly reduced size, else two columns, else
    one column shrunk until it fits. Returns (ops, scale)."""
    limit = PAGE_H - MARGIN_BOTTOM
    ops: list[Op] = []
    for columns, scales in ((1, SCALES[:2]), (2, SCALES[:5]), (1, SCALES[2:])):
        if columns == 2 and not _two_column_ok(page):
            continue
        for scale in scales:
            ops, bottom = layout_page(page, metrics, scale, columns)
            if bottom <= limit:
                return ops, scale
    return ops, SCALES[-1]


def _two_column_ok(page: Page) -> bool:
    return page.type not in ("cover", "product_overview") and not any(isinstance(b, Figure) for b in page.blocks)
