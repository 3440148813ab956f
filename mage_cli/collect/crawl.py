"""The crawl: the agent loop that finds a product's manuals on an allowlisted site.

From the start page (a product or search result page), links are followed best first by the policy's
score (ties by URL, so a crawl is deterministic); HTML pages add their links, documents are downloaded,
inspected (the caller's `inspect` reads their first pages) and judged by the policy: kept or dropped,
every drop with its reason. A fetch error is an event and the crawl goes on; a budget ends it with a
final `stopped` event naming the budget.

Whether a download is a page or a document is decided by its bytes, not its URL or Content-Type: a
".pdf" link that answers HTML is dropped ("not a PDF: HTML"), never kept as a manual.
"""

from __future__ import annotations

import heapq
import re
from dataclasses import dataclass
from typing import Callable, Iterator
from urllib.parse import urlsplit

from bs4 import BeautifulSoup
from bs4.dammit import UnicodeDammit

from mage_cli.collect import html as htmlmod
from mage_cli.collect.fetch import Fetched, Fetcher
from mage_cli.collect.policy import Candidate, Policy, model_tokens
from mage_cli.errors import CollectError

EVENT_KINDS = ("visited", "kept", "dropped", "error", "stopped")
DOCUMENT_SUFFIXES = (".pdf",)  # URLs that claim to be documents (for the page budget and "not a PDF")
_PAGE_COUNT = re.compile(rb"/Type\s*/Page(?![A-Za-z])")


@dataclass(frozen=True)
class CrawlBudget:
    """Where a crawl stops: link depth from the start page, HTML pages fetched, documents downloaded
    (kept or not) and total bytes downloaded (the download that crosses it still completes)."""

    max_depth: int = 3
    max_pages: int = 50
    max_documents: int = 20
    max_bytes: int = 512 * 2**20


@dataclass(frozen=True)
class CrawlEvent:
    """One step of a crawl. `kind`: visited (an HTML page), kept, dropped, error (a fetch failed; the
    crawl goes on) or stopped (a budget ended the crawl; last event).

    `reason`: for errors the CollectError code (`http_404`, `off_allowlist`, ...), for stops the budget
    (`max_pages`, ...), otherwise the policy's words; `message`: one line for people."""

    kind: str
    url: str
    depth: int
    reason: str
    fetched: Fetched | None = None
    message: str = ""
    candidate: Candidate | None = None


def content_kind(data: bytes) -> str:
    """What a download is by its bytes: pdf, html, empty or other."""
    if not data.strip():
        return "empty"
    if b"%PDF-" in data[:1024]:  # the header may follow some junk bytes, as PDF readers allow
        return "pdf"
    head = data[:2048].lstrip(b"\xef\xbb\xbf \t\r\n").lower()
    if head.startswith((b"<!doctype html", b"<html", b"<head", b"<body")) or b"<html" in head:
        return "html"
    return "other"


def decode_html(fetched: Fetched) -> str:
    """A page's text: the charset of its Content-Type, else what its bytes and <meta> declare."""
    declared = []
    match = re.search(r"charset=[\"']?([\w.:-]+)", fetched.content_type or "", re.IGNORECASE)
    if match:
        declared.append(match.group(1))
    dammit = UnicodeDammit(fetched.data, known_definite_encodings=declared, is_html=True)
    return dammit.unicode_markup if dammit.unicode_markup is not None else fetched.data.decode("utf-8", "replace")


def target_from_page(page_html: str) -> str | None:
    """The model number a product page is about: the first model-looking token of its <h1>, else its title."""
    soup = BeautifulSoup(page_html, "html.parser")
    heading = soup.find("h1")
    for text in (heading.get_text(" ") if heading else "", htmlmod.title(page_html)):
        tokens = model_tokens(text)
        if tokens:
            return tokens[0]
    return None


def default_candidate(fetched: Fetched, link_text: str = "", target: str | None = None) -> Candidate:
    """A minimal candidate from the file name and link text; the page count from the PDF's page objects
    (0 when they are compressed away), no text."""
    count = len(_PAGE_COUNT.findall(fetched.data)) if content_kind(fetched.data) == "pdf" else 0
    return Candidate(url=fetched.url, filename=fetched.filename, title=link_text or fetched.filename, text="",
                     page_count=count, target=target, link_text=link_text)


def _claims_document(url: str) -> bool:
    return urlsplit(url).path.lower().endswith(DOCUMENT_SUFFIXES)


