"""Crawl policies: which links to follow (a score, best first) and which downloaded candidates to keep.

Two built-ins sit behind the `POLICIES` registry (third-party ones come from the entry-point group
`mage.collect_policies`): `keyword` (the default), a deterministic scorer of words, and `openai`, which asks
an OpenAI-compatible chat model the same two questions and falls back to `keyword` when the answer cannot
be read.

What is kept: an instruction manual for the target product (four or more pages that read like one), and
a quick-start guide for it (a short document titled as one, with instructions, naming the target model):
both describe how the appliance is operated, which is what a HAG draft is built from. Dropped: brochures,
spec sheets, energy labels, warranty cards, other products' manuals, and short documents that do not
read like instructions.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from typing import Any, Callable, Protocol, runtime_checkable
from urllib.parse import unquote, urlsplit

from mage_cli.collect.html import Link, fold
from mage_cli.errors import MageError
from mage_cli.llm import ChatClient, one_line
from mage_cli.registry import Registry

# A model number: 1-4 capital letters, an optional dash, 2-5 digits, up to 3 capital letters
# ("WE-763E", "KX2150", "HB-43S"); lookarounds keep it from matching inside longer tokens.
MODEL_PATTERN = re.compile(r"(?<![A-Za-z0-9-])[A-Z]{1,4}-?\d{2,5}[A-Z]{0,3}(?![A-Za-z0-9])")
# Tokens shaped like a model number that are standards, paper sizes or units, never a product.
NOT_MODELS = frozenset({"iso9001", "iso14001", "en60335", "iec60335", "din5", "a4", "r600", "r290", "co2"})


def normalise_model(text: str) -> str:
    """A model number compared loosely: lowercase letters and digits only ("KX-2150" -> "kx2150")."""
    return re.sub(r"[^a-z0-9]", "", text.lower())


def model_tokens(text: str) -> list[str]:
    """Model-number-looking tokens in `text`, in order of first appearance, without repeats."""
    found: dict[str, str] = {}
    for match in MODEL_PATTERN.finditer(text):
        token = match.group(0)
        key = normalise_model(token)
        if key not in NOT_MODELS and key not in found:
            found[key] = token
    return list(found.values())


def names_model(text: str, model: str) -> bool:
    """Whether `text` names `model`, dashes and spaces ignored (whole tokens only: "KX-21" is not in "KX-2150")."""
    wanted = normalise_model(model)
    if not wanted:
        return False
    tokens = re.findall(r"[a-z0-9]+", text.lower())
    for start in range(len(tokens)):
        joined = ""
        for token in tokens[start:]:
            joined += token
            if len(joined) >= len(wanted):
                break
        if joined == wanted:
            return True
    return False


@dataclass
class Candidate:
    """A downloaded document to judge: where it came from, its first pages' text and page count (0 when
    unknown), the model looked for and the text of the link that led to it."""

    url: str
    filename: str
    title: str
    text: str
    page_count: int
    target: str | None = None
    link_text: str = ""


@dataclass(frozen=True)
class Decision:
    """Keep or drop, why (one line, for the manifest) and how sure (0..1)."""

    keep: bool
    reason: str
    score: float


@runtime_checkable
class Policy(Protocol):
    """What every crawl policy offers."""

    def score_link(self, link: Link, page_title: str, target: str | None) -> float:
        """How promising `link` (on a page titled `page_title`) is for finding `target`'s manual; <= 0: don't follow."""
        ...

    def judge(self, candidate: Candidate) -> Decision:
        """Whether `candidate` is a manual to keep, and why."""
        ...


POLICIES: Registry[Callable[..., Policy]] = Registry("collect_policies", "policy")
DEFAULT_POLICY = "keyword"


# ---------------------------------------------------------------------------------------------------------------------
# Keywords


def _phrase(words: str) -> re.Pattern[str]:
    """A phrase matched as whole words, any run of spaces/dashes/underscores between them, optional plural s."""
    parts = [re.escape(w) for w in words.split()]
    return re.compile(r"(?<![a-z0-9])" + r"[\s_-]*".join(parts) + r"s?(?![a-z0-9])")


# Link words and their weights. Each phrase counts once per link however often it appears.
LINK_WORDS: tuple[tuple[str, float], ...] = (
    # what leads to a manual ("s?" in the patterns covers plurals)
    ("manual", 3.0), ("user guide", 3.0), ("users guide", 3.0), ("user's guide", 3.0), ("instruction", 2.5),
    ("owner's", 2.0), ("owners", 2.0), ("operating", 1.5), ("quick start", 2.0), ("guide", 1.0),
    ("support", 1.5), ("download", 1.0), ("document", 1.5), ("documentation", 1.5), ("pdf", 1.0),
    ("help", 0.5), ("service", 0.5),
    # documents that are not manuals: strongly down, so that the target's model in their URL cannot lift them
    ("brochure", -8.0), ("leaflet", -8.0), ("catalogue", -8.0), ("catalog", -8.0), ("spec sheet", -8.0),
    ("specification sheet", -8.0), ("datasheet", -8.0), ("data sheet", -8.0), ("energy label", -8.0),
    ("product fiche", -8.0), ("warranty card", -6.0), ("warranty registration", -6.0),
    # the rest of a maker's site
    ("press", -6.0), ("news", -3.0), ("careers", -6.0), ("jobs", -6.0), ("log in", -8.0), ("sign in", -8.0),
    ("account", -6.0), ("cart", -8.0), ("basket", -8.0), ("checkout", -8.0), ("privacy", -4.0),
    ("cookies", -4.0), ("terms", -4.0), ("newsletter", -4.0), ("shop", -3.0), ("buy", -3.0),
)
_LINK_PATTERNS = tuple((_phrase(w), w, weight) for w, weight in LINK_WORDS)
# Links to another language's version of the site: by their text (the language's own name) or by a
# language folder or parameter in the URL.
LANGUAGE_NAMES = frozenset({
    "deutsch", "français", "francais", "español", "espanol", "italiano", "nederlands", "polski", "português",
    "portugues", "svenska", "dansk", "norsk", "suomi", "čeština", "magyar", "türkçe", "русский", "中文",
    "日本語", "한국어", "ελληνικά",
})
_LANGUAGE_URL = re.compile(r"(?:^|/)(?:de|fr|es|it|nl|pl|pt|sv|da|no|fi|cs|hu|tr|ru|zh|ja|ko|el)(?:[-_][a-z]{2})?(?:/|$)"
                           r"|[?&](?:lang|language|locale|hl)=(?!en)", re.IGNORECASE)
CONTEXT_WEIGHT = 0.25  # words around a link say less about it than its own text and URL
TARGET_WEIGHT = 3.0
OTHER_MODEL_WEIGHT = -2.0

# Candidate words: what an instruction manual talks about, and what decoys call themselves.
MANUAL_WORDS = ("instructions", "safety", "cleaning", "troubleshooting", "fault finding", "maintenance",
                "installation", "warning", "caution", "operating", "care", "programme", "program",
                "user manual", "owner's manual", "operating instructions", "table of contents")
_MANUAL_PATTERNS = tuple((_phrase(w), w) for w in MANUAL_WORDS)
DECOYS = (("spec sheet", "spec sheet"), ("specification sheet", "spec sheet"),
          ("product specification", "spec sheet"), ("datasheet", "spec sheet"), ("data sheet", "spec sheet"),
          ("brochure", "brochure"), ("leaflet", "leaflet"), ("catalogue", "catalogue"), ("catalog", "catalogue"),
          ("energy label", "energy label"), ("product fiche", "energy label"), ("warranty card", "warranty card"),
          ("warranty registration", "warranty card"), ("price list", "price list"))
_DECOY_PATTERNS = tuple((_phrase(w), kind) for w, kind in DECOYS)
_QUICK_START = _phrase("quick start"), _phrase("getting started"), _phrase("quick guide"), _phrase("quick reference")
MIN_MANUAL_PAGES = 4
HEAD_CHARS = 400  # how much of the first page counts as "what the document calls itself"


def _url_words(url: str) -> str:
    """A URL's path and query as words ("/docs/KX-2150_user-manual.pdf" -> "docs kx 2150 user manual pdf")."""
    parts = urlsplit(url)
    text = unquote(f"{parts.path} {parts.query}")
    return fold(re.sub(r"[/_.?=&+]+", " ", text))


