"""Near-duplicate manuals: the same manual re-uploaded with small changes, or another language edition.

Two signatures per document. For text in the same language, a MinHash over word 5-shingles of the
normalised text estimates the Jaccard similarity of the shingle sets. For editions in other
languages, where no word survives translation, the tokens that do survive are compared: numbers with
their units ("230 V", "2,5 kg" = "2.5 kg", "40 °C"), bare numbers, the per-page profile of how many
numbers a page holds, the page count, and the model codes ("ZDLN5521"), which must agree.

Exact copies (same sha256) are caught before this module; here the first document added wins and
later ones are reported as its duplicates.
"""

from __future__ import annotations

import hashlib
import json
import re
import struct
import unicodedata
from collections import Counter
from dataclasses import dataclass

# MinHash permutations: the estimate's standard error is sqrt(J(1-J)/128), about 0.035 at J = 0.8,
# small beside the gap between the thresholds and the measured similarities below.
NUM_PERM = 128
SHINGLE = 5  # words per shingle: long enough that shared boilerplate phrases do not make two manuals alike
# Same-language near-duplicates: estimated shingle Jaccard at or above this. Measured on the generated
# library (instance 0 of each of the 22 categories; tests/collect/test_dedup.py): a manual against
# itself with two lines reworded, one removed and one added scores 0.96-1.00; two different instances
# of one category (instances 0-3, all pairs), which share the template text, score at most 0.47
# (ice_maker; dishwasher 0.29). 0.8 leaves a margin of 0.16 above and 0.33 below.
NEAR_DUPLICATE_THRESHOLD = 0.8
# Other-language editions: `edition_similarity` at or above this, and the same model codes. Measured:
# the English and German sections of a real manual (Zanussi ZDLN5521; the German page numbers are
# shifted by the section offset and its tables differ a little) 0.83; a hand-written 3-page manual
# against its German and French translations 1.0; two different instances of one category (same
# pairs as above) at most 0.67 (refrigerator), and their model codes differ anyway. 0.75 sits
# between, about 0.08 from either.
EDITION_THRESHOLD = 0.75
# Share of the smaller set of model codes that the other document must also name.
MODEL_CODE_OVERLAP = 0.5
# Bare numbers (page numbers, step numbers, table cells) count for a tenth of a number with a unit:
# they shift with the pagination of an edition and are shared by every manual of one template,
# while "2100 W" or "1.7 l" belong to one appliance. (Measured: with weight 1 the gap between a real
# edition and two different generated instances shrinks from 0.2 to 0.1.)
BARE_NUMBER_WEIGHT = 0.1
# `edition_similarity` is the weighted Jaccard of the numbers, scaled down by how far the layout
# differs: half by the per-page number profile, half by the page count (a structure factor of 1 keeps
# the Jaccard; completely different structure halves it).
STRUCTURE_PART = 0.5
PROFILE_BINS = 16  # the per-page profile resampled to this many bins, so reflowed editions still align

_MERSENNE = (1 << 61) - 1
_WORD = re.compile(r"[^\W_]+")
# Units as printed; translated spellings of one unit map to one name below.
_UNIT_RE = (
    r"°\s*[CF]|°|%|kWh|Wh|kW|W|V|mA|A|Hz|kg|mg|g|mm|cm|m|ml|cl|dl|l|L|bar|MPa|kPa|min|h|s|"
    r"rpm|U/min|tr/min|giri/min|dB\(A\)|dB|µS/cm|mmol/l"
)
# A number not glued to letters (the "2045" of "KT-2045X" belongs to a model code), with its unit.
_NUMBER = re.compile(
    r"(?<![\w.,])(\d+(?:[.,]\d+)*)(?:\s*(" + _UNIT_RE + r")(?![^\W\d_])|(?![\w]))"
)
_THOUSANDS = re.compile(r"\d{1,3}(?:[.,]\d{3})+")
_UNIT_NAMES = {"U/min": "rpm", "tr/min": "rpm", "giri/min": "rpm", "L": "l", "dB(A)": "dB"}
_CODE = re.compile(r"(?<![\w-])[A-Z0-9]+(?:[-/][A-Z0-9]+)*(?![\w-])")
_NUMBER_WITH_UNIT = re.compile(r"\d+(?:" + _UNIT_RE + r")?", re.IGNORECASE)
# Standards ("EN 60436", "IEC60335") look like model codes but are shared by every appliance of a kind.
_STANDARD = re.compile(r"(?:EN|IEC|ISO|DIN|UL|CSA|BS|NF|ANSI|ASTM|VDE|GB|JIS)\d+")


