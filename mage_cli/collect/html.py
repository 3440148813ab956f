"""HTML pages and HTML manuals: the title, the visible text, the links (with the words around them) and a
manual split into pages. Parsed with BeautifulSoup's stdlib `html.parser` backend, which never raises on
broken markup (a crawler meets plenty)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterator
from urllib.parse import urldefrag, urljoin, urlsplit

from bs4 import BeautifulSoup, Comment, Doctype, NavigableString, Tag
from bs4.element import CData, Declaration, ProcessingInstruction

# Elements whose content is never visible text (nav: menus repeat on every page and say nothing about the
# product; head: the title is returned by title(), not as page text).
DROPPED = frozenset({"script", "style", "nav", "noscript", "template", "head", "title", "svg", "iframe", "object"})

# Elements that start a new line of text.
BLOCKS = frozenset({
    "address", "article", "aside", "blockquote", "body", "caption", "dd", "details", "dialog", "div", "dl",
    "dt", "fieldset", "figcaption", "figure", "footer", "form", "h1", "h2", "h3", "h4", "h5", "h6", "header",
    "hgroup", "hr", "html", "li", "main", "ol", "p", "pre", "section", "summary", "table", "tbody", "td",
    "tfoot", "th", "thead", "tr", "ul", "option", "legend",
})

HEADINGS = ("h1", "h2", "h3", "h4", "h5", "h6")

# The text that describes a link: its nearest enclosing element of these kinds.
CONTEXT_BLOCKS = frozenset({"p", "li", "dd", "dt", "td", "th", "figcaption", "caption", "blockquote"})
CONTEXT_CHARS = 200

_SKIPPED_STRINGS = (Comment, Doctype, Declaration, ProcessingInstruction, CData)
_BREAK_VALUE = re.compile(r"^(always|page|left|right|recto|verso)\b", re.IGNORECASE)
_BREAK_DECL = re.compile(r"(?:page-break|break)-(before|after)\s*:\s*([a-z-]+)", re.IGNORECASE)
_CSS_RULE = re.compile(r"([^{}]+)\{([^{}]*)\}")
_SIMPLE_SELECTOR = re.compile(r"^([a-z][a-z0-9]*)?(?:\.([a-z0-9_-]+))?$", re.IGNORECASE)


@dataclass(frozen=True)
class Link:
    """A link on a page: an absolute http(s) URL without fragment, its text, and the words around it."""

    url: str
    text: str
    context: str


def fold(text: str) -> str:
    """Whitespace runs folded to single spaces, ends stripped."""
    return " ".join(text.split())


def _soup(html: str) -> BeautifulSoup:
    return BeautifulSoup(html, "html.parser")


def title(html: str) -> str:
    """The page's <title> (whitespace folded), else its first <h1>, else ""."""
    soup = _soup(html)
    node = soup.find("title")
    text = fold(node.get_text(" ")) if node else ""
    if not text:
        heading = soup.find("h1")
        text = fold(heading.get_text(" ")) if heading else ""
    return text


def _dropped_below(piece: NavigableString, node: Tag) -> bool:
    """Whether `piece` sits in a dropped element inside `node` (a link inside <nav> keeps its own text)."""
    for parent in piece.parents:
        if parent is node:
            return False
        if parent.name in DROPPED:
            return True
    return False


def _visible_text(node: Tag) -> str:
    """The visible text under `node` on one line (dropped elements left out)."""
    parts: list[str] = []
    for piece in node.descendants:
        if isinstance(piece, NavigableString) and not isinstance(piece, _SKIPPED_STRINGS):
            if not _dropped_below(piece, node):
                parts.append(str(piece))
    return fold(" ".join(parts))


# A token stream shared by page_text and manual_sections: a piece of text, a line end, or a page break.
_LINE, _PAGE = object(), object()


def _breaks_from_css(soup: BeautifulSoup) -> dict[tuple[str | None, str | None], set[str]]:
    """Page-break rules declared in <style> blocks, for simple selectors (tag, .class, tag.class).

    Manuals exported from word processors put `page-break-before: always` in a class rule rather than on
    every element, so inline styles alone would miss most breaks."""
    rules: dict[tuple[str | None, str | None], set[str]] = {}
    for style in soup.find_all("style"):
        css = re.sub(r"/\*.*?\*/", "", style.get_text(), flags=re.DOTALL)
        for selectors, body in _CSS_RULE.findall(css):
            sides = {side.lower() for side, value in _BREAK_DECL.findall(body) if _BREAK_VALUE.match(value)}
            if not sides:
                continue
            for selector in selectors.split(","):
                match = _SIMPLE_SELECTOR.match(selector.strip())
                if match and (match.group(1) or match.group(2)):
                    tag = match.group(1).lower() if match.group(1) else None
                    rules.setdefault((tag, match.group(2)), set()).update(sides)
    return rules