def _weights(text: str) -> tuple[float, list[str]]:
    text = text.lower()
    score, hits = 0.0, []
    for pattern, word, weight in _LINK_PATTERNS:
        if pattern.search(text):
            score += weight
            hits.append(word)
    return score, hits


def _pages(count: int) -> str:
    return f"{count} page{'s' if count != 1 else ''}"


class KeywordPolicy:
    """Deterministic: link scores from weighted words of the link's text, URL and context; candidates
    judged by what their first pages say and how many pages they have."""

    name = "keyword"

    def explain_link(self, link: Link, page_title: str, target: str | None) -> tuple[float, list[str]]:
        """The link's score and the words that made it."""
        own = f"{link.text} {_url_words(link.url)}"
        score, hits = _weights(own)
        for pattern, word, weight in _LINK_PATTERNS:  # context words the link itself did not already score
            if word not in hits and pattern.search(link.context.lower()):
                score += CONTEXT_WEIGHT * weight
                hits.append(f"~{word}")
        if link.text.strip().lower() in LANGUAGE_NAMES or _LANGUAGE_URL.search(urlsplit(link.url).path + "?"
                                                                              + urlsplit(link.url).query):
            score -= 5.0
            hits.append("other language")
        if target:
            if names_model(own, target):
                score += TARGET_WEIGHT
                hits.append(target)
            elif names_model(link.context, target):
                score += CONTEXT_WEIGHT * TARGET_WEIGHT
                hits.append(f"~{target}")
            others = [m for m in model_tokens(link.text) if normalise_model(m) != normalise_model(target)]
            if others:
                score += OTHER_MODEL_WEIGHT
                hits.append(f"other model {others[0]}")
        return round(score, 3), hits

    def score_link(self, link: Link, page_title: str, target: str | None) -> float:
        """Sum of the weights of the link's words (manual, support, pdf, the target model up; brochure,
        login, cart, other languages down); <= 0: don't follow."""
        return self.explain_link(link, page_title, target)[0]

    def judge(self, candidate: Candidate) -> Decision:
        """Keep an instruction manual or quick-start guide for the target; drop decoys and other products."""
        text = candidate.text or ""
        lowered = text.lower()
        names = f"{candidate.title} {candidate.filename} {candidate.link_text} {_url_words(candidate.url)}".lower()
        head = f"{candidate.title} {candidate.filename} {text[:HEAD_CHARS]}".lower()
        pages = candidate.page_count
        manual_hits = [w for pattern, w in _MANUAL_PATTERNS if pattern.search(lowered)]
        quick = any(p.search(head) or p.search(names) for p in _QUICK_START)
        decoy = next((kind for pattern, kind in _DECOY_PATTERNS if pattern.search(head)), None)
        target = candidate.target
        if not text.strip():
            return self._judge_unread(candidate, names, decoy)
        if decoy and not (len(manual_hits) >= 4 and pages >= MIN_MANUAL_PAGES):
            detail = f"{_pages(pages)}, {'no instructions' if not manual_hits else 'few instructions'}"
            return Decision(False, f"decoy: {decoy} ({detail})", 0.9)
        if target and not names_model(text, target):
            others = [m for m in model_tokens(text) if normalise_model(m) != normalise_model(target)]
            if others:
                return Decision(False, f"another product: names {others[0]}, not {target}", 0.85)
            return Decision(False, f"unconfirmed: does not name {target} in its first pages", 0.6)
        named = f"; names {target}" if target else ""
        if pages >= MIN_MANUAL_PAGES and len(manual_hits) >= 3:
            return Decision(True, f"instruction manual ({_pages(pages)}: {', '.join(manual_hits[:4])}{named})",
                            min(1.0, 0.5 + 0.1 * len(manual_hits)))
        if quick and manual_hits:
            return Decision(True, f"quick-start guide ({_pages(pages)}: {', '.join(manual_hits[:4])}{named})", 0.7)
        if pages < MIN_MANUAL_PAGES:
            what = "no instructions" if not manual_hits else f"few instructions: {', '.join(manual_hits[:3])}"
            return Decision(False, f"decoy: short document ({_pages(pages)}, {what})", 0.7)
        return Decision(False, f"not a manual: {_pages(pages)} that do not read like instructions "
                               f"({len(manual_hits)} of the manual words)", 0.6)

    def _judge_unread(self, candidate: Candidate, names: str, decoy: str | None) -> Decision:
        """A candidate whose text was not read (the default inspection): judged by its names alone."""
        name_decoy = next((kind for pattern, kind in _DECOY_PATTERNS if pattern.search(names)), decoy)
        if name_decoy:
            return Decision(False, f"decoy: {name_decoy} (by its name; text not read)", 0.6)
        if candidate.page_count and candidate.page_count < MIN_MANUAL_PAGES \
                and not any(p.search(names) for p in _QUICK_START):
            return Decision(False, f"decoy: short document ({_pages(candidate.page_count)}; text not read)", 0.5)
        target = candidate.target
        others = [m for m in model_tokens(f"{candidate.link_text} {candidate.filename}")
                  if not target or normalise_model(m) != normalise_model(target)]
        if target and others and not names_model(names, target):
            return Decision(False, f"another product: names {others[0]}, not {target} (by its name)", 0.5)
        score, hits = _weights(names)
        manualish = [h for h in hits if h in ("manual", "user guide", "users guide", "user's guide", "instruction",
                                              "owner's", "owners", "operating", "quick start")]
        if manualish:
            return Decision(True, f"manual by its name ({', '.join(manualish)}; text not read)", 0.5)
        return Decision(False, "not a manual by its name (text not read)", 0.4)


