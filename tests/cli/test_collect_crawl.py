"""`mage collect crawl` end to end against the loopback fixture site: the crawl keeps exactly the
product's manuals (drafts written), drops every decoy and every hostile document with its reason in the
manifest, and a rerun downloads nothing it already has."""

from __future__ import annotations

import json

import pytest

from mage_cli.cli.app import main
from tests.collect import docs_fixtures as fx
from tests.collect.site import BAD_CASES, default_site, product

HOSTILE = {  # path -> the reason the manifest must give
    "/docs/encrypted-manual.pdf": "encrypted",
    "/docs/truncated-manual.pdf": "truncated",
    "/docs/bomb-manual.pdf": "too_many_pages",
}
# an inflate bomb is stopped by the memory budget; pdfium aborts on the failed allocation, which the
# parent tells from a crash only when the address space grew first (docs/collect.md)
BOMB = "/docs/inflating-manual.pdf"


@pytest.fixture(scope="module")
def site():
    running = default_site()
    support = next(p for p in running.routes if p.startswith("/support/"))
    extra = "".join(f"<li><a href='{path}'>User manual {product()['model']} ({path.rsplit('/', 1)[1]})</a></li>"
                    for path in [*HOSTILE, BOMB])
    page = running.routes[support].body.decode("utf-8").replace("</ul>", extra + "</ul>", 1)
    running.page(support, page)
    running.pdf("/docs/encrypted-manual.pdf", fx.encrypted_pdf())
    running.pdf("/docs/truncated-manual.pdf", fx.truncated_pdf())
    running.pdf("/docs/bomb-manual.pdf", fx.page_bomb_pdf())
    running.pdf("/docs/inflating-manual.pdf", fx.deflate_bomb_pdf(2**26))  # 130 KB inflating to 64 MiB
    with running:
        yield running


def _crawl(site, out, capsys) -> tuple[int, list[dict], str]:
    code = main(["collect", "crawl", site.url("/"), "--out", str(out), "--allow", site.host, "--rate", "0",
                 "--timeout", "1.0", "--retries", "1", "--max-redirects", "5", "--max-file-mb", "0.25", "--dpi", "50", "--format", "jsonl",
                 "--doc-seconds", "20", "--doc-memory-mb", "48"])
    captured = capsys.readouterr()
    return code, [json.loads(line) for line in captured.out.splitlines()], captured.err


def test_the_crawl_keeps_the_manuals_and_drops_the_rest_with_reasons(site, tmp_path, capsys) -> None:
    out = tmp_path / "collected"
    code, records, err = _crawl(site, out, capsys)
    assert code == 0, err[-500:]
    kept = [r for r in records if r["status"] == "kept"]
    kept_paths = sorted(r["source"][len(site.url("")):] for r in kept)
    assert kept_paths == sorted([f"/docs/{product()['model']}-user-manual.pdf", f"/docs/{product()['model'].lower()}-quick-start.pdf"])
    for record in kept:
        assert (out / record["manual"] / "hag.yaml").exists()
        assert main(["validate", str(out / record["manual"] / "hag.yaml")]) == 0
    dropped = {r["source"][len(site.url("")):]: r for r in records if r["status"] == "dropped"}
    for path, reason in HOSTILE.items():
        assert dropped[path]["reason"] == reason, dropped[path]
    assert dropped[BOMB]["reason"] in ("too_much_memory", "crashed"), dropped[BOMB]
    assert "memory" in dropped[BOMB]["message"]
    for path, reason in BAD_CASES.items():
        code_of = {"not a PDF: HTML": "not_a_pdf", "empty": "empty"}.get(reason, reason)
        assert dropped[path]["reason"] == code_of, dropped[path]
    assert {dropped[p]["reason"] for p in dropped if "technical" in p or "range" in p} <= {"decoy", "not_followed"}
    assert all("\n" not in r.get("message", "") for r in records)
    manifest = [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]
    assert manifest == records
    assert not list(out.glob(".partial-*"))
    # a rerun fetches nothing it already has and decides the same
    site.clear_log()
    code, again, _ = _crawl(site, out, capsys)
    assert code == 0
    assert [r for r in again if r["status"] == "kept"] == kept
    fetched_docs = [p for p in site.paths() if p.endswith(".pdf") and p[len("/docs/"):] in {k.rsplit("/", 1)[-1] for k in kept_paths}]
    assert fetched_docs == []
