"""Page wording: the blocks of every page of a HAG's manual, phrased with seeded variation.

Each page type has its writer in `writers/` (cover, safety, installation, overview, operating,
programs, cleaning, troubleshooting, specifications); this module gives each group of pages of one
type to its writer and adds titles and footers. `page_texts` gives the plain text that the page
files contain.
"""

from __future__ import annotations

from typing import Any, Callable

from mage_cli.library.manual.blocks import Block, Page, page_to_text
from mage_cli.library.manual.writers import (cleaning, cover, installation, operating, overview, programs, safety,
                                             specifications, troubleshooting)
from mage_cli.library.manual.writers.context import ManualContext

PageWriter = Callable[[ManualContext, list[dict[str, Any]]], list[list[Block]]]

WRITERS: dict[str, PageWriter] = {
    "cover": cover.write, "safety": safety.write, "installation": installation.write,
    "product_overview": overview.write, "operating_instructions": operating.write,
    "programs_settings": programs.write, "cleaning_maintenance": cleaning.write,
    "troubleshooting": troubleshooting.write, "specifications": specifications.write,
}


def _empty(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """An unknown page type gets an empty body (its title and footer are still written)."""
    return [[] for _ in pages]


def build_pages(hag: dict[str, Any]) -> list[Page]:
    """The page model of a HAG's manual (title, blocks and footer of every page)."""
    ctx = ManualContext(hag)
    groups: dict[str, list[dict[str, Any]]] = {}
    for page in ctx.pages:
        groups.setdefault(page["type"], []).append(page)
    content: dict[int, list[Block]] = {}
    # One call per page type, in order of first appearance, with all pages of that type: writers that
    # spread text over several pages need to see them together.
    for kind, pages in groups.items():
        for page, blocks in zip(pages, WRITERS.get(kind, _empty)(ctx, pages)):
            content[page["number"]] = blocks
    out = []
    for page in ctx.pages:
        title = str(page.get("title") or page["type"].replace("_", " ").capitalize())
        out.append(Page(page["number"], page["type"], title, tuple(content.get(page["number"], [])),
                        ctx.footer(page["number"])))
    return out


def page_texts(hag: dict[str, Any]) -> list[str]:
    """The plain text of each page of the manual, in page order (pure: same HAG, same text)."""
    return [page_to_text(page) for page in build_pages(hag)]
