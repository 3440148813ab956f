"""The crawl's "inspect candidate PDF" step: a downloaded document read (text only, first pages, in the
sandbox) into a Candidate the policy judges; and the manifest reason code of a crawl event."""

from __future__ import annotations

import re

from mage_cli.collect.fetch import Fetched
from mage_cli.collect.model import Limits
from mage_cli.collect.policy import Candidate
from mage_cli.errors import CollectError

HEAD_PAGES = 3  # pages whose text the policy reads


def inspect_document(fetched: Fetched, *, limits: Limits) -> Candidate | CollectError:
    """A Candidate with the first pages' text and the page count, or the CollectError that makes the
    document unreadable (encrypted, truncated, a bomb: bounded by `limits` in a child process)."""
    from mage_cli.collect.extract import pdf_head
    from mage_cli.collect.sandbox import run_limited

    try:
        texts, count = run_limited(pdf_head, fetched.data, fetched.url, limits, HEAD_PAGES,
                                   seconds=min(30.0, limits.max_seconds), memory_bytes=limits.max_memory_bytes,
                                   where=fetched.url)
    except CollectError as err:
        return err
    title = next((line.strip() for line in (texts[0] if texts else "").splitlines() if line.strip()), fetched.filename)
    return Candidate(url=fetched.url, filename=fetched.filename, title=title, text="\n\f\n".join(texts), page_count=count)


# a crawl's drop reasons in words -> manifest codes (errors and inspections already carry codes)
_REASON_PREFIXES = (("not a pdf", "not_a_pdf"), ("not followed", "not_followed"), ("duplicate of", "duplicate"),
                    ("another product", "another_product"), ("decoy", "decoy"), ("empty", "empty"))


def reason_code(kind: str, reason: str) -> str:
    """The manifest reason code of a crawl event: its own code when it has one, else from its words."""
    if re.fullmatch(r"[a-z0-9_]+", reason):
        return reason
    lowered = reason.lower()
    for prefix, code in _REASON_PREFIXES:
        if lowered.startswith(prefix):
            return code
    return "error" if kind == "error" else "policy"
