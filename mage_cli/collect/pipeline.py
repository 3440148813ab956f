"""One document from bytes to its folder: extract pages, filter (page count, resolution, language,
duplicates), type the pages, guess brand/model/category, write the folder atomically and a manifest line.

A collection folder (`--out`) holds `manifest.jsonl` and one folder per kept manual:
`<id>/hag.yaml` (the draft), `<id>/pages/page-NNN.png|.txt`, `<id>/pages.jsonl` (per page: text source,
OCR confidence, language, type with confidence and evidence, layout cues) and `<id>/source.<ext>`.
A manual's folder appears whole or not at all (built under `.partial-*`, then renamed); a rerun skips
every document the manifest has decided with the same options and resumes the rest.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from collections import Counter
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from mage_cli.collect.draft import build_draft, manual_id
from mage_cli.collect.extract import ExtractOptions, extract_in_sandbox
from mage_cli.collect.identify import identify
from mage_cli.collect.manifest import MANIFEST_NAME, ManifestState, append_record, manifest_record
from mage_cli.collect.model import PageRecord, SourceDoc
from mage_cli.errors import CollectError, MageError

PARTIAL_PREFIX = ".partial-"
SOURCE_EXTENSIONS = {"pdf": "pdf", "html": "html", "text": "txt", "png": "png", "jpeg": "jpg"}


@dataclass(frozen=True)
class CollectOptions:
    """Everything that decides what is kept (hashed into each manifest line, so a rerun with other options
    decides again) plus where it goes."""

    out: Path
    language: str = "en"
    dpi: int = 100
    ocr: str = "auto"
    min_pages: int = 1
    max_pages: int = 500
    min_image_side: int = 500  # pixels: a photographed page whose shorter side is smaller is too coarse to read
    near_duplicates: bool = True
    typer: str = "embedding"
    typer_endpoint: str | None = None
    typer_model: str | None = None
    extract: ExtractOptions = field(default_factory=ExtractOptions)

    def key(self) -> str:
        """16 hex digits naming the deciding options."""
        deciding = asdict(self)
        deciding.pop("out")
        return hashlib.sha256(json.dumps(deciding, sort_keys=True, default=str).encode()).hexdigest()[:16]


@dataclass
class Outcome:
    """What became of one document: its manifest record, and for a kept manual its folder and page types."""

    record: dict[str, Any]
    folder: Path | None = None
    types: Counter[str] = field(default_factory=Counter)
    resumed: bool = False

    @property
    def kept(self) -> bool:
        """True when the manual was kept."""
        return self.record["status"] == "kept"


def make_page_typer(name: str = "embedding", *, endpoint: str | None = None, model: str | None = None) -> Any:
    """The page typer called `name` (PAGE_TYPERS: "embedding", offline; "openai", at `endpoint`)."""
    from mage_cli.collect.pagetype import PAGE_TYPERS

    factory = PAGE_TYPERS.get(name)
    if name == "openai":
        from mage_cli.llm import ChatClient

        return factory(ChatClient(endpoint, model or "gpt-4o-mini", label="--endpoint"))
    return factory.load()


def _keep_language(pages: list[PageRecord], language: str) -> tuple[list[PageRecord], dict[str, list[int]]]:
    """The pages in `language` (undetermined pages inside its span too), and language -> page numbers."""
    from mage_cli.collect.language import page_languages

    guesses = page_languages([page.text for page in pages])
    sections: dict[str, list[int]] = {}
    for page, guess in zip(pages, guesses):
        page.language = guess.language or "und"
        page.language_confidence = round(float(guess.confidence), 4)
        sections.setdefault(page.language, []).append(page.number)
    mine = sections.get(language, [])
    if not mine:
        return [], sections
    first, last = mine[0], mine[-1]
    kept = [p for p in pages if p.language == language or (p.language == "und" and first <= p.number <= last)]
    if len(sections) == 1 and "und" in sections:  # nothing readable to tell by (a scan OCR'd as never): keep all
        kept = list(pages)
    return kept, sections


def page_ranges(numbers: list[int]) -> str:
    """Page numbers as ranges: [1, 2, 3, 7] -> "1-3,7"."""
    out, start, prev = [], None, None
    for n in numbers:
        if start is None:
            start = prev = n
        elif n == prev + 1:
            prev = n
        else:
            out.append(f"{start}-{prev}" if prev != start else str(start))
            start = prev = n
    if start is not None:
        out.append(f"{start}-{prev}" if prev != start else str(start))
    return ",".join(out)


class Collector:
    """Collects documents into one folder; one instance per run (it holds the manifest's state, the
    near-duplicate index of the manuals kept so far and the page typer)."""

    def __init__(self, options: CollectOptions) -> None:
        from mage_cli.collect.sandbox import start_server

        start_server()  # its imports (about 0.5 s) overlap with this run's set-up and a crawl's fetches
        self.options = options
        self.out = options.out
        self.out.mkdir(parents=True, exist_ok=True)
        for stale in self.out.glob(f"{PARTIAL_PREFIX}*"):  # a run killed while writing a folder
            shutil.rmtree(stale, ignore_errors=True)
        self.manifest = self.out / MANIFEST_NAME
        self.state = ManifestState.load(self.manifest)
        self.key = options.key()
        self._typer: Any = None
        self._dedup: Any = None

    # --- the stages -------------------------------------------------------------------------------
    def _page_typer(self) -> Any:
        if self._typer is None:
            self._typer = make_page_typer(self.options.typer, endpoint=self.options.typer_endpoint,
                                          model=self.options.typer_model)
        return self._typer

    def _dedup_index(self) -> Any:
        """The near-duplicate index over the manuals kept so far (earlier runs' read back from their folders)."""
        if self._dedup is None:
            from mage_cli.collect.dedup import NearDuplicateIndex, fingerprint

            self._dedup = NearDuplicateIndex()
            for record in self.state.kept.values():
                folder = self.out / record.get("manual", "")
                texts = [p.read_text(encoding="utf-8") for p in sorted((folder / "pages").glob("page-*.txt"))]
                if texts:
                    self._dedup.add(record["manual"], fingerprint(texts), self.options.language)
        return self._dedup

    def _type_pages(self, pages: list[PageRecord]) -> None:
        from mage_cli.collect.pagetype import PageInput

        # positions among the kept pages: the English half of a bilingual manual reads as a whole manual
        inputs = [PageInput(text=p.text, number=i, page_count=len(pages),
                            image_area=float(p.cues.get("image_area", 0.0)), font_ratio=float(p.cues.get("font_ratio", 1.0)))
                  for i, p in enumerate(pages, 1)]
        for page, found in zip(pages, self._page_typer().predict(inputs)):
            page.type, page.type_confidence, page.type_evidence = found.type, float(found.confidence), found.evidence

    # --- one document -----------------------------------------------------------------------------
    def _base(self, doc: SourceDoc) -> dict[str, Any]:
        return {"source": doc.source, "final_url": doc.final_url if doc.final_url != doc.source else None,
                "name": doc.name, "sha256": doc.sha256, "kind": doc.kind, "options": self.key}

    def _drop(self, doc: SourceDoc, reason: str, message: str, **extra: Any) -> Outcome:
        record = manifest_record(**self._base(doc), status="dropped", reason=reason, message=message, **extra)
        append_record(self.manifest, record)
        self.state.note(record)
        return Outcome(record)

    def drop_unfetched(self, source: str, error: CollectError, *, sha256: str | None = None,
                       name: str | None = None) -> Outcome:
        """Record a document that never reached the pipeline (a fetch error, an unreadable path, a crawl's
        drop), with its sha256 and name when it was downloaded."""
        record = manifest_record(source=source, name=name, sha256=sha256, status="dropped", reason=error.reason,
                                 message=error.one_line(), options=self.key)
        append_record(self.manifest, record)
        self.state.note(record)
        return Outcome(record)

    def collect(self, doc: SourceDoc) -> Outcome:
        """Decide one document: kept (its folder written) or dropped (with the reason); resumed when an
        earlier run decided it with the same options."""
        earlier = self.state.decided.get((doc.source, doc.sha256, self.key))
        if earlier is not None and (earlier["status"] == "dropped" or (self.out / earlier["manual"] / "hag.yaml").exists()):
            return Outcome(earlier, folder=self.out / earlier["manual"] if earlier["status"] == "kept" else None,
                           types=self._folder_types(earlier), resumed=True)
        twin = self.state.kept.get(doc.sha256)
        if twin is not None and (self.out / twin["manual"]).exists():
            return self._drop(doc, "duplicate", f"the same file (sha256) as {twin['source']}", duplicate_of=twin["manual"])
        named = doc.name.lower().rsplit(".", 1)[-1] if "." in doc.name else ""
        if named == "pdf" and doc.kind not in ("pdf", "empty"):  # a login page or error page saved as .pdf
            return self._drop(doc, "not_a_pdf", f"named .pdf but the content is {doc.kind}",)
        try:
            pages = extract_in_sandbox(doc, self.options.extract)
        except CollectError as err:
            return self._drop(doc, err.reason, err.one_line())
        return self._filter_and_write(doc, pages)

    def _filter_and_write(self, doc: SourceDoc, pages: list[PageRecord]) -> Outcome:
        total = max((p.number for p in pages), default=0)
        opts = self.options
        if total < opts.min_pages:
            return self._drop(doc, "too_few_pages", f"{total} page(s), fewer than --min-pages {opts.min_pages}",
                              page_count=total)
        if total > opts.max_pages:
            return self._drop(doc, "too_many_pages", f"{total} pages, more than --max-pages {opts.max_pages}",
                              page_count=total)
        if doc.kind in ("png", "jpeg", "images"):
            coarse = [p.number for p in pages if min(p.width, p.height) < opts.min_image_side]
            if coarse:
                return self._drop(doc, "low_resolution", f"page(s) {page_ranges(coarse)} are under {opts.min_image_side} "
                                  "pixels on their shorter side: too coarse to read", page_count=total)
        kept, languages = _keep_language(pages, opts.language)
        if not kept:
            found = "; ".join(f"{lang} {page_ranges(nums)}" for lang, nums in sorted(languages.items()))
            return self._drop(doc, "language", f"no pages in {opts.language!r} (found {found})", page_count=total,
                              languages=languages)
        if opts.near_duplicates:
            from mage_cli.collect.dedup import fingerprint

            fp = fingerprint([p.text for p in kept])
            match = self._dedup_index().match(fp, opts.language)
            if match is not None:
                return self._drop(doc, match.kind, f"{match.kind.replace('_', ' ')} of {match.doc_id} "
                                  f"(similarity {match.similarity:.2f})", duplicate_of=match.doc_id,
                                  similarity=round(float(match.similarity), 4), page_count=total, languages=languages)
        self._type_pages(kept)
        identity = identify([p.text for p in kept])
        hag_id = manual_id(identity, doc.name, doc.sha256)
        draft = build_draft(identity=identity, hag_id=hag_id, source=doc.source, sha256=doc.sha256,
                            file_name=f"source.{SOURCE_EXTENSIONS[doc.kind]}" if doc.kind in SOURCE_EXTENSIONS else None,
                            page_count=total, language=opts.language, languages=languages, pages=kept,
                            images=any(p.png for p in kept))
        folder = self._write_folder(doc, hag_id, draft, kept)
        record = manifest_record(**self._base(doc), status="kept", reason="kept", manual=hag_id, page_count=total,
                                 pages_kept=len(kept), languages=languages,
                                 ocr_pages=sum(p.text_source == "ocr" for p in kept),
                                 message=f"{len(kept)} of {total} page(s) kept ({opts.language})")
        append_record(self.manifest, record)
        self.state.note(record)
        if opts.near_duplicates:
            self._dedup_index().add(hag_id, fp, opts.language)
        return Outcome(record, folder=folder, types=Counter(p.type for p in kept))

    def _folder_types(self, record: dict[str, Any]) -> Counter[str]:
        if record["status"] != "kept":
            return Counter()
        path = self.out / record["manual"] / "pages.jsonl"
        types: Counter[str] = Counter()
        if path.exists():
            for line in path.read_text(encoding="utf-8").splitlines():
                if line.strip():
                    types[json.loads(line).get("type", "?")] += 1
        return types

    def _write_folder(self, doc: SourceDoc, hag_id: str, draft: dict[str, Any], pages: list[PageRecord]) -> Path:
        """Write the manual's folder under a partial name, check the draft, then rename it into place."""
        from mage_cli.fileio import dump_yaml
        from mage_cli.hag.validate import check_hag

        problems = check_hag(draft)
        if problems:
            raise MageError(f"the draft of {doc.source} fails validation: {problems[0].message}",
                            where=".".join(map(str, problems[0].path)), fix="report this as a bug in mage collect")
        partial = self.out / f"{PARTIAL_PREFIX}{hag_id}-{os.getpid()}"
        shutil.rmtree(partial, ignore_errors=True)
        (partial / "pages").mkdir(parents=True)
        for page in pages:
            stem = partial / "pages" / f"page-{page.number:03d}"
            stem.with_suffix(".txt").write_text(page.text if page.text.endswith("\n") or not page.text else page.text + "\n",
                                                encoding="utf-8")
            if page.png:
                stem.with_suffix(".png").write_bytes(page.png)
        records = ({k: v for k, v in p.as_json().items() if k != "text"} for p in pages)  # the text is in page-NNN.txt
        (partial / "pages.jsonl").write_text("".join(json.dumps(r, ensure_ascii=False, sort_keys=True) + "\n"
                                                     for r in records), encoding="utf-8")
        if doc.kind in SOURCE_EXTENSIONS:
            (partial / f"source.{SOURCE_EXTENSIONS[doc.kind]}").write_bytes(doc.data)
        (partial / "hag.yaml").write_text(dump_yaml(draft), encoding="utf-8")
        final = self.out / hag_id
        if final.exists():  # the same manual collected before with other options: replace it whole
            old = self.out / f"{PARTIAL_PREFIX}old-{hag_id}-{os.getpid()}"
            final.rename(old)
            partial.rename(final)
            shutil.rmtree(old, ignore_errors=True)
        else:
            partial.rename(final)
        return final