@dataclass(frozen=True)
class Fingerprint:
    """What dedup compares of a document: a MinHash of its text and its language-independent tokens."""

    text_signature: tuple[int, ...]  # NUM_PERM minimum hash values; empty when the text has no words
    shingles: int  # distinct shingles behind the signature
    numbers: tuple[tuple[str, int], ...]  # ("230V", 2), ("50Hz", 1), ("12", 3): sorted token counts
    model_codes: tuple[str, ...]  # sorted, separators removed ("WE763E")
    page_count: int
    page_number_counts: tuple[int, ...]  # numbers found on each page

    def signature_bytes(self) -> bytes:
        """A canonical byte form (the same inputs give the same bytes), for storage and comparison."""
        head = struct.pack(f">{len(self.text_signature)}Q", *self.text_signature)
        rest = json.dumps(
            [self.shingles, self.numbers, self.model_codes, self.page_count, self.page_number_counts],
            separators=(",", ":"),
        ).encode("utf-8")
        return head + rest

    def as_json(self) -> dict[str, object]:
        """The fingerprint as a JSON-able record (manifest, debugging)."""
        return {
            "text_signature": self.signature_bytes()[: 8 * len(self.text_signature)].hex(),
            "shingles": self.shingles,
            "numbers": [list(item) for item in self.numbers],
            "model_codes": list(self.model_codes),
            "page_count": self.page_count,
            "page_number_counts": list(self.page_number_counts),
        }


@dataclass(frozen=True)
class DupMatch:
    """A near-duplicate found: the document kept, how similar, and which kind of duplicate."""

    doc_id: str
    similarity: float
    kind: str  # "near_duplicate" | "language_edition"


def _permutations() -> tuple[tuple[int, int], ...]:
    """NUM_PERM (a, b) pairs of the universal hashes (a*x + b) mod 2**61-1, seeded by blake2b."""
    pairs = []
    for i in range(NUM_PERM):
        digest = hashlib.blake2b(f"mage-collect-minhash-{i}".encode(), digest_size=16).digest()
        a = int.from_bytes(digest[:8], "big") % (_MERSENNE - 1) + 1  # a != 0
        b = int.from_bytes(digest[8:], "big") % _MERSENNE
        pairs.append((a, b))
    return tuple(pairs)


_PERMS = _permutations()


def normalise_words(text: str) -> list[str]:
    """The words of a text for shingling: NFKC, lowercased, letters and digits only."""
    return _WORD.findall(unicodedata.normalize("NFKC", text).casefold())


def _shingle_hashes(words: list[str]) -> set[int]:
    """64-bit blake2b hashes of the word SHINGLE-grams (one shingle of all words when there are fewer)."""
    if not words:
        return set()
    if len(words) < SHINGLE:
        grams = [words]
    else:
        grams = [words[i : i + SHINGLE] for i in range(len(words) - SHINGLE + 1)]
    return {
        int.from_bytes(hashlib.blake2b(" ".join(gram).encode("utf-8"), digest_size=8).digest(), "big")
        for gram in grams
    }


def _minhash(hashes: set[int]) -> tuple[int, ...]:
    """The MinHash signature of a set of shingle hashes (empty for an empty set)."""
    if not hashes:
        return ()
    xs = [h % _MERSENNE for h in sorted(hashes)]
    return tuple(min((a * x + b) % _MERSENNE for x in xs) for a, b in _PERMS)


def _number(raw: str) -> str:
    """A number in one spelling: "1,200" = "1.200" = "1200"; "2,5" = "2.5"; "0.50" = "0.5"."""
    if _THOUSANDS.fullmatch(raw):
        return raw.replace(",", "").replace(".", "")
    parts = re.split(r"[.,]", raw)
    if len(parts) == 2:
        whole, frac = parts[0], parts[1].rstrip("0")
        return f"{int(whole)}.{frac}" if frac else str(int(whole))
    return raw  # dotted references such as 4.2.1 (section numbers) stay as printed


def number_tokens(text: str) -> list[str]:
    """Numbers of a text in a language-independent form: "230V", "2.5kg", "40°C", or the bare number."""
    text = unicodedata.normalize("NFKC", text).replace("º", "°")
    tokens = []
    for match in _NUMBER.finditer(text):
        number, unit = _number(match.group(1)), match.group(2)
        if unit:
            unit = re.sub(r"\s+", "", unit)
            tokens.append(number + _UNIT_NAMES.get(unit, unit))
        else:
            tokens.append(number)
    return tokens


def model_codes(text: str) -> set[str]:
    """Model-code-like tokens: capitals and digits (at least two digits and one letter, 5+ characters)."""
    codes = set()
    for match in _CODE.finditer(unicodedata.normalize("NFKC", text)):
        code = re.sub(r"[-/]", "", match.group(0))
        digits = sum(c.isdigit() for c in code)
        if len(code) < 5 or digits < 2 or digits == len(code):
            continue
        if _NUMBER_WITH_UNIT.fullmatch(code):
            continue  # "2100W", "50HZ": a value, not a model
        if _STANDARD.fullmatch(code):
            continue
        codes.add(code)
    return codes


