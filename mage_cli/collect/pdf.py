"""PDF manuals with pypdfium2: page count, per-page text layer with layout, page renders and layout cues.

Every refusal is a `CollectError` with a manifest reason: "too_large", "encrypted", "truncated",
"too_many_pages", "page_too_large". Limits are checked before the work they bound (file size before
parsing, the declared page count before touching any page, a page's pixel size before rendering it).
Hostile files can still exhaust memory inside pdfium itself: run these functions under
`sandbox.run_limited` for untrusted input.
"""

from __future__ import annotations

import io
import math
import statistics
from contextlib import contextmanager
from typing import Any, Iterator

from mage_cli.collect.model import Limits, PageRecord
from mage_cli.collect.textlayer import text_quality
from mage_cli.errors import CollectError
from mage_cli.extras import requires_extra

# Grid over the page on which covered areas are unioned (overlapping objects count once).
_GRID = 64
# A vector path counts as part of a figure unless it is a rule (thinner than this, in points), a bar
# (longer than this many times its height: table header shading, coloured bands) or a frame/background
# (covering more than this share of the page).
_MIN_PATH_SIDE = 3.0
_MAX_BAR_ASPECT = 15.0
_MAX_PATH_SHARE = 0.6
_PDFIUM_PASSWORD_ERROR = 4  # FPDF_ERR_PASSWORD


def _pdfium() -> Any:
    with requires_extra("reading PDF manuals"):
        import pypdfium2

    return pypdfium2


@contextmanager
def _open(data: bytes, where: str, limits: Limits) -> Iterator[Any]:
    """The pdfium document of `data`, closed on exit; size, password and damage refused as CollectError."""
    if len(data) > limits.max_file_bytes:
        raise CollectError(f"the PDF is {len(data) / 2**20:.1f} MiB, over the limit of "
                           f"{limits.max_file_bytes / 2**20:.0f} MiB", reason="too_large", where=where,
                           fix="raise the file size limit or split the manual")
    pdfium = _pdfium()
    try:
        doc = pdfium.PdfDocument(data)
    except pdfium.PdfiumError as err:
        if getattr(err, "err_code", None) == _PDFIUM_PASSWORD_ERROR:
            raise CollectError("the PDF is encrypted and needs a password", reason="encrypted", where=where,
                               fix="supply an unencrypted copy of the manual (e.g. print it to PDF without a "
                               "password)") from None
        raise CollectError("the PDF is damaged or truncated and cannot be parsed", reason="truncated",
                           where=where, fix="download the file again or supply an intact copy") from None
    try:
        yield doc
    finally:
        doc.close()


def pdf_page_count(data: bytes, *, where: str, limits: Limits = Limits()) -> int:
    """The number of pages the PDF declares (read from its page tree, no page is loaded).

    Raises CollectError "too_large", "encrypted" or "truncated"; the caller compares the count with
    `limits.max_pages` (extract_pdf does).
    """
    with _open(data, where, limits) as doc:
        return len(doc)


def _page_text(textpage: Any) -> str:
    """The text layer in pdfium's reading order, as "\\n"-separated lines without trailing spaces."""
    if textpage.count_chars() <= 0:
        return ""  # pypdfium2 raises "No text returned" on a page without characters (blank pages)
    try:
        raw = textpage.get_text_range()
    except Exception as err:  # noqa: BLE001 - pypdfium2 raises a bare PdfiumError/RuntimeError when pdfium returns nothing
        if "No text returned" in str(err):
            return ""
        raise
    # pdfium ends lines with CRLF, marks hyphenation points with U+0002 and can emit NULs and U+FFFE.
    raw = raw.replace("\r\n", "\n").replace("\r", "\n").replace("\x02", "-").replace("\x00", "")
    raw = raw.replace("\ufffe", "")
    lines = [line.rstrip() for line in raw.split("\n")]
    while lines and not lines[0]:
        lines.pop(0)
    while lines and not lines[-1]:
        lines.pop()
    return "\n".join(lines)


def _font_ratio(textpage: Any, pdfium_c: Any) -> float:
    """Largest font size over the median one across the page's visible characters (1.0 when unknown)."""
    sizes = []
    for index in range(textpage.count_chars()):
        code = pdfium_c.FPDFText_GetUnicode(textpage, index)
        if code <= 32 or code == 0xFFFE:
            continue
        size = pdfium_c.FPDFText_GetFontSize(textpage, index)
        if size > 0:
            sizes.append(size)
    if not sizes:
        return 1.0
    median = statistics.median(sizes)
    return round(max(sizes) / median, 4) if median > 0 else 1.0


