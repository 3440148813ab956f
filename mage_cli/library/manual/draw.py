"""Page images: the laid-out page drawn with Pillow into a small grayscale PNG.

Text uses Pillow's bundled scalable font (`ImageFont.load_default(size=...)`), so nothing
depends on system fonts. Rendered words are cached as masks and pasted, which is about ten
times faster than drawing every line with FreeType.
"""

from __future__ import annotations

import io
from functools import lru_cache
from typing import Any

from PIL import Image, ImageDraw, ImageFont

from mage_cli.library.manual.blocks import Figure, Page
from mage_cli.library.manual.figure import Ellipse, Label, Line, Poly, Shape, appliance_figure
from mage_cli.library.manual.layout import PAGE_H, PAGE_W, FigureOp, LineOp, Op, RectOp, TextOp, fit_page

IMAGE_W = 800
SCALE = IMAGE_W / PAGE_W
IMAGE_H = int(round(PAGE_H * SCALE))  # 1035
_WORDS: dict[tuple[int, bool, str], tuple[Image.Image, int, int, float]] = {}
_WORD_LIMIT = 40000


@lru_cache(maxsize=64)
def font(px: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """Pillow's bundled font at `px` pixels (basic layout, for reproducible output)."""
    base = ImageFont.load_default(size=px)
    if isinstance(base, ImageFont.FreeTypeFont):
        return base.font_variant(layout_engine=ImageFont.Layout.BASIC)
    return base


def px_size(size_pt: float) -> int:
    """The pixel size of a font given in points."""
    return max(6, int(round(size_pt * SCALE)))


def word_mask(px: int, bold: bool, word: str) -> tuple[Image.Image, int, int, float]:
    """(mask, dx, dy, advance) of one rendered word; the mask is pasted at (x + dx, y + dy)."""
    key = (px, bold, word)
    hit = _WORDS.get(key)
    if hit is not None:
        return hit
    if len(_WORDS) > _WORD_LIMIT:
        _WORDS.clear()
    f = font(px)
    left, top, right, bottom = (int(v) for v in f.getbbox(word))
    extra = 1 if bold else 0
    mask = Image.new("L", (max(right - left, 1) + extra, max(bottom - top, 1)), 0)
    draw = ImageDraw.Draw(mask)
    draw.text((-left, -top), word, font=f, fill=255)
    if bold:
        draw.text((-left + 1, -top), word, font=f, fill=255)
    advance = float(f.getlength(word)) + extra
    hit = (mask, left, top, advance)
    _WORDS[key] = hit
    return hit


class PixelMetrics:
    """Text widths in points, measured with the pixel font the image uses."""

    def __init__(self) -> None:
        self._cache: dict[tuple[str, float, bool], float] = {}

    def width(self, text: str, size: float, bold: bool) -> float:
        """Advance width of `text` in points."""
        key = (text, size, bold)
        hit = self._cache.get(key)
        if hit is None:
            if len(self._cache) > 200_000:
                self._cache.clear()
            px = px_size(size)
            words = text.split(" ")
            space = float(font(px).getlength(" "))
            total = sum(word_mask(px, bold, w)[3] if w else 0.0 for w in words) + space * (len(words) - 1)
            hit = total / SCALE
            self._cache[key] = hit
        return hit


METRICS = PixelMetrics()


def _text(image: Image.Image, x: float, y: float, text: str, px: int, bold: bool, gray: int) -> None:
    space = float(font(px).getlength(" "))
    cx = x
    for word in text.split(" "):
        if word:
            mask, dx, dy, advance = word_mask(px, bold, word)
            ix, iy = int(round(cx + dx)), int(round(y + dy))
            image.paste(gray, (ix, iy, ix + mask.width, iy + mask.height), mask)
            cx += advance
        cx += space


def _shape(image: Image.Image, draw: ImageDraw.ImageDraw, shape: Shape, ox: float, oy: float) -> None:
    if isinstance(shape, Poly):
        pts = [(ox + x, oy + y) for x, y in shape.points]
        draw.polygon(pts, fill=shape.fill, outline=shape.outline, width=max(1, int(round(shape.width))))
    elif isinstance(shape, Ellipse):
        box = [ox + shape.cx - shape.rx, oy + shape.cy - shape.ry, ox + shape.cx + shape.rx, oy + shape.cy + shape.ry]
        if box[2] - box[0] < 1 or box[3] - box[1] < 1:
            return
        draw.ellipse(box, fill=shape.fill, outline=shape.outline, width=max(1, int(round(shape.width))))
    elif isinstance(shape, Line):
        draw.line([(ox + x, oy + y) for x, y in shape.points], fill=shape.gray, width=max(1, int(round(shape.width))))
    elif isinstance(shape, Label):
        px = max(6, int(round(shape.size)))
        mask, _, _, _ = word_mask(px, shape.bold, shape.text)
        ix = int(round(ox + shape.x - mask.width / 2))
        iy = int(round(oy + shape.y - mask.height / 2))
        image.paste(shape.gray, (ix, iy, ix + mask.width, iy + mask.height), mask)


def draw_ops(ops: list[Op], hag: dict[str, Any]) -> Image.Image:
    """The page image for laid-out operations."""
    image = Image.new("L", (IMAGE_W, IMAGE_H), 255)
    draw = ImageDraw.Draw(image)
    k = SCALE
    for op in ops:
        if isinstance(op, TextOp):
            px = px_size(op.size)
            _text(image, op.x * k, (op.y + 0.1 * op.size) * k, op.text, px, op.bold, op.gray)
        elif isinstance(op, LineOp):
            draw.line([(op.x0 * k, op.y0 * k), (op.x1 * k, op.y1 * k)], fill=op.gray,
                      width=max(1, int(round(op.width * k))))
        elif isinstance(op, RectOp):
            draw.rectangle([op.x0 * k, op.y0 * k, op.x1 * k, op.y1 * k], fill=op.fill, outline=op.outline,
                           width=max(1, int(round(op.width * k))))
        elif isinstance(op, FigureOp):
            for shape in appliance_figure(hag, op.w * k, op.h * k, callouts=op.kind == "overview"):
                _shape(image, draw, shape, op.x * k, op.y * k)
    return image


def page_image(page: Page, hag: dict[str, Any]) -> Image.Image:
    """The grayscale image of one page."""
    ops, _ = fit_page(page, METRICS)
    return draw_ops(ops, hag)


def page_png(page: Page, hag: dict[str, Any]) -> bytes:
    """The PNG of one page: 16 grays where there is a drawing, 4 grays for text-only pages."""
    has_figure = any(isinstance(block, Figure) for block in page.blocks)
    return png_bytes(page_image(page, hag), 16 if has_figure else 4)


def png_bytes(image: Image.Image, levels: int = 16) -> bytes:
    """PNG encoding of a page image in a fixed gray palette: 16 levels (4 bits) or 4 levels (2 bits)."""
    buffer = io.BytesIO()
    bits = 4 if levels > 4 else 2
    to_palette(image, levels).save(buffer, "PNG", compress_level=6, bits=bits)
    return buffer.getvalue()


def _tables(levels: int) -> tuple[list[int], list[int]]:
    step = 255 / (levels - 1)
    index = [min(levels - 1, int(v / step + 0.5)) for v in range(256)]
    palette = [int(round(k * step)) for k in range(levels) for _ in range(3)]
    return index, palette


_TABLES = {16: _tables(16), 4: _tables(4)}


def to_palette(image: Image.Image, levels: int = 16) -> Image.Image:
    """Map the 256 gray levels onto a fixed palette of `levels` evenly spaced grays."""
    index, palette = _TABLES[levels]
    out = image.point(index)
    out.putpalette(palette)  # turns the index image into mode P
    return out
