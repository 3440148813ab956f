"""collect.crawl on the loopback fixture site: the two real manuals kept (the user manual and the
quick-start guide: both are the target product's instructions, see collect.policy), every decoy dropped
with its reason, every bad case an event with its reason code while the crawl goes on, robots.txt
respected, budgets, and a rerun over the same content store that downloads nothing it already has."""

from __future__ import annotations

import io

import pytest

from mage_cli.collect.crawl import CrawlBudget, CrawlEvent, content_kind, crawl, target_from_page
from mage_cli.collect.fetch import ContentStore, Fetched, FetchConfig, Fetcher
from mage_cli.collect.policy import Candidate, KeywordPolicy
from mage_cli.errors import CollectError

from .site import BAD_CASES, FixtureSite, default_site, other_product, product

pypdf = pytest.importorskip("pypdf")  # the test's inspection reads the PDFs' first pages with it

MODEL = product()["model"]
SLUG = MODEL.lower()
OTHER = other_product()["model"]
USER_MANUAL = f"/docs/{MODEL}-user-manual.pdf"
QUICK_START = f"/docs/{SLUG}-quick-start.pdf"
DROPS = {  # path -> the reason it is dropped
    f"/docs/{SLUG}-technical.pdf": "decoy: spec sheet (1 page, no instructions)",
    "/docs/range.pdf": "decoy: brochure (2 pages, no instructions)",
    f"/docs/{OTHER}-manual.pdf": f"another product: names {OTHER}, not {MODEL}",
    f"/docs/{SLUG}-energy-label.pdf": "not followed: link scores",
    "/download?id=7": "duplicate of ",
    "/download?id=8": "duplicate of ",
    "/docs/care-instructions.pdf": "not a PDF: HTML",
    "/docs/addendum.pdf": "empty: 0 bytes",
}


def inspect(fetched: Fetched) -> Candidate | CollectError:
    """The first three pages' text and the page count, as the collect pipeline would read them."""
    try:
        reader = pypdf.PdfReader(io.BytesIO(fetched.data))
        text = "\n".join(page.extract_text() or "" for page in reader.pages[:3])
    except Exception as err:  # pypdf raises many kinds on a broken file
        return CollectError(f"{fetched.url} is not a readable PDF ({type(err).__name__})", reason="unreadable",
                            fix="leave it out")
    return Candidate(url=fetched.url, filename=fetched.filename, title=(text.splitlines() or [""])[0], text=text,
                     page_count=len(reader.pages))


def config(site: FixtureSite, **overrides: object) -> FetchConfig:
    options = dict(allow=(site.host,), max_bytes=256 * 1024, timeout=0.5, retries=1, backoff=0.01,
                   host_interval=0.0)
    options.update(overrides)
    return FetchConfig(**options)  # type: ignore[arg-type]


def run(site: FixtureSite, budget: CrawlBudget = CrawlBudget(), store: ContentStore | None = None,
        **options: object) -> tuple[list[CrawlEvent], Fetcher]:
    fetcher = Fetcher(config(site), store=store)
    options.setdefault("inspect", inspect)
    return list(crawl(site.url("/"), fetcher, KeywordPolicy(), budget, **options)), fetcher  # type: ignore[arg-type]


def path(site: FixtureSite, event: CrawlEvent) -> str:
    return event.url[len(site.url("")):]


@pytest.fixture(scope="module")
def site():
    with default_site() as running:
        yield running


@pytest.fixture(scope="module")
def first(site, tmp_path_factory):
    """One crawl of the default site into a fresh store: (events, fetcher, store folder, requested paths)."""
    folder = tmp_path_factory.mktemp("store")
    site.clear_log()
    events, fetcher = run(site, store=ContentStore(folder))
    return events, fetcher, folder, site.paths()


def by_path(site: FixtureSite, events: list[CrawlEvent]) -> dict[str, CrawlEvent]:
    return {path(site, e): e for e in events}


