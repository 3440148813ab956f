"""What a file is, from its bytes (`sniff`); a file name only breaks ties, it never beats the content."""

from __future__ import annotations

import re

KINDS = ("empty", "pdf", "png", "jpeg", "html", "text", "unknown")

_PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
_JPEG_MAGIC = b"\xff\xd8\xff"
# How an HTML document starts (after a BOM and whitespace), case-insensitive.
_HTML_START = re.compile(rb"^(?:<!doctype\s+html|<html|<head|<body)", re.IGNORECASE)
_HTML_ANYWHERE = re.compile(rb"<html[\s>]", re.IGNORECASE)
_HTML_NAMES = (".html", ".htm", ".xhtml")
_TEXT_NAMES = (".txt", ".text", ".md", ".csv")


def _decoded_head(data: bytes) -> str | None:
    """The first 2 KB as text when it is UTF-8 or UTF-16 with a BOM, else None."""
    head = data[:2048]
    if head.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return head[: len(head) // 2 * 2].decode("utf-16")
        except UnicodeDecodeError:
            return None
    try:
        # A cut in the middle of a multi-byte character at the 2 KB edge is not a decoding failure.
        return head.decode("utf-8")
    except UnicodeDecodeError as err:
        if err.start >= len(head) - 3 and len(data) > len(head):
            return head[: err.start].decode("utf-8", "replace")
        return None


def _few_controls(text: str) -> bool:
    """True when under 5% of the characters are control characters other than whitespace, and none is NUL."""
    if "\x00" in text:
        return False
    controls = sum(1 for ch in text if ord(ch) < 32 and ch not in "\t\n\r\f")
    return controls < 0.05 * max(1, len(text))


def _mostly_printable(data: bytes) -> bool:
    """True when at least 95% of the first 4 KB are printable bytes (a latin-1 or cp1252 text file)."""
    head = data[:4096]
    if b"\x00" in head:
        return False
    printable = sum(1 for b in head if b >= 0x20 or b in (0x09, 0x0A, 0x0D, 0x0C))
    return printable >= 0.95 * len(head)


def _looks_html(head: bytes) -> bool:
    """True when the bytes start like an HTML document (after a BOM and whitespace) or hold an <html> tag."""
    if head.startswith((b"\xff\xfe", b"\xfe\xff")):
        # UTF-16: match the patterns on its UTF-8 re-encoding.
        try:
            head = head[: len(head) // 2 * 2].decode("utf-16").lstrip("\ufeff").encode("utf-8")
        except UnicodeDecodeError:
            return False
    elif head.startswith(b"\xef\xbb\xbf"):
        head = head[3:]
    return bool(_HTML_START.match(head.lstrip()) or _HTML_ANYWHERE.search(head))


def sniff(data: bytes, name: str = "") -> str:
    """The kind of a file: "empty", "pdf", "png", "jpeg", "html", "text" or "unknown".

    Decided from the content; `name` (its file name or URL path) only decides between "html" and
    "text" for an ambiguous text file, never against what the bytes say.
    """
    if not data:
        return "empty"
    if b"%PDF-" in data[:1024]:
        return "pdf"
    if data.startswith(_PNG_MAGIC):
        return "png"
    if data.startswith(_JPEG_MAGIC):
        return "jpeg"
    head = data[:2048]
    if _looks_html(head):
        return "html"
    text = _decoded_head(data)
    if text is not None and not _few_controls(text):
        text = None  # valid UTF-8 made of NULs and control bytes is binary, not text
    if text is not None or _mostly_printable(data):
        lower = name.lower().split("?", 1)[0]
        # Tie-breaker: a text file named .html with some markup in it is HTML (a fragment without <html>).
        if lower.endswith(_HTML_NAMES) and re.search(rb"<[a-zA-Z][^>]*>", head):
            return "html"
        return "text"
    return "unknown"
