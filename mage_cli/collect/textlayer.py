"""Is a PDF text layer real text? (`text_quality`)

A text layer can be empty (a scan), or garbage: fonts without a ToUnicode map give glyph names and ids
("/g123", "(cid:12)", "/uni0041"), private-use code points or symbol soup. Such a page must be read by
OCR instead. The check is a product of four factors in 0..1, each 1.0 for ordinary text:

- garbage: share of non-space characters inside glyph-id tokens, hex runs, private-use, replacement or
  control characters (twice that share is subtracted from 1, so 25% garbage already halves the score);
- letters: share of letters among non-space characters, full credit from 40% (tables of numbers and
  units in real manuals sit around 45-70%, prose around 80%);
- words: share of letter tokens that look like words (a vowel, or a known unit/abbreviation; no run of
  more than 6 consonants; no more than one case change inside), full credit from 75%;
- length: fewer than 12 non-space characters is "near_empty" (a page number alone is not a text layer to
  trust for a page).

`USABLE_SCORE` (0.5) is the threshold: usable when the product is at least 0.5 and no hard fault fired.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

USABLE_SCORE = 0.5
MIN_CHARS = 12

# Glyph-name and glyph-id debris of broken font encodings, and hex runs.
_GARBAGE = re.compile(
    r"\(cid:\d+\)"  # pdfminer/poppler-style unmapped CIDs
    r"|/(?:g|G|glyph|cid)\d+"  # /g123 glyph ids
    r"|\b(?:g\d+){2,}\b"  # g12g45 runs of glyph ids without slashes
    r"|/uni[0-9A-Fa-f]{4,6}"  # /uni0041 glyph names
    r"|/[A-Z]{1,2}\d{1,3}\b"  # /H1, /C0, /TT2 font or glyph resource names
    r"|\b0x[0-9A-Fa-f]+\b"  # 0x3F
    r"|<[0-9A-Fa-f]{4,}>"  # <0041> hex strings
    r"|\\[0-7]{3}(?:\\[0-7]{3})+"  # escaped octal byte runs
)
_VOWELS = set("aeiouyAEIOUY" "àáâãäåæèéêëìíîïòóôõöøùúûüýÿœ" "ÀÁÂÃÄÅÆÈÉÊËÌÍÎÏÒÓÔÕÖØÙÚÛÜÝŸŒ")
# Units and abbreviations without a vowel that real manuals are full of (compared lower-cased).
_NO_VOWEL_WORDS = {
    "kg", "mg", "mm", "cm", "km", "ml", "cl", "dl", "hl", "kw", "kwh", "wh", "hz", "khz", "mhz", "ghz", "ms",
    "nm", "db", "dba", "ph", "st", "nr", "std", "tel", "fr", "bzw", "ggf", "vgl", "pkt", "sw", "lcd", "led",
    "usb", "rpm", "kpa", "mpa", "psi", "qt", "pt", "lb", "lbs", "ft", "pz", "cf", "tv", "dvd", "ntc", "ptc",
    "mbar", "hpa", "kcal", "ccm", "gr", "cpl", "sr", "mr", "mrs", "dr", "pcs", "qty", "nw", "hh", "mm²",
    "rcd", "gfci", "btn", "ctrl", "pwr", "th", "nd", "rd", "xl", "xxl", "wlan", "wps", "http", "https", "www",
}
_CONSONANT_RUN = re.compile(r"[^\W\d_aeiouyàáâãäåæèéêëìíîïòóôõöøùúûüýÿœ]{7,}", re.IGNORECASE)
_LETTER_TOKEN = re.compile(r"[^\W\d_]{2,}")


@dataclass(frozen=True)
class TextQuality:
    """Whether a text layer can stand for the page (`usable`), a score in 0..1, and the main reason."""

    usable: bool
    score: float
    reason: str


def _bad_char(ch: str) -> bool:
    """Private-use, replacement, unassigned or control characters (other than tab, newline, carriage return)."""
    code = ord(ch)
    if ch in "\t\n\r\f":
        return False
    if 0xE000 <= code <= 0xF8FF or code >= 0xF0000 or code in (0xFFFD, 0xFFFE, 0xFFFF):
        return True
    return unicodedata.category(ch) in ("Cc", "Cn", "Cs", "Co")


def _wordlike(token: str) -> bool:
    """True when a letter token could be a word of a Latin-script language, a unit or an abbreviation."""
    if token.lower() in _NO_VOWEL_WORDS:
        return True
    if not any(ch in _VOWELS for ch in token):
        return token.isupper() and len(token) <= 4  # acronyms: "PTC", "NTC", "WPS"
    if _CONSONANT_RUN.search(token):
        return False
    # Case changes inside a word: "iPhone" has one, "ThErMoStAt" or "gHkWq" several.
    changes = sum(1 for a, b in zip(token, token[1:]) if a.islower() != b.islower())
    return changes <= 1 or token.isupper()


def text_quality(text: str) -> TextQuality:
    """How far `text` (a page's text layer) looks like real text: usable, score 0..1, and the reason.

    The reason is "ok" for a usable layer, else the factor that failed most: "empty", "near_empty",
    "glyph_garbage", "bad_chars", "few_letters" or "not_words".
    """
    compact = "".join(text.split())
    n = len(compact)
    if n == 0:
        return TextQuality(False, 0.0, "empty")
    garbage_chars = sum(len(m.group(0)) for m in _GARBAGE.finditer(text))
    bad_chars = sum(1 for ch in compact if _bad_char(ch))
    garbage_share = min(1.0, garbage_chars / n)
    bad_share = min(1.0, bad_chars / n)
    # Letters outside the garbage tokens: "g123" is not evidence of words.
    clean = _GARBAGE.sub(" ", text)
    letters = sum(1 for ch in clean if ch.isalpha())
    letter_share = letters / n
    tokens = _LETTER_TOKEN.findall(clean)
    word_share = (sum(1 for t in tokens if _wordlike(t)) / len(tokens)) if tokens else 0.0
    factors = {
        "glyph_garbage": max(0.0, 1.0 - 2.0 * garbage_share),
        "bad_chars": max(0.0, 1.0 - 2.0 * bad_share),
        "few_letters": min(1.0, letter_share / 0.40),
        "not_words": min(1.0, word_share / 0.75) if tokens else 0.0,
    }
    score = 1.0
    for value in factors.values():
        score *= value
    score = round(max(0.0, min(1.0, score)), 4)
    if n < MIN_CHARS:
        return TextQuality(False, score, "near_empty")
    if score >= USABLE_SCORE:
        return TextQuality(True, score, "ok")
    worst = min(factors, key=lambda k: factors[k])
    return TextQuality(False, score, worst)
