"""Pages out of one document, whatever it is: a PDF (text layer, OCR where the layer is missing or
garbage), page images (OCR), an HTML manual or plain text. Runs inside `sandbox.run_limited` for the
kinds a hostile file can blow up (PDF, images), so a bomb costs seconds and bytes, not the batch."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from mage_cli.collect.model import Limits, PageRecord, SourceDoc
from mage_cli.errors import CollectError

OCR_MODES = ("auto", "always", "never")
# plain-text manuals without form feeds are cut into pages of about this many lines, at a blank line
TEXT_PAGE_LINES = 60


@dataclass(frozen=True)
class ExtractOptions:
    """How pages are read: render resolution, when to OCR, the safety limits."""

    dpi: int = 100
    ocr: str = "auto"  # auto: only pages whose text layer is missing or garbage; always; never
    ocr_engine: str = "tesseract"
    ocr_dpi: int = 150  # pages are OCR'd from a render at this resolution (Tesseract: CER 1% at 100, 0% at 150)
    language: str = "en"  # the language OCR reads
    limits: Limits = Limits()


def _needs_ocr(page: PageRecord, mode: str) -> bool:
    if mode == "never" or page.png is None:
        return False
    if mode == "always":
        return True
    from mage_cli.collect.textlayer import text_quality

    return not text_quality(page.text).usable


def _apply_ocr(pages: list[PageRecord], mode: str, options: ExtractOptions,
               sharper: Callable[[list[int]], dict[int, tuple[bytes, int, int]]] | None = None) -> list[PageRecord]:
    """OCR the pages that need it (from a sharper render when `sharper` gives one)."""
    todo = [page for page in pages if _needs_ocr(page, mode)]
    if not todo:
        return pages
    from mage_cli.collect.ocr import ocr_pngs

    renders = sharper([page.number for page in todo]) if sharper is not None else {}
    pngs = [renders[page.number][0] if page.number in renders else page.png for page in todo]
    for page, result in zip(todo, ocr_pngs(pngs, engine=options.ocr_engine, language=options.language)):
        page.text, page.text_source, page.ocr_confidence = result.text, "ocr", float(result.confidence)
    return pages


def _pdf_pages(data: bytes, where: str, options: ExtractOptions) -> list[PageRecord]:
    from mage_cli.collect.pdf import extract_pdf, render_pages

    pages = extract_pdf(data, where=where, dpi=options.dpi, render=True, limits=options.limits)

    def sharper(numbers: list[int]) -> dict[int, tuple[bytes, int, int]]:
        if options.ocr_dpi <= options.dpi:
            return {}
        return render_pages(data, numbers, where=where, dpi=options.ocr_dpi, limits=options.limits)

    return _apply_ocr(pages, options.ocr, options, sharper)


def _image_pages(members: tuple[tuple[str, bytes], ...], where: str, options: ExtractOptions) -> list[PageRecord]:
    from mage_cli.collect.images import extract_image

    pages = []
    for number, (name, data) in enumerate(members, 1):
        page = extract_image(data, where=f"{where}/{name}" if len(members) > 1 else where, limits=options.limits)
        page.number = number
        pages.append(page)
    return _apply_ocr(pages, "never" if options.ocr == "never" else "always", options)


def text_pages(text: str) -> list[str]:
    """A plain-text manual as pages: at form feeds, else about TEXT_PAGE_LINES lines cut at blank lines."""
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    if "\f" in text:
        return [chunk.strip("\n") for chunk in text.split("\f") if chunk.strip()]
    pages, current = [], []
    for line in text.split("\n"):
        current.append(line)
        if len(current) >= TEXT_PAGE_LINES and not line.strip():
            pages.append("\n".join(current).strip("\n"))
            current = []
    if "\n".join(current).strip():
        pages.append("\n".join(current).strip("\n"))
    return pages


def _decode(data: bytes) -> str:
    for encoding in ("utf-8-sig", "cp1252", "latin-1"):
        try:
            return data.decode(encoding)
        except UnicodeDecodeError:
            continue
    return data.decode("latin-1", errors="replace")


def _unfold_ligatures(text: str) -> str:
    # typeset text files keep the fi/fl ligature characters; words read better unfolded
    return text.replace("\ufb01", "fi").replace("\ufb02", "fl").replace("\ufb00", "ff").replace("\ufb03", "ffi")


def extract_pages(doc: SourceDoc, options: ExtractOptions) -> list[PageRecord]:
    """Every page of `doc` with its text and text source (and image, for PDFs and images)."""
    where = doc.source
    if doc.kind == "pdf":
        return _pdf_pages(doc.data, where, options)
    if doc.kind in ("png", "jpeg"):
        return _image_pages(((doc.name, doc.data),), where, options)
    if doc.kind == "images":
        return _image_pages(doc.members, where, options)
    if doc.kind == "html":
        from mage_cli.collect.html import manual_sections

        sections = manual_sections(_decode(doc.data))
        return [PageRecord(number=i, text=text, text_source="html") for i, text in enumerate(sections, 1) if text.strip()]
    if doc.kind == "text":
        texts = text_pages(_unfold_ligatures(_decode(doc.data)))
        return [PageRecord(number=i, text=text, text_source="plain") for i, text in enumerate(texts, 1)]
    if doc.kind == "empty":
        raise CollectError("the file is empty (0 bytes)", reason="empty", where=where,
                           fix="download it again; the copy on disk has no content")
    raise CollectError("not a manual format mage reads (PDF, PNG/JPEG page images, HTML or plain text)",
                       reason="unsupported", where=where, fix="convert it to PDF or pass page images")


def pdf_head(data: bytes, where: str, limits: Limits, pages: int) -> tuple[list[str], int]:
    """The text of a PDF's first `pages` pages and its page count (no renders): what the crawl's policy
    reads of a candidate. Lives here, not in `inspect`, so that a sandboxed child imports no HTTP client."""
    from mage_cli.collect.pdf import extract_pdf

    records = extract_pdf(data, where=where, render=False, limits=limits)
    return [record.text for record in records[:pages]], len(records)


def extract_in_sandbox(doc: SourceDoc, options: ExtractOptions) -> list[PageRecord]:
    """`extract_pages` in a child process bounded by the options' time and memory limits (PDFs and images;
    HTML and text are parsed here: nothing in them can blow up)."""
    if doc.kind not in ("pdf", "png", "jpeg", "images"):
        return extract_pages(doc, options)
    from mage_cli.collect.sandbox import run_limited

    return run_limited(extract_pages, doc, options, seconds=options.limits.max_seconds,
                       memory_bytes=options.limits.max_memory_bytes, where=doc.source)
