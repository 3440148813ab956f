"""The HAG draft of a collected manual: the document and page layers, every guess marked
`status: proposed, by: mage-collect`; parts, states and logic are left to `mage annotate` (the draft's
`lacks`)."""

from __future__ import annotations

import re
from typing import Any

from mage_cli.collect.identify import Identity
from mage_cli.collect.model import PageRecord

BY = "mage-collect"


def slug(text: str) -> str:
    """An id fragment: lower-case letters and digits joined by single underscores."""
    return re.sub(r"_+", "_", re.sub(r"[^a-z0-9]+", "_", text.lower())).strip("_")


def manual_id(identity: Identity, name: str, sha256: str) -> str:
    """`brand_model_<sha8>` (or the file name's stem when the text names no model): stable for one file."""
    stem = "_".join(slug(x) for x in (identity.brand or "", identity.model or "") if x and slug(x))
    if not identity.model:
        stem = slug(name.rsplit(".", 1)[0]) or "manual"
    return f"{stem[:48].strip('_')}_{sha256[:8]}"


def _page(record: PageRecord, folder_of: dict[str, str]) -> dict[str, Any]:
    page: dict[str, Any] = {"number": record.number, "type": record.type or "operating_instructions"}
    title = next((line.strip() for line in record.text.splitlines() if line.strip()), "")
    if title:
        page["title"] = title[:120]
    if "png" in folder_of:
        page["file"] = folder_of["png"].format(n=record.number)
    page["text_file"] = folder_of["txt"].format(n=record.number)
    if record.language:
        page["language"] = record.language
    page["text_source"] = record.text_source
    if record.ocr_confidence is not None:
        page["ocr_confidence"] = round(float(record.ocr_confidence), 4)
    if record.type_confidence is not None:
        page["type_confidence"] = round(float(record.type_confidence), 4)
    if record.type_evidence:
        page["type_evidence"] = record.type_evidence
    page["provenance"] = {"page": record.number, "status": "proposed", "by": BY}
    return page


def build_draft(*, identity: Identity, hag_id: str, source: str, sha256: str, file_name: str | None,
                page_count: int, language: str, languages: dict[str, list[int]], pages: list[PageRecord],
                images: bool) -> dict[str, Any]:
    """The draft HAG (a dict ready for YAML) for the kept pages of one manual."""
    lacks = ["parts", "states", "logic"] + ([] if identity.category else ["category"])
    document: dict[str, Any] = {
        "id": f"manual_{hag_id}",
        "brand": identity.brand or "unknown",
        "model": identity.model or "unknown",
        "language": language,
        "source": source,
        "page_count": page_count,
        "sha256": sha256,
        "provenance": {"status": "proposed", "by": BY},
    }
    if file_name:
        document["file"] = file_name
    if len(languages) > 1 or language not in languages:
        document["languages"] = {lang: numbers for lang, numbers in sorted(languages.items())}
    folder_of = {"txt": "pages/page-{n:03d}.txt"}
    if images:
        folder_of["png"] = "pages/page-{n:03d}.png"
    return {
        "schema_version": 2,
        "id": hag_id,
        "category": identity.category or "unknown",
        "draft": {"stage": "collected", "by": BY, "lacks": lacks},
        "document": document,
        "pages": [_page(record, folder_of) for record in pages],
        "parts": [],
    }