def _mark(grid: Any, bounds: tuple[float, float, float, float], box: tuple[float, float, float, float]) -> None:
    """Set the grid cells that the object bounds (left, bottom, right, top) cover inside the page box."""
    x0, y0, x1, y1 = box
    width, height = x1 - x0, y1 - y0
    left, bottom, right, top = bounds
    c0 = max(0, int(math.floor((left - x0) / width * _GRID)))
    c1 = min(_GRID, int(math.ceil((right - x0) / width * _GRID)))
    r0 = max(0, int(math.floor((bottom - y0) / height * _GRID)))
    r1 = min(_GRID, int(math.ceil((top - y0) / height * _GRID)))
    if c1 > c0 and r1 > r0:
        grid[r0:r1, c0:c1] = True


def _area_cues(page: Any, pdfium_c: Any) -> tuple[float, float]:
    """(image_area, raster_area): page shares covered by figures (raster images and vector drawings) and by
    raster images alone, each unioned on a grid."""
    import numpy as np

    box = page.get_bbox()
    if box[2] - box[0] <= 0 or box[3] - box[1] <= 0:
        return 0.0, 0.0
    page_area = (box[2] - box[0]) * (box[3] - box[1])
    raster = np.zeros((_GRID, _GRID), dtype=bool)
    vector = np.zeros((_GRID, _GRID), dtype=bool)
    image_type, path_type, form_type = pdfium_c.FPDF_PAGEOBJ_IMAGE, pdfium_c.FPDF_PAGEOBJ_PATH, pdfium_c.FPDF_PAGEOBJ_FORM
    # Top-level objects only: their bounds are in page space (a form's content is in the form's own space),
    # and a form holding an image counts with the form's bounds.
    for obj in page.get_objects(max_depth=0):
        kind = obj.type
        if kind not in (image_type, path_type, form_type):
            continue
        bounds = obj.get_bounds()
        w, h = bounds[2] - bounds[0], bounds[3] - bounds[1]
        if kind == image_type or (kind == form_type and _form_has_image(page, obj, image_type)):
            _mark(raster, bounds, box)
        elif kind == path_type:
            if min(w, h) < _MIN_PATH_SIDE or max(w, h) > _MAX_BAR_ASPECT * min(w, h):
                continue
            if w * h > _MAX_PATH_SHARE * page_area:
                continue
            _mark(vector, bounds, box)
    total = _GRID * _GRID
    return round(float((raster | vector).sum()) / total, 4), round(float(raster.sum()) / total, 4)


def _form_has_image(page: Any, form: Any, image_type: int) -> bool:
    """True when a form XObject holds an image at any depth."""
    return any(True for _ in page.get_objects(filter=[image_type], form=form, max_depth=4))


def _render_png(page: Any, dpi: int) -> tuple[bytes, int, int]:
    """The page rendered at `dpi` as RGB PNG bytes, with its width and height in pixels."""
    bitmap = page.render(scale=dpi / 72.0, may_draw_forms=True, draw_annots=True)
    try:
        image = bitmap.to_pil()
        if image.mode != "RGB":
            image = image.convert("RGB")
        buf = io.BytesIO()
        image.save(buf, format="PNG", compress_level=6)
        return buf.getvalue(), image.width, image.height
    finally:
        bitmap.close()


def _render_size(page: Any, dpi: int) -> tuple[int, int]:
    """The pixel size a render at `dpi` will have (the page's rotation swaps the sides)."""
    width, height = page.get_size()
    if page.get_rotation() in (90, 270):
        width, height = height, width
    return max(1, round(width * dpi / 72.0)), max(1, round(height * dpi / 72.0))