def fingerprint(pages: list[str]) -> Fingerprint:
    """The fingerprint of a document given its page texts (in page order)."""
    words = normalise_words("\n".join(pages))
    hashes = _shingle_hashes(words)
    per_page = [number_tokens(page) for page in pages]
    counts = Counter(token for tokens in per_page for token in tokens)
    codes: set[str] = set()
    for page in pages:
        codes |= model_codes(page)
    return Fingerprint(
        text_signature=_minhash(hashes),
        shingles=len(hashes),
        numbers=tuple(sorted(counts.items())),
        model_codes=tuple(sorted(codes)),
        page_count=len(pages),
        page_number_counts=tuple(len(tokens) for tokens in per_page),
    )


def text_similarity(a: Fingerprint, b: Fingerprint) -> float:
    """Estimated Jaccard similarity of the two documents' shingle sets (0 when either has no text)."""
    if not a.text_signature or not b.text_signature:
        return 0.0
    same = sum(1 for x, y in zip(a.text_signature, b.text_signature) if x == y)
    return same / len(a.text_signature)


def _weight(token: str) -> float:
    """A number token's weight: a bare number says less about the appliance than one with a unit."""
    return BARE_NUMBER_WEIGHT if _number_is_bare(token) else 1.0


def _number_is_bare(token: str) -> bool:
    """Whether a number token has no unit."""
    return token.replace(".", "").isdigit()


def _profile(counts: tuple[int, ...]) -> list[float]:
    """The per-page number counts resampled to PROFILE_BINS bins and normalised to sum 1."""
    bins = [0.0] * PROFILE_BINS
    n = len(counts)
    for i, c in enumerate(counts):
        bins[i * PROFILE_BINS // n] += c
    total = sum(bins)
    return [x / total for x in bins] if total else bins


def edition_similarity(a: Fingerprint, b: Fingerprint) -> float:
    """Language-independent similarity, 0..1: weighted Jaccard of the numbers times a layout factor."""
    ca, cb = dict(a.numbers), dict(b.numbers)
    low = high = 0.0
    for token in sorted(set(ca) | set(cb)):
        w = _weight(token)
        x, y = ca.get(token, 0), cb.get(token, 0)
        low += w * min(x, y)
        high += w * max(x, y)
    if high == 0:
        return 0.0  # no numbers at all: nothing language-independent to compare
    pa, pb = _profile(a.page_number_counts), _profile(b.page_number_counts)
    profile = 1.0 - 0.5 * sum(abs(x - y) for x, y in zip(pa, pb))
    pages = min(a.page_count, b.page_count) / max(a.page_count, b.page_count)
    structure = 0.5 * profile + 0.5 * pages
    return (low / high) * (1.0 - STRUCTURE_PART + STRUCTURE_PART * structure)


def codes_overlap(a: Fingerprint, b: Fingerprint) -> float:
    """Share of the smaller set of model codes that the other also names (0 when either has none)."""
    if not a.model_codes or not b.model_codes:
        return 0.0
    common = len(set(a.model_codes) & set(b.model_codes))
    return common / min(len(a.model_codes), len(b.model_codes))


class NearDuplicateIndex:
    """The documents kept so far; `match` says whether a new one repeats one of them.

    A linear scan in insertion order: collect runs keep hundreds to a few thousand manuals, and a
    scan is exact and deterministic where locality-sensitive buckets would trade recall for speed.
    """

    def __init__(self) -> None:
        """An empty index."""
        self._docs: list[tuple[str, Fingerprint, str | None]] = []
        self._ids: set[str] = set()

    def __len__(self) -> int:
        """How many documents were added."""
        return len(self._docs)

    def add(self, doc_id: str, fp: Fingerprint, language: str | None) -> None:
        """Keep a document (call after `match` found nothing); a doc_id may be added once."""
        if doc_id in self._ids:
            raise ValueError(f"document {doc_id!r} is already in the index")
        self._ids.add(doc_id)
        self._docs.append((doc_id, fp, language))

    def match(self, fp: Fingerprint, language: str | None) -> DupMatch | None:
        """The kept document this one duplicates, or None.

        A same-text match (near_duplicate) beats an edition match; among several, the most similar
        wins, and the earliest added on a tie. An edition needs a different language label (None,
        undetermined, counts as one) and the same model codes: numbers alone are shared by many
        appliances (230 V, 50 Hz).
        """
        best: DupMatch | None = None
        for doc_id, other, _ in self._docs:
            sim = text_similarity(fp, other)
            if sim >= NEAR_DUPLICATE_THRESHOLD and (best is None or sim > best.similarity):
                best = DupMatch(doc_id, round(sim, 4), "near_duplicate")
        if best is not None:
            return best
        for doc_id, other, other_language in self._docs:
            if other_language == language or codes_overlap(fp, other) < MODEL_CODE_OVERLAP:
                continue
            sim = edition_similarity(fp, other)
            if sim >= EDITION_THRESHOLD and (best is None or sim > best.similarity):
                best = DupMatch(doc_id, round(sim, 4), "language_edition")
        return best