POLICIES.register("keyword", KeywordPolicy)


# ---------------------------------------------------------------------------------------------------------------------
# A chat model


def _json_object(answer: str) -> dict[str, Any] | None:
    """The first JSON object in a model's answer (models wrap JSON in prose or code fences), or None."""
    start = answer.find("{")
    while start != -1:
        try:
            value, _ = json.JSONDecoder().raw_decode(answer[start:])
        except ValueError:
            start = answer.find("{", start + 1)
            continue
        return value if isinstance(value, dict) else None
    return None


class OpenAIPolicy:
    """The two policy questions asked of an OpenAI-compatible chat model (via the project's ChatClient),
    answered as JSON: `{"follow": score}` and `{"keep": bool, "reason": str}`. An answer that cannot be read,
    or an endpoint that fails, falls back to KeywordPolicy, and the reason says so."""

    name = "openai"
    SYSTEM = ("You help a crawler collect household appliance instruction manuals (PDF) from a maker's web "
              "site. Answer with one JSON object and nothing else.")

    def __init__(self, client: ChatClient, *, fallback: Policy | None = None, text_chars: int = 3000) -> None:
        self.client = client
        self.fallback = fallback or KeywordPolicy()
        self.text_chars = text_chars
        self.failure: str | None = None  # set once the endpoint failed: later questions skip it

    def _ask(self, prompt: str, where: str) -> tuple[dict[str, Any] | None, str]:
        """The model's JSON answer, or None with why not."""
        if self.failure:
            return None, f"endpoint failed earlier: {self.failure}"
        messages = [{"role": "system", "content": self.SYSTEM}, {"role": "user", "content": prompt}]
        try:
            answer = self.client.complete(messages, where, temperature=0)
        except MageError as err:
            self.failure = one_line(err.one_line(), 120)
            return None, f"endpoint failed: {self.failure}"
        value = _json_object(answer)
        if value is None:
            return None, f"answer not JSON: {one_line(answer, 60)!r}"
        return value, ""

    def score_link(self, link: Link, page_title: str, target: str | None) -> float:
        """The model's `follow` score for the link (0..10; <= 0: don't follow), or the keyword score."""
        prompt = (f"Page: {page_title}\nLink text: {link.text}\nLink URL: {link.url}\nAround the link: "
                  f"{link.context}\nWanted: the instruction manual of {target or 'the product on this site'}.\n"
                  'How promising is this link for finding it? Answer {"follow": <0 to 10>}, 0 for links '
                  "that cannot lead to the manual (brochures, spec sheets, login, shop, other languages).")
        value, _ = self._ask(prompt, link.url)
        follow = value.get("follow") if value else None
        if isinstance(follow, bool) or not isinstance(follow, (int, float)):
            return self.fallback.score_link(link, page_title, target)
        return float(follow)

    def judge(self, candidate: Candidate) -> Decision:
        """The model's keep/drop and reason, or the keyword decision with the reason saying why."""
        prompt = (f"Wanted: instruction manuals (or quick-start guides) of {candidate.target or 'the product'}.\n"
                  f"URL: {candidate.url}\nFile name: {candidate.filename}\nLink text: {candidate.link_text}\n"
                  f"Title: {candidate.title}\nPages: {candidate.page_count or 'unknown'}\nFirst pages:\n"
                  f"{candidate.text[: self.text_chars]}\n"
                  'Is this such a manual? Answer {"keep": true or false, "reason": "<a few words>"}: drop '
                  "brochures, spec sheets, energy labels and manuals of other models.")
        value, why = self._ask(prompt, candidate.url)
        keep = value.get("keep") if value else None
        if not isinstance(keep, bool):
            why = why or f"answer has no boolean keep: {one_line(json.dumps(value), 60)}"
            decision = self.fallback.judge(candidate)
            return Decision(decision.keep, f"keyword fallback ({why}): {decision.reason}", decision.score)
        reason = one_line(str(value.get("reason") or ("kept" if keep else "dropped")), 160)
        score = value.get("confidence")
        return Decision(keep, f"model: {reason}",
                        float(score) if isinstance(score, (int, float)) and not isinstance(score, bool) else 0.8)


POLICIES.register("openai", OpenAIPolicy)


def get_policy(name: str = DEFAULT_POLICY, **options: Any) -> Policy:
    """The policy called `name` built with `options` (e.g. client= for "openai"); unknown names raise
    ResolveError with a "did you mean"."""
    return POLICIES.get(name)(**options)