def test_keeps_exactly_the_user_manual_and_the_quick_start_guide(site, first):
    events = first[0]
    kept = {path(site, e): e for e in events if e.kind == "kept"}
    assert set(kept) == {USER_MANUAL, QUICK_START}
    assert kept[USER_MANUAL].reason.startswith("instruction manual (14 pages:")
    assert kept[QUICK_START].reason.startswith("quick-start guide (2 pages:")
    for event in kept.values():
        assert event.fetched is not None and event.fetched.data[:5] == b"%PDF-"
        assert event.candidate is not None and event.candidate.target == MODEL and event.candidate.link_text


def test_the_target_comes_from_the_start_page(site, first):
    start = first[0][0]
    assert start.kind == "visited" and start.depth == 0 and f"target {MODEL}" in start.message
    assert target_from_page("<title>Shop</title><h1>Kelvor KX-2150 dishwasher</h1>") == "KX-2150"
    assert target_from_page("<title>Kelvor KX2150 | Kelvor</title>") == "KX2150"
    assert target_from_page("<h1>All dishwashers</h1>") is None


def test_every_decoy_is_dropped_with_its_reason(site, first):
    events = by_path(site, first[0])
    for where, reason in DROPS.items():
        assert events[where].kind == "dropped", where
        assert events[where].reason.startswith(reason), (where, events[where].reason)
        assert events[where].message and "\n" not in events[where].message
    assert events["/download?id=7"].reason == f"duplicate of {site.url(USER_MANUAL)}"
    assert events["/download?id=7"].fetched.filename == "passwd.pdf"
    assert events["/download?id=8"].fetched.filename == "evil.pdf"


def test_every_bad_case_is_an_event_with_its_reason_and_the_crawl_goes_on(site, first):
    events = first[0]
    found = by_path(site, events)
    for where, reason in BAD_CASES.items():
        event = found[where]
        assert event.reason.startswith(reason), (where, event.reason)
        assert event.kind == ("dropped" if reason.startswith(("not a", "empty")) else "error")
        assert "\n" not in event.message and site.url("") in event.message
    errors = [i for i, e in enumerate(events) if e.kind == "error"]
    assert errors and errors[0] < max(i for i, e in enumerate(events) if e.kind in ("kept", "dropped"))
    assert events[-1].kind != "stopped"  # no budget was hit: the frontier ran dry
    assert {e.kind for e in events} == {"visited", "kept", "dropped", "error"}


def test_robots_txt_is_respected(site, first):
    requested = first[3]
    assert requested.count("/robots.txt") == 1
    assert not any(p.startswith("/private/") for p in requested)
    assert by_path(site, first[0])["/private/service-manual.pdf"].reason == "robots_disallowed"


def test_links_the_policy_rejects_are_never_fetched(site, first):
    requested = set(first[3])
    for chrome in ("/login", "/cart", "/careers", "/press", "/de/", "/fr/", f"/docs/{SLUG}-energy-label.pdf"):
        assert chrome not in requested
    assert not any(p.startswith("/go/hop6") for p in requested)  # the redirect chain was cut at 5 hops


def test_a_rerun_with_the_same_store_downloads_nothing_it_has(site, first):
    events, _, folder, _ = first
    site.clear_log()
    again, fetcher = run(site, store=ContentStore(folder))
    requested = site.paths()
    stored = {path(site, e) for e in events if e.fetched is not None}
    assert USER_MANUAL in stored and QUICK_START in stored and "/" in stored
    assert not stored & set(requested)  # no page or document it already had
    # what it does ask for is only what failed the first time (errors are not cached)
    failed = {path(site, e) for e in events if e.kind == "error"} - {"/private/service-manual.pdf"}
    assert set(requested) - {"/robots.txt"} <= {p for f in failed for p in _hops(f)}
    assert fetcher.network_requests == len(requested)
    assert [(e.kind, e.url, e.reason) for e in again] == [(e.kind, e.url, e.reason) for e in events]


def _hops(start: str) -> list[str]:
    """The paths a failing start path leads through on the default site."""
    if start == "/go/latest":
        return ["/go/latest", "/go/latest-b"]
    if start == "/go/hop0":
        return [f"/go/hop{i}" for i in range(9)]
    return [start]


