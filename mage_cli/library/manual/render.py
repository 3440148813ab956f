"""Writing a manual to disk: the PDF, and one text file and one image per page."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mage_cli.fileio import write_bytes_atomic
from mage_cli.library.manual.blocks import page_to_text
from mage_cli.library.manual.draw import page_png
from mage_cli.library.manual.pdf import manual_pdf
from mage_cli.library.manual.text import build_pages


@dataclass(frozen=True)
class WrittenFile:
    """One file written by the renderer."""

    path: Path
    size: int


@dataclass
class ManualFiles:
    """Every file `render_manual` wrote, with byte sizes."""

    out_dir: Path
    pdf: WrittenFile
    texts: list[WrittenFile] = field(default_factory=list)
    images: list[WrittenFile] = field(default_factory=list)

    @property
    def files(self) -> list[WrittenFile]:
        """All written files: the PDF, then texts and images."""
        return [self.pdf, *self.texts, *self.images]

    @property
    def total_bytes(self) -> int:
        """Total size of the written files in bytes."""
        return sum(f.size for f in self.files)


def _target(out_dir: Path, relative: Any, default: str) -> Path:
    rel = Path(str(relative or default))
    if rel.is_absolute() or ".." in rel.parts:
        rel = Path(default)
    return out_dir / rel


def _write(path: Path, data: bytes) -> WrittenFile:
    write_bytes_atomic(path, data)
    return WrittenFile(path, len(data))


def render_manual(hag: dict[str, Any], out_dir: Path, *, images: bool = True) -> ManualFiles:
    """Write manual.pdf plus pages/page-NN.txt (and .png unless images=False) for every page of `hag`."""
    out_dir = Path(out_dir)
    pages = build_pages(hag)
    meta = {p["number"]: p for p in hag.get("pages", []) or []}
    doc = hag.get("document", {}) or {}
    pdf = _write(_target(out_dir, doc.get("file"), "manual.pdf"), manual_pdf(pages, hag))
    result = ManualFiles(out_dir, pdf)
    for page in pages:
        info = meta.get(page.number, {})
        stem = f"pages/page-{page.number:02d}"
        text_path = _target(out_dir, info.get("text_file"), f"{stem}.txt")
        result.texts.append(_write(text_path, page_to_text(page).encode("utf-8")))
        if images:
            image_path = _target(out_dir, info.get("file"), f"{stem}.png")
            result.images.append(_write(image_path, page_png(page, hag)))
    return result
