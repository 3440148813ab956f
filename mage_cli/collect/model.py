"""The records passed between the stages of `mage collect`."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

# Text sources a page's text can come from.
TEXT_SOURCES = ("text_layer", "ocr", "html", "plain", "none")


@dataclass(frozen=True)
class Limits:
    """Safety bounds for one input document (a crawler faces hostile input)."""

    max_file_bytes: int = 64 * 2**20  # a file read or downloaded
    max_pages: int = 600  # pages a PDF may declare
    max_seconds: float = 120.0  # wall time to process one document (rendering, text, OCR)
    max_image_pixels: int = 60_000_000  # a page image (or an image input) larger than this is refused
    max_memory_bytes: int = 2 * 2**30  # address space the worker parsing one document may add to what it inherits


@dataclass
class PageRecord:
    """One page of a manual as extracted: its text (and where the text came from), its image, layout cues.

    `number` is 1-based in the source document (page numbers survive language filtering).
    `cues` holds layout cues as floats: `image_area` (fraction of the page covered by images, 0..1),
    `font_ratio` (largest font size over the median one, 1.0 when unknown), `chars`, `lines`.
    """

    number: int
    text: str
    text_source: str
    png: bytes | None = None
    width: int = 0
    height: int = 0
    ocr_confidence: float | None = None
    text_layer_score: float | None = None  # textlayer.text_quality score of the text layer, when there was one
    cues: dict[str, float] = field(default_factory=dict)
    language: str | None = None
    language_confidence: float | None = None
    type: str | None = None
    type_confidence: float | None = None
    type_evidence: str | None = None

    def as_json(self) -> dict[str, Any]:
        """The page as a manifest/debug record (no image bytes)."""
        return {k: v for k, v in self.__dict__.items() if k != "png" and v is not None}


@dataclass
class SourceDoc:
    """A document as read or downloaded, before processing."""

    data: bytes
    name: str  # a safe file name (no folders)
    source: str  # the path or URL it came from
    sha256: str
    kind: str  # sniff.sniff(): pdf | png | jpeg | html | text; "images": a folder of page images (`members`)
    final_url: str | None = None
    members: tuple[tuple[str, bytes], ...] = ()  # kind "images": (file name, bytes) per page, in page order
