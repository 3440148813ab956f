"""collect.fetch against a real loopback server: allowlist, redirects, robots, rate limit, caps, retries,
safe file names and the content store."""

from __future__ import annotations

import hashlib
import json
import socket
from pathlib import Path

import pytest

from mage_cli.collect.fetch import (ContentStore, FetchConfig, Fetched, Fetcher, content_disposition_filename,
                                    safe_filename)
from mage_cli.errors import CollectError

from .site import BAD_CASES, FixtureSite, default_site, product, user_manual

SHA = hashlib.sha256(b"x").hexdigest()


class FakeClock:
    """A clock that only moves when slept on; records the sleeps."""

    def __init__(self) -> None:
        self.now = 100.0
        self.sleeps: list[float] = []

    def clock(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.sleeps.append(seconds)
        self.now += seconds


def config(site: FixtureSite, **overrides: object) -> FetchConfig:
    options = dict(allow=(site.host,), max_bytes=256 * 1024, timeout=0.5, retries=1, backoff=0.01,
                   host_interval=0.0, max_redirects=5)
    options.update(overrides)
    return FetchConfig(**options)  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def site():
    with default_site() as running:
        yield running


def failure(fetcher: Fetcher, url: str) -> CollectError:
    with pytest.raises(CollectError) as info:
        fetcher.get(url)
    err = info.value
    assert "\n" not in err.one_line() and err.fix and url in err.message
    return err


# ---------------------------------------------------------------------------------------------------------------------
# safe_filename


@pytest.mark.parametrize("name, url, content_type, expected", [
    ('attachment; filename="../../etc/passwd.pdf"', "http://e.com/d", "application/pdf", "passwd.pdf"),
    ('attachment; filename="/abs/evil.pdf"', "http://e.com/d", "application/pdf", "evil.pdf"),
    ('attachment; filename="C:\\Windows\\evil.pdf"', "http://e.com/d", "application/pdf", "evil.pdf"),
    ("attachment; filename=C:evil.pdf", "http://e.com/d", None, "evil.pdf"),
    ('attachment; filename=".hidden.pdf"', "http://e.com/d", "application/pdf", "hidden.pdf"),
    ('attachment; filename="a\x00b\x1f\u202ec.pdf"', "http://e.com/d", "application/pdf", "a_b__c.pdf"),
    ("attachment; filename=\"plain.pdf\"; filename*=UTF-8''%E2%82%AC%20rates.pdf", "http://e.com/d",
     "application/pdf", "€ rates.pdf"),
    ("attachment; filename*=iso-8859-1''caf%E9.pdf", "http://e.com/d", None, "café.pdf"),
    ('inline; filename="semi;colon.pdf"', "http://e.com/d", "application/pdf", "semi;colon.pdf"),
    ("attachment", "http://e.com/docs/KX%202150%20manual.pdf", "application/pdf", "KX 2150 manual.pdf"),
    (None, "http://e.com/docs/manual", "application/pdf", "manual.pdf"),
    (None, "http://e.com/download.php?id=3", "application/pdf; charset=binary", "download.pdf"),
    (None, "http://e.com/docs/manual.v2", "application/pdf", "manual.v2.pdf"),
    (None, "http://e.com/docs/", "application/pdf", f"{SHA[:12]}.pdf"),
    (None, "http://e.com/docs/..", "text/html", f"{SHA[:12]}.html"),
    ('attachment; filename="..."', "http://e.com/", None, f"{SHA[:12]}.bin"),
    (None, "http://e.com/page", "text/html; charset=utf-8", "page.html"),
    (None, "http://e.com/scan.jpeg", "image/jpeg", "scan.jpeg"),
    (None, "http://e.com/file.tar.gz", "application/octet-stream", "file.tar.gz"),
    ("CON.pdf", "http://e.com/", "application/pdf", "_CON.pdf"),
    ("bare name.pdf", "http://e.com/x", None, "bare name.pdf"),
])
def test_safe_filename(name, url, content_type, expected):
    assert safe_filename(name, url, content_type, SHA) == expected


def test_safe_filename_limits_length_and_keeps_the_extension():
    name = safe_filename("attachment; filename=" + "a" * 500 + ".pdf", "http://e.com/", None, SHA)
    assert len(name) <= 120 and name.endswith(".pdf") and name.startswith("aaa")


def test_content_disposition_filename_star_wins():
    assert content_disposition_filename("attachment; filename*=UTF-8''x%20y.pdf; filename=z.pdf") == "x y.pdf"
    assert content_disposition_filename('attachment; filename="q\\"uote.pdf"') == 'q"uote.pdf'
    assert content_disposition_filename("attachment") is None and content_disposition_filename(None) is None


# ---------------------------------------------------------------------------------------------------------------------
# Fetching


def test_get_a_pdf(site):
    fetcher = Fetcher(config(site))
    model = product()["model"]
    got = fetcher.get(site.url(f"/docs/{model}-user-manual.pdf#page=2"))
    assert isinstance(got, Fetched)
    assert got.url == got.final_url == site.url(f"/docs/{model}-user-manual.pdf")
    assert got.status == 200 and got.content_type == "application/pdf"
    assert got.data == user_manual() and got.sha256 == hashlib.sha256(got.data).hexdigest()
    assert got.filename == f"{model}-user-manual.pdf"
    assert site.requests[-1].headers["User-Agent"].startswith("mage-collect/")


def test_hostile_content_disposition_names_are_made_safe(site):
    fetcher = Fetcher(config(site))
    assert fetcher.get(site.url("/download?id=7")).filename == "passwd.pdf"
    assert fetcher.get(site.url("/download?id=8")).filename == "evil.pdf"


@pytest.mark.parametrize("path", sorted(p for p, r in BAD_CASES.items() if not r.startswith(("not a", "empty"))))
def test_each_bad_case_has_its_reason_and_a_one_line_message(site, path):
    fetcher = Fetcher(config(site))
    err = failure(fetcher, site.url(path))
    assert err.reason == BAD_CASES[path]


def test_allowlist_checks_every_hop_and_matches_subdomains_and_ports(site):
    fetcher = Fetcher(config(site))
    site.clear_log()
    err = failure(fetcher, site.url("/go/mirror"))
    assert "localhost" in err.message and "redirected from" in err.message
    assert site.paths() == ["/robots.txt", "/go/mirror"]  # the off-list host was never contacted
    assert failure(fetcher, "http://example.org/x").reason == "off_allowlist"
    assert failure(fetcher, f"http://{site.host}@example.org/").reason == "off_allowlist"  # userinfo trick
    assert failure(fetcher, "ftp://127.0.0.1/x").reason == "bad_url"
    rules = Fetcher(FetchConfig(allow=("example.com", "127.0.0.1:8080")))
    assert rules.allowed("https://example.com/a") and rules.allowed("http://docs.EXAMPLE.com:81/a")
    assert not rules.allowed("http://notexample.com/") and not rules.allowed("http://example.com.evil.net/")
    assert rules.allowed("http://127.0.0.1:8080/") and not rules.allowed("http://127.0.0.1:8081/")
    with pytest.raises(CollectError) as info:
        Fetcher(FetchConfig(allow=("example.com:99999",)))
    assert info.value.reason == "bad_config"


def test_redirects_are_followed_within_the_allowlist(site):
    model = product()["model"]
    site.redirect("/go/manual", "/go/manual-2#frag")
    site.redirect("/go/manual-2", site.url(f"/docs/{model}-user-manual.pdf"), status=301)
    got = Fetcher(config(site)).get(site.url("/go/manual"))
    assert got.final_url == site.url("/go/manual-2")[:-len("/go/manual-2")] + f"/docs/{model}-user-manual.pdf"
    assert got.data == user_manual()
    assert failure(Fetcher(config(site, max_redirects=1)), site.url("/go/manual")).reason == "too_many_redirects"


def test_robots_txt_is_fetched_once_and_respected(site):
    fetcher = Fetcher(config(site))
    site.clear_log()
    assert failure(fetcher, site.url("/private/service-manual.pdf")).reason == "robots_disallowed"
    fetcher.get(site.url("/"))
    fetcher.get(site.url("/support/" + product()["model"].lower()))
    assert site.paths().count("/robots.txt") == 1
    assert not any(p.startswith("/private/") for p in site.paths())
    # a redirect into a disallowed folder is refused at that hop
    site.redirect("/go/private", "/private/service-manual.pdf")
    assert failure(fetcher, site.url("/go/private")).reason == "robots_disallowed"
    assert not any(p.startswith("/private/") for p in site.paths())
    # respect_robots=False is the operator's explicit choice
    assert Fetcher(config(site, respect_robots=False)).get(site.url("/private/service-manual.pdf")).status == 200


def test_robots_404_allows_all_and_5xx_disallows_all():
    with FixtureSite() as site:
        site.add("/a", 200, {"Content-Type": "text/plain"}, "a")
        assert Fetcher(config(site)).get(site.url("/a")).data == b"a"  # no robots.txt: 404
        site.add("/robots.txt", 503, {}, "busy")
        err = failure(Fetcher(config(site)), site.url("/a"))
        assert err.reason == "robots_disallowed" and "http_503" in err.message
    unreachable = Fetcher(FetchConfig(allow=("127.0.0.1",), timeout=0.5, retries=0))
    probe = socket.socket()
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()  # bound and closed: nothing listens there
    err = failure(unreachable, f"http://127.0.0.1:{port}/x")
    assert err.reason == "robots_disallowed" and "connection_error" in err.message
    assert failure(Fetcher(FetchConfig(allow=("127.0.0.1",), timeout=0.5, retries=0, respect_robots=False)),
                   f"http://127.0.0.1:{port}/x").reason == "connection_error"


def test_rate_limit_per_host_with_a_fake_clock(site):
    fake = FakeClock()
    fetcher = Fetcher(config(site, host_interval=2.0), clock=fake.clock, sleep=fake.sleep)
    starts: list[float] = []
    original = fetcher._once

    def timed(*args, **kwargs):
        starts.append(fake.now)
        return original(*args, **kwargs)

    fetcher._once = timed  # observe when each request goes out; the fetcher itself is not replaced
    fetcher.get(site.url("/"))  # robots.txt then the page
    fetcher.get(site.url("/support/" + product()["model"].lower()))
    assert fetcher.network_requests == 3
    assert starts == [100.0, 102.0, 104.0]
    assert fake.sleeps == [2.0, 2.0]


def test_retries_back_off_exponentially_and_honour_retry_after():
    fake = FakeClock()
    with FixtureSite() as site:
        site.add("/robots.txt", 404)
        site.add("/busy", 429, {"Retry-After": "3"}, "slow down")
        site.add("/down", 500, {}, "oops")
        site.add("/gone-away", 429, {"Retry-After": "3600"}, "come back tomorrow")
        fetcher = Fetcher(config(site, retries=3, backoff=0.5), clock=fake.clock, sleep=fake.sleep)
        err = failure(fetcher, site.url("/down"))
        assert err.reason == "http_500" and "4 attempt(s)" in err.message
        assert fake.sleeps == [0.5, 1.0, 2.0]
        fake.sleeps.clear()
        assert failure(fetcher, site.url("/busy")).reason == "http_429"
        assert fake.sleeps == [3.0, 3.0, 3.0]
        fake.sleeps.clear()
        site.clear_log()
        assert failure(fetcher, site.url("/gone-away")).reason == "http_429"
        assert fake.sleeps == [] and site.paths() == ["/gone-away"]  # over the cap: no point waiting


def test_a_retry_can_succeed():
    with FixtureSite() as site:
        site.add("/robots.txt", 404)
        site.add("/flaky", 503, {}, "")
        calls = {"n": 0}
        fake = FakeClock()

        def sleep(seconds: float) -> None:  # the server recovers while the fetcher waits
            fake.sleep(seconds)
            calls["n"] += 1
            site.add("/flaky", 200, {"Content-Type": "text/plain"}, "back")

        fetcher = Fetcher(config(site, retries=2), clock=fake.clock, sleep=sleep)
        assert fetcher.get(site.url("/flaky")).data == b"back" and calls["n"] == 1


def test_timeout_is_quick_with_a_small_timeout(site):
    # The server answers after 2 s: a fetch that waited it out would succeed, so 'timeout' shows the 0.3 s limit held.
    err = failure(Fetcher(config(site, retries=0, timeout=0.3)), site.url("/docs/installation.pdf"))
    assert err.reason == "timeout"


def test_size_cap_with_and_without_content_length(site):
    fetcher = Fetcher(config(site))
    assert "over the" in failure(fetcher, site.url("/docs/full-manual.pdf")).message  # Content-Length pre-check
    assert "sent more than" in failure(fetcher, site.url("/docs/streamed-manual.pdf")).message
    assert len(Fetcher(config(site, max_bytes=400 * 1024)).get(site.url("/docs/streamed-manual.pdf")).data) > 256 * 1024


def test_zero_byte_file_is_fetched_as_empty(site):
    got = Fetcher(config(site)).get(site.url("/docs/addendum.pdf"))
    assert got.data == b"" and got.filename == "addendum.pdf"


# ---------------------------------------------------------------------------------------------------------------------
# The content store


def test_store_answers_a_second_fetch_without_network(site, tmp_path: Path):
    store = ContentStore(tmp_path / "store")
    model = product()["model"]
    url = site.url(f"/docs/{model}-user-manual.pdf")
    first = Fetcher(config(site), store=store)
    got = first.get(url)
    assert store.has(got.sha256) and not store.has("0" * 64) and not store.has("../x")
    again = Fetcher(config(site), store=ContentStore(tmp_path / "store"))
    site.clear_log()
    assert again.get(url) == got
    assert again.network_requests == 0 and site.paths() == []
    blobs = [p for p in (tmp_path / "store" / "blobs").rglob("*") if p.is_file()]
    assert [p.name for p in blobs] == [got.sha256]  # no temp files left behind
    record = json.loads((tmp_path / "store" / "index.jsonl").read_text().splitlines()[0])
    assert record == {"url": url, "sha256": got.sha256, "final_url": url, "content_type": "application/pdf",
                      "filename": f"{model}-user-manual.pdf", "status": 200}


def test_a_torn_index_line_is_ignored_and_not_glued_to_the_next(site, tmp_path: Path):
    folder = tmp_path / "store"
    store = ContentStore(folder)
    fetcher = Fetcher(config(site), store=store)
    fetcher.get(site.url("/"))
    with (folder / "index.jsonl").open("ab") as out:
        out.write(b'{"url": "http://127.0.0.1/half", "sha2')  # kill -9 mid-line
    reopened = ContentStore(folder)
    assert reopened.ignored_lines == 1 and reopened.urls() == [site.url("/")]
    Fetcher(config(site), store=reopened).get(site.url("/support/" + product()["model"].lower()))
    final = ContentStore(folder)
    assert final.ignored_lines == 1 and len(final.urls()) == 2


def test_a_missing_or_corrupt_blob_is_fetched_again(site, tmp_path: Path):
    store = ContentStore(tmp_path)
    got = Fetcher(config(site), store=store).get(site.url("/"))
    store.blob_path(got.sha256).write_bytes(b"tampered")
    again = Fetcher(config(site), store=ContentStore(tmp_path))
    assert again.get(site.url("/")).data == got.data and again.network_requests == 2  # robots + page
    assert store.read(got.sha256) == got.data


def test_the_store_refuses_urls_now_off_the_allowlist(site, tmp_path: Path):
    store = ContentStore(tmp_path)
    Fetcher(config(site), store=store).get(site.url("/"))
    narrowed = Fetcher(FetchConfig(allow=("example.com",)), store=store)
    assert failure(narrowed, site.url("/")).reason == "off_allowlist"