def test_an_explicit_target_changes_what_is_kept(site):
    events, _ = run(site, target=OTHER)
    kept = [path(site, e) for e in events if e.kind == "kept"]
    assert kept == [f"/docs/{OTHER}-manual.pdf"]
    copies = [e for e in events if path(site, e) in (USER_MANUAL, "/download?id=7")]
    assert copies[0].reason == f"another product: names {MODEL}, not {OTHER}"  # the first copy; then duplicates
    assert copies[1].reason.startswith("duplicate of ")


def test_budgets_stop_the_crawl_with_a_final_event(site):
    events, _ = run(site, CrawlBudget(max_documents=2))
    assert events[-1].kind == "stopped" and events[-1].reason == "max_documents"
    assert sum(e.kind in ("kept", "dropped") and e.fetched is not None and content_kind(e.fetched.data) == "pdf"
               for e in events) == 2
    events, _ = run(site, CrawlBudget(max_pages=1))
    assert [e.kind for e in events].count("visited") == 1
    assert events[-1].kind == "stopped" and events[-1].reason == "max_pages" and "max_pages" in events[-1].message
    assert "/docs/range.pdf" in by_path(site, events)  # documents found before the budget still come in
    events, _ = run(site, CrawlBudget(max_depth=1))
    assert [path(site, e) for e in events if e.kind == "visited"] == ["/", f"/support/{SLUG}"]
    assert not any(e.depth > 1 for e in events)
    events, _ = run(site, CrawlBudget(max_bytes=1))
    assert [e.kind for e in events] == ["visited", "stopped"] and events[-1].reason == "max_bytes"


def test_crawls_are_deterministic(site):
    budget = CrawlBudget(max_documents=4)
    one, _ = run(site, budget)
    two, _ = run(site, budget)
    assert [(e.kind, e.url, e.depth, e.reason) for e in one] == [(e.kind, e.url, e.depth, e.reason) for e in two]


def test_without_inspect_documents_are_judged_by_their_names(site):
    events, _ = run(site, CrawlBudget(max_documents=6), inspect=None)
    found = by_path(site, events)
    assert found[USER_MANUAL].kind == "kept" and "text not read" in found[USER_MANUAL].reason
    assert found[USER_MANUAL].candidate.page_count == 14  # counted from the PDF's page objects
    assert found[f"/docs/{SLUG}-technical.pdf"].kind == "dropped"


def test_an_inspection_error_drops_the_document(site):
    def refuse(fetched: Fetched) -> CollectError:
        return CollectError(f"{fetched.url} is encrypted", reason="encrypted", fix="ask for an open copy")

    events, _ = run(site, CrawlBudget(max_documents=1), inspect=refuse)
    dropped = [e for e in events if e.kind == "dropped" and e.fetched is not None]
    assert dropped[0].reason == "encrypted" and "(fix: ask for an open copy)" in dropped[0].message


def test_a_failing_start_page_is_one_error_event():
    with FixtureSite() as empty:
        events = list(crawl(empty.url("/nothing"), Fetcher(config(empty)), KeywordPolicy(), CrawlBudget()))
    assert [(e.kind, e.reason) for e in events] == [("error", "http_404")]


def test_a_document_as_the_start_url_is_judged(site):
    fetcher = Fetcher(config(site))
    events = list(crawl(site.url(USER_MANUAL), fetcher, KeywordPolicy(), CrawlBudget(), target=MODEL,
                        inspect=inspect))
    assert [(e.kind, e.depth) for e in events] == [("kept", 0)]


def test_content_kind_reads_the_bytes():
    assert content_kind(b"%PDF-1.7\n...") == "pdf" and content_kind(b"\x00junk%PDF-1.4") == "pdf"
    assert content_kind(b"\xef\xbb\xbf<!DOCTYPE html><html>") == "html" and content_kind(b"  \n") == "empty"
    assert content_kind(b"\x89PNG\r\n") == "other"