def _break_sides(node: Tag, rules: dict[tuple[str | None, str | None], set[str]]) -> set[str]:
    """"before"/"after" when `node` forces a page break there (inline style or a <style> rule)."""
    sides = {side.lower() for side, value in _BREAK_DECL.findall(str(node.get("style") or ""))
             if _BREAK_VALUE.match(value)}
    if rules:
        classes = node.get("class") or []
        for cls in [None, *classes]:
            for tag in (None, node.name):
                if tag is None and cls is None:
                    continue
                sides |= rules.get((tag, cls), set())
    return sides


def _tokens(node: Tag, rules: dict[tuple[str | None, str | None], set[str]] | None,
            split_headings: bool) -> Iterator[object]:
    """Text pieces, _LINE at block boundaries and, when asked, _PAGE at page breaks (CSS `rules`) or
    before h1/h2 (`split_headings`)."""
    for child in node.children:
        if isinstance(child, NavigableString):
            if not isinstance(child, _SKIPPED_STRINGS):
                yield str(child)
            continue
        if not isinstance(child, Tag) or child.name in DROPPED:
            continue
        if child.name == "br":
            yield _LINE
            continue
        sides = _break_sides(child, rules) if rules is not None else set()
        if "before" in sides or (split_headings and child.name in ("h1", "h2")):
            yield _PAGE
        block = child.name in BLOCKS
        if block:
            yield _LINE
        yield from _tokens(child, rules, split_headings)
        if block:
            yield _LINE
        if "after" in sides:
            yield _PAGE


def _pages(tokens: Iterator[object]) -> list[list[str]]:
    """Tokens grouped into pages of folded, non-empty lines."""
    pages: list[list[str]] = [[]]
    line: list[str] = []

    def end_line() -> None:
        text = fold("".join(line))
        if text:
            pages[-1].append(text)
        line.clear()

    for token in tokens:
        if token is _LINE:
            end_line()
        elif token is _PAGE:
            end_line()
            if pages[-1]:
                pages.append([])
        else:
            line.append(str(token))
    end_line()
    return [page for page in pages if page]


def _root(soup: BeautifulSoup) -> Tag:
    body = soup.find("body")
    return body if isinstance(body, Tag) else soup


def page_text(html: str) -> str:
    """The visible text of a page: one line per block element, whitespace folded, script, style, nav and
    noscript left out."""
    pages = _pages(_tokens(_root(_soup(html)), None, False))
    return "\n".join(line for page in pages for line in page)


def _context(anchor: Tag) -> str:
    """The nearest heading before `anchor` and the text of the block that holds it, up to CONTEXT_CHARS."""
    parts: list[str] = []
    heading = anchor.find_previous(HEADINGS)
    if isinstance(heading, Tag):
        parts.append(_visible_text(heading))
    block = anchor.find_parent(CONTEXT_BLOCKS)
    if isinstance(block, Tag):
        text = _visible_text(block)
        if text and text not in parts:
            parts.append(text)
    text = " - ".join(p for p in parts if p)
    return text if len(text) <= CONTEXT_CHARS else text[: CONTEXT_CHARS - 3].rstrip() + "..."


def _anchor_text(anchor: Tag) -> str:
    text = _visible_text(anchor)
    if not text:  # an image link: its alt text, else the link's title
        image = anchor.find("img")
        text = fold(str(image.get("alt") or "")) if isinstance(image, Tag) else ""
        text = text or fold(str(anchor.get("title") or ""))
    return text


def links(html: str, base_url: str) -> list[Link]:
    """The page's links as absolute http(s) URLs without fragments, deduplicated in document order (a link
    seen again with text fills in a first one that had none)."""
    soup = _soup(html)
    base = base_url
    base_tag = soup.find("base", href=True)
    if isinstance(base_tag, Tag):
        base = urljoin(base_url, str(base_tag["href"]).strip())
    found: dict[str, Link] = {}
    for anchor in soup.find_all(["a", "area"], href=True):
        href = str(anchor["href"]).strip()
        if not href or any(anchor_parent.name in ("script", "template") for anchor_parent in anchor.parents):
            continue
        try:
            url = urldefrag(urljoin(base, href)).url
            parts = urlsplit(url)
        except ValueError:  # an unparseable href (bad IPv6 literal, ...) is just not a link
            continue
        if parts.scheme not in ("http", "https") or not parts.hostname:
            continue
        text = _anchor_text(anchor)
        if url not in found:
            found[url] = Link(url=url, text=text, context=_context(anchor))
        elif not found[url].text and text:
            found[url] = Link(url=url, text=text, context=found[url].context or _context(anchor))
    return list(found.values())


def manual_sections(html: str) -> list[str]:
    """An HTML manual split into text pages: at elements with a CSS page break before/after (inline style
    or a simple <style> rule), else at h1/h2 sections, else one page. Empty pages are left out."""
    soup = _soup(html)
    rules = _breaks_from_css(soup)
    root = _root(soup)
    pages = _pages(_tokens(root, rules, False))
    if len(pages) <= 1:
        pages = _pages(_tokens(root, None, True))
    return ["\n".join(page) for page in pages]
