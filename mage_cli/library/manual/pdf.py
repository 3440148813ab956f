"""The manual PDF: one page per HAG page, real text in Helvetica, the drawing as vector shapes."""

from __future__ import annotations

import datetime
from typing import Any

from fpdf import FPDF
from fpdf.fonts import CORE_FONTS_CHARWIDTHS

from mage_cli.library.manual.blocks import Page
from mage_cli.library.manual.figure import Ellipse, Label, Line, Poly, appliance_figure
from mage_cli.library.manual.layout import PAGE_H, PAGE_W, FigureOp, LineOp, Op, RectOp, TextOp, fit_page

FIXED_DATE = datetime.datetime(2024, 1, 1, tzinfo=datetime.timezone.utc)
_REPLACE = {"\u2013": "-", "\u2014": "-", "\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"',
            "\u2026": "...", "\u2192": "->", "\u2190": "<-", "\u2022": "-", "\u2264": "<=", "\u2265": ">=",
            "\u2212": "-", "\u00a0": " ", "\u2009": " ", "\u202f": " ", "\u2103": "°C", "\u2126": "Ohm"}


def latin1(text: str) -> str:
    """`text` restricted to latin-1 for the PDF core fonts (common symbols spelled out, others '?')."""
    if all(ord(ch) < 256 for ch in text):
        return text
    out = "".join(_REPLACE.get(ch, ch) for ch in text)
    return out.encode("latin-1", "replace").decode("latin-1")


class HelveticaMetrics:
    """Text widths in points for Helvetica / Helvetica-Bold."""

    def __init__(self) -> None:
        self._regular = CORE_FONTS_CHARWIDTHS["helvetica"]
        self._bold = CORE_FONTS_CHARWIDTHS["helveticaB"]
        self._cache: dict[tuple[str, bool], float] = {}

    def width(self, text: str, size: float, bold: bool) -> float:
        """Advance width of `text` at `size` points."""
        key = (text, bold)
        units = self._cache.get(key)
        if units is None:
            if len(self._cache) > 200_000:
                self._cache.clear()
            table = self._bold if bold else self._regular
            units = float(sum(table.get(ch, 556) for ch in latin1(text)))
            self._cache[key] = units
        return units * size / 1000.0


METRICS = HelveticaMetrics()


class _Writer:
    def __init__(self, pdf: FPDF) -> None:
        self.pdf = pdf
        self.font: tuple[str, float] | None = None
        self.text_gray: int | None = None
        self.draw_gray: int | None = None
        self.fill_gray: int | None = None
        self.line_width: float | None = None

    def set_font(self, bold: bool, size: float) -> None:
        """Select Helvetica (bold or not) at a size, if not already selected."""
        key = ("B" if bold else "", round(size, 2))
        if key != self.font:
            self.pdf.set_font("helvetica", key[0], key[1])
            self.font = key

    def text_color(self, gray: int) -> None:
        """Set the text gray."""
        if gray != self.text_gray:
            self.pdf.set_text_color(gray)
            self.text_gray = gray

    def draw_color(self, gray: int) -> None:
        """Set the line gray."""
        if gray != self.draw_gray:
            self.pdf.set_draw_color(gray)
            self.draw_gray = gray

    def fill_color(self, gray: int) -> None:
        """Set the fill gray."""
        if gray != self.fill_gray:
            self.pdf.set_fill_color(gray)
            self.fill_gray = gray

    def width(self, value: float) -> None:
        """Set the line width."""
        value = round(value, 2)
        if value != self.line_width:
            self.pdf.set_line_width(value)
            self.line_width = value

    def style(self, fill: int | None, outline: int | None, width: float) -> str | None:
        """Set colours for a shape and return its fpdf style ('D', 'F', 'DF' or None)."""
        if fill is not None:
            self.fill_color(fill)
        if outline is not None:
            self.draw_color(outline)
            self.width(width)
        if fill is not None and outline is not None:
            return "DF"
        if fill is not None:
            return "F"
        if outline is not None:
            return "D"
        return None

    def ops(self, ops: list[Op], hag: dict[str, Any]) -> None:
        """Draw laid-out operations on the current page."""
        pdf = self.pdf
        for op in ops:
            if isinstance(op, TextOp):
                self.set_font(op.bold, op.size)
                self.text_color(op.gray)
                pdf.text(op.x, op.y + 0.1 * op.size + 0.8 * op.size, latin1(op.text))
            elif isinstance(op, LineOp):
                self.draw_color(op.gray)
                self.width(op.width)
                pdf.line(op.x0, op.y0, op.x1, op.y1)
            elif isinstance(op, RectOp):
                style = self.style(op.fill, op.outline, op.width)
                if style:
                    pdf.rect(op.x0, op.y0, op.x1 - op.x0, op.y1 - op.y0, style=style)
            elif isinstance(op, FigureOp):
                self.figure(op, hag)

    def figure(self, op: FigureOp, hag: dict[str, Any]) -> None:
        """Draw the appliance figure as vector shapes."""
        pdf = self.pdf
        ox, oy = op.x, op.y
        for shape in appliance_figure(hag, op.w, op.h, callouts=op.kind == "overview"):
            if isinstance(shape, Poly):
                style = self.style(shape.fill, shape.outline, shape.width * 0.75)
                if style:
                    pdf.polygon([(ox + x, oy + y) for x, y in shape.points], style=style)
            elif isinstance(shape, Ellipse):
                style = self.style(shape.fill, shape.outline, shape.width * 0.75)
                if style and shape.rx > 0 and shape.ry > 0:
                    pdf.ellipse(ox + shape.cx - shape.rx, oy + shape.cy - shape.ry, 2 * shape.rx, 2 * shape.ry,
                                style=style)
            elif isinstance(shape, Line):
                self.draw_color(shape.gray)
                self.width(shape.width * 0.75)
                pts = [(ox + x, oy + y) for x, y in shape.points]
                for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
                    pdf.line(x0, y0, x1, y1)
            elif isinstance(shape, Label):
                size = max(shape.size * 0.95, 4.0)
                self.set_font(shape.bold, size)
                self.text_color(shape.gray)
                w = METRICS.width(shape.text, size, shape.bold)
                pdf.text(ox + shape.x - w / 2, oy + shape.y + 0.36 * size, latin1(shape.text))


def manual_pdf(pages: list[Page], hag: dict[str, Any]) -> bytes:
    """The whole manual as PDF bytes (deterministic: fixed creation date, no timestamps)."""
    pdf = FPDF(unit="pt", format=(PAGE_W, PAGE_H))
    pdf.set_creation_date(FIXED_DATE)
    pdf.set_auto_page_break(False)
    pdf.set_margins(0, 0, 0)
    pdf.set_compression(True)
    doc = hag.get("document", {}) or {}
    name = (hag.get("instance", {}) or {}).get("display_name") or str(hag.get("category", "appliance"))
    pdf.set_title(latin1(f"{doc.get('brand', '')} {doc.get('model', '')} {name} - manual".strip()))
    pdf.set_author(latin1(str(doc.get("brand", ""))))
    pdf.set_creator("mage-library")
    pdf.set_subject(latin1(str(hag.get("id", ""))))
    writer = _Writer(pdf)
    for page in pages:
        pdf.add_page()
        writer.font = writer.text_gray = writer.draw_gray = writer.fill_gray = writer.line_width = None
        ops, _ = fit_page(page, METRICS)
        writer.ops(ops, hag)
    return bytes(pdf.output())