def crawl(start_url: str, fetcher: Fetcher, policy: Policy, budget: CrawlBudget, *, target: str | None = None,
          inspect: Callable[[Fetched], Candidate | CollectError] | None = None) -> Iterator[CrawlEvent]:
    """Crawl from `start_url`, yielding an event per page visited, document kept or dropped, fetch error,
    and a last `stopped` event when a budget ends it. `target`: the model looked for (None: from the
    start page's h1/title). `inspect` turns a downloaded document into a Candidate (or a CollectError,
    which drops it); by default a minimal one from its name."""
    # the frontier: (-score, url, depth, link text, page title); heapq pops the best score, then the URL
    frontier: list[tuple[float, str, int, str, str]] = [(0.0, start_url, 0, "", "")]
    queued = {start_url}
    seen_final: set[str] = set()
    seen_sha: dict[str, str] = {}
    pages = documents = spent = 0
    pages_skipped = 0

    while frontier:
        negative, url, depth, link_text, _ = heapq.heappop(frontier)
        if documents >= budget.max_documents:
            yield CrawlEvent("stopped", url, depth, "max_documents",
                             message=f"document budget spent: {documents} downloaded, {len(frontier) + 1} link(s) "
                                     "not followed (fix: raise max_documents)")
            return
        if spent >= budget.max_bytes:
            yield CrawlEvent("stopped", url, depth, "max_bytes",
                             message=f"byte budget spent: {spent} bytes downloaded, {len(frontier) + 1} link(s) "
                                     "not followed (fix: raise max_bytes)")
            return
        if pages >= budget.max_pages and not _claims_document(url):
            pages_skipped += 1  # documents already found are still downloaded; further pages are not
            continue
        try:
            fetched = fetcher.get(url)
        except CollectError as err:
            yield CrawlEvent("error", url, depth, err.reason, message=err.one_line())
            continue
        spent += len(fetched.data)
        if fetched.final_url != url and fetched.final_url in seen_final:
            continue  # a redirect to something already handled
        seen_final.add(fetched.final_url)
        kind = content_kind(fetched.data)

        if kind == "html" and not _claims_document(url):
            pages += 1
            page = decode_html(fetched)
            page_title = htmlmod.title(page)
            if depth == 0 and target is None:
                target = target_from_page(page)
            yield CrawlEvent("visited", url, depth, f"page: {page_title or fetched.filename}", fetched=fetched,
                             message=f"visited {url}" + (f" (target {target})" if depth == 0 and target else ""))
            if depth >= budget.max_depth:
                continue
            for link in htmlmod.links(page, fetched.final_url):
                if link.url in queued:
                    continue
                score = policy.score_link(link, page_title, target)
                if score <= 0:
                    if _claims_document(link.url):
                        queued.add(link.url)
                        yield CrawlEvent("dropped", link.url, depth + 1, f"not followed: link scores {score:g}",
                                         message=f"{link.url} ({link.text!r}) not followed: its link scores "
                                                 f"{score:g} for {target or 'the product'}")
                    continue
                queued.add(link.url)
                heapq.heappush(frontier, (-score, link.url, depth + 1, link.text, page_title))
            continue

        if kind != "pdf":
            what = {"html": "HTML", "empty": "empty file"}.get(kind, "unknown content")
            reason = f"empty: {len(fetched.data)} bytes" if kind == "empty" else f"not a PDF: {what}"
            yield CrawlEvent("dropped", url, depth, reason, fetched=fetched,
                             message=f"{url} dropped: {reason}")
            continue

        documents += 1
        if fetched.sha256 in seen_sha:
            reason = f"duplicate of {seen_sha[fetched.sha256]}"
            yield CrawlEvent("dropped", url, depth, reason, fetched=fetched, message=f"{url} dropped: {reason}")
            continue
        seen_sha[fetched.sha256] = url
        inspected = inspect(fetched) if inspect is not None else default_candidate(fetched, link_text, target)
        if isinstance(inspected, CollectError):
            yield CrawlEvent("dropped", url, depth, inspected.reason, fetched=fetched, message=inspected.one_line())
            continue
        inspected.target = inspected.target or target
        inspected.link_text = inspected.link_text or link_text
        decision = policy.judge(inspected)
        yield CrawlEvent("kept" if decision.keep else "dropped", url, depth, decision.reason, fetched=fetched,
                         message=f"{url} {'kept' if decision.keep else 'dropped'}: {decision.reason}",
                         candidate=inspected)

    if pages_skipped:
        yield CrawlEvent("stopped", start_url, 0, "max_pages",
                         message=f"page budget spent: {pages} HTML pages fetched, {pages_skipped} page link(s) "
                                 "not followed (fix: raise max_pages)")