def extract_pdf(data: bytes, *, where: str, dpi: int = 100, render: bool = True,
                limits: Limits = Limits()) -> list[PageRecord]:
    """Every page of a PDF as a PageRecord: its text layer with layout, the quality score of that layer,
    a PNG render at `dpi` (when `render`), and cues (image_area, raster_area, font_ratio, chars, lines).

    Raises CollectError "too_large", "encrypted", "truncated", "too_many_pages" (decided from the declared
    count before any page is loaded) or "page_too_large" (a page whose render would exceed
    `limits.max_image_pixels`, decided from its size in points before rendering).
    """
    if dpi <= 0:
        raise ValueError("dpi must be positive")
    pdfium = _pdfium()
    pdfium_c = pdfium.raw
    records: list[PageRecord] = []
    with _open(data, where, limits) as doc:
        count = len(doc)
        if count > limits.max_pages:
            raise CollectError(f"the PDF declares {count} pages, over the limit of {limits.max_pages}",
                               reason="too_many_pages", where=where,
                               fix="raise the page limit if this really is one manual")
        for index in range(count):
            page = doc[index]
            try:
                records.append(_page_record(page, index + 1, dpi, render, limits, where, pdfium_c))
            finally:
                page.close()
    return records


def _page_record(page: Any, number: int, dpi: int, render: bool, limits: Limits, where: str,
                 pdfium_c: Any) -> PageRecord:
    """One page's record (see extract_pdf)."""
    png, width, height = None, 0, 0
    if render:
        width, height = _render_size(page, dpi)
        if width * height > limits.max_image_pixels:
            raise CollectError(f"page {number} would render to {width} x {height} pixels at {dpi} dpi, over "
                               f"the limit of {limits.max_image_pixels} pixels", reason="page_too_large",
                               where=f"{where}#page={number}", fix="render at a lower dpi or raise the pixel limit")
    textpage = page.get_textpage()
    try:
        text = _page_text(textpage)
        font_ratio = _font_ratio(textpage, pdfium_c)
    finally:
        textpage.close()
    image_area, raster_area = _area_cues(page, pdfium_c)
    if render:
        png, width, height = _render_png(page, dpi)
    has_text = bool(text.strip())
    cues = {
        "image_area": image_area,
        "raster_area": raster_area,
        "font_ratio": font_ratio,
        "chars": float(sum(1 for ch in text if not ch.isspace())),
        "lines": float(sum(1 for line in text.split("\n") if line.strip())),
    }
    return PageRecord(number=number, text=text if has_text else "", text_source="text_layer" if has_text else "none",
                      png=png, width=width, height=height,
                      text_layer_score=text_quality(text).score if has_text else None, cues=cues)


def render_pages(data: bytes, numbers: list[int], *, where: str, dpi: int,
                 limits: Limits = Limits()) -> dict[int, tuple[bytes, int, int]]:
    """Renders of the given 1-based pages at `dpi` (OCR reads pages sharper than the page images are
    kept): page number -> (PNG bytes, width, height); the same limits as extract_pdf."""
    out: dict[int, tuple[bytes, int, int]] = {}
    with _open(data, where, limits) as doc:
        for number in numbers:
            page = doc[number - 1]
            try:
                width, height = _render_size(page, dpi)
                if width * height > limits.max_image_pixels:
                    raise CollectError(f"page {number} would render to {width} x {height} pixels at {dpi} dpi, "
                                       f"over the limit of {limits.max_image_pixels} pixels", reason="page_too_large",
                                       where=f"{where}#page={number}", fix="OCR at a lower dpi or raise the pixel limit")
                out[number] = _render_png(page, dpi)
            finally:
                page.close()
    return out


def blank_text_layer(data: bytes, pages: set[int], *, dpi: int = 150) -> bytes:
    """The same PDF with the given 1-based pages replaced by image-only copies (the page rendered at `dpi`
    and placed as one image, no text layer); other pages are copied unchanged."""
    pdfium = _pdfium()
    src = pdfium.PdfDocument(data)
    out = pdfium.PdfDocument.new()
    try:
        for index in range(len(src)):
            if index + 1 not in pages:
                out.import_pages(src, [index])
                continue
            page = src[index]
            try:
                width, height = page.get_size()
                bitmap = page.render(scale=dpi / 72.0, grayscale=True)
            finally:
                page.close()
            new = out.new_page(width, height)
            image = pdfium.PdfImage.new(out)
            try:
                image.set_bitmap(bitmap)
                # An image object is drawn into the unit square: scale it to the page.
                image.set_matrix(pdfium.PdfMatrix().scale(width, height))
                new.insert_obj(image)
                new.gen_content()
            finally:
                bitmap.close()
                new.close()
        buf = io.BytesIO()
        out.save(buf)
        return buf.getvalue()
    finally:
        out.close()
        src.close()
