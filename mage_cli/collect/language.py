"""Which language a manual page is written in, and which pages form which language section.

Latin-script languages are told apart by their function words (articles, prepositions, pronouns,
auxiliaries: short, frequent and unlikely to be appliance vocabulary), with letters carrying
diacritics as a tie-breaker. Other scripts are recognised by Unicode ranges (Cyrillic is then split
into ru/uk/bg by letters and function words). A page with too little evidence, or with two languages
in balance (a multilingual cover), gets language None; `page_languages` then fills such pages from
their neighbours, since manuals are made of contiguous language sections.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field

# A page needs this many letters (after numbers, units and model codes are removed) to be judged.
MIN_LETTERS = 20
# ... and this many function-word hits for its best Latin-script language.
MIN_HITS = 3
# Hits at which the evidence counts as full; below it the confidence shrinks in proportion, so a
# three-word caption is never as sure as a paragraph.
FULL_EVIDENCE_HITS = 12
# Below this confidence the guess is None: the two best languages are too close to call (a cover
# with "Instructions" in four languages) or the evidence is too thin.
MIN_CONFIDENCE = 0.2
# A non-Latin script must hold this share of the page's letters to decide its language (English
# model names on a Russian page are normal; a Russian word on an English page is not a Russian page).
SCRIPT_SHARE = 0.5
# One letter with a diacritic counts this much of a function-word hit: letters are frequent and
# shared between languages, so they only break ties between related languages.
DIACRITIC_WEIGHT = 0.15
# A page filled from its neighbours is trusted this much of their (smaller) confidence.
SMOOTHED_FACTOR = 0.5

# Function words per language (each list written for this module; common words only, no nouns).
_FUNCTION_WORDS: dict[str, str] = {
    "en": "the and of to in is are be for with on that this it as not or by from at do does your you "
    "if when can will may must should before after into which has have any all only been than there "
    "these those they them its was an a out off while during until then also each such never always",
    "fr": "le la les de des du un une et est sont pour dans par sur avec ne pas que qui ce cette ces il "
    "elle ils au aux en ou se son sa ses vous votre vos plus peut doit lors avant après si l d qu n s "
    "être afin tout tous toujours jamais leur très sans",
    "de": "der die das den dem des ein eine einen einem einer und ist sind nicht mit von zu zum zur für "
    "auf im in an aus bei nach oder wenn sie es sich wird werden kann können muss darf dass auch nur "
    "vor über unter durch diese dieser dieses ihr ihre kein keine bitte niemals immer",
    "it": "il lo la i gli le di del della dei delle degli dello un una uno e è sono per con non che da "
    "dal dalla in nel nella nei sul sulla al alla ai si se ma o come può deve essere questo questa "
    "quando prima dopo l dell all sempre mai anche",
    "es": "el la los las de del un una unos y es son para por con no que en al se su sus lo o como "
    "puede debe este esta estos cuando antes después si sin sobre entre ser está están nunca siempre "
    "muy hay usted también",
    "nl": "de het een en van is zijn voor met niet op te aan in dat die dit deze er bij uit naar om of "
    "als wordt worden kan kunnen moet u uw ook nooit altijd door over tot geen wanneer na",
    "pt": "o a os as de do da dos das um uma e é são para por com não que em no na nos nas ao aos se seu "
    "sua ou como pode deve este esta quando antes depois sem ser está nunca sempre pelo pela também",
    "sv": "och i att det som en ett är på för med av till inte den de om eller kan ska skall får måste "
    "från vid när innan efter du din ditt dina alltid aldrig under utan detta denna dessa har blir",
    "da": "og i at det som en et er på for med af til ikke den de om eller kan skal må fra ved når før "
    "efter du din dit dine altid aldrig under uden dette denne disse har bliver være hvis også meget "
    "nogle",
    "no": "og i at det som en et er på for med av til ikke den de om eller kan skal må fra ved når før "
    "etter du din ditt dine alltid aldri under uten dette denne disse har blir være hvis også mye noen",
    "fi": "ja on ei se että tai kun jos ovat oli olla voi saa pitää tulee myös vain niin kuin sekä mutta "
    "sen ne tämä tämän tätä nämä joka jotka mitä kaikki aina koskaan ennen jälkeen aikana älä siitä "
    "sitä niitä",
    "pl": "i w z na do nie się jest są to że o od po przez dla lub oraz jak ale jeśli jeżeli przed "
    "podczas należy może można ten ta te tego tej który która które aby przy pod nad bez zawsze "
    "nigdy jego ich",
    "cs": "a v ve z ze na do se je jsou to že o od po pro nebo jak ale pokud když před při během může "
    "lze musí nesmí tento tato toto tyto který která které aby pod nad bez vždy nikdy jeho jejich "
    "také není",
    "hu": "a az és egy hogy nem is van vannak meg el ki be fel le csak ha vagy de mint már még ez azt "
    "ezt minden mindig soha után előtt alatt között kell lehet nincs amely amelyek amikor illetve "
    "valamint során",
    "ro": "și în de la cu pe nu este sunt un o al ale a din pentru care că se să mai sau dacă când "
    "înainte după fără prin între acest această aceste poate trebuie niciodată întotdeauna vă "
    "dumneavoastră lui",
    "tr": "ve bir bu için ile da de değil olan olarak gibi daha çok en veya ya ama eğer önce sonra "
    "sırasında her hiç asla kadar göre tarafından şu o ise mi olur lütfen edin ediniz yapın",
    "ru": "и в не на с что для по от при это или как если перед после только можно нельзя должны "
    "его их из к до вы ваш",
    "uk": "і в у не на з що для по від при це або як якщо перед після тільки можна не слід його їх "
    "із до ви ваш",
    "bg": "и в не на с че за по от при това или как ако преди след само да се може трябва из до вие "
    "ваш",
}

# Letters with diacritics that mark each Latin-script language (tie-breakers between relatives).
_DIACRITICS: dict[str, str] = {
    "fr": "éèêàçùâîôûëïœ",
    "de": "äöüß",
    "it": "àèìòùé",
    "es": "ñáíóúü¿¡",
    "pt": "ãõçáâêôéíóú",
    "nl": "ëïé",
    "sv": "åäö",
    "da": "æøå",
    "no": "æøå",
    "fi": "äö",
    "pl": "ąęłńśźżćó",
    "cs": "ěščřžýáíéůúťďň",
    "hu": "őűáéíóöüú",
    "ro": "ăâîșț",
    "tr": "çğışöü",
}

LATIN_LANGUAGES: tuple[str, ...] = tuple(
    sorted(lang for lang in _FUNCTION_WORDS if lang not in ("ru", "uk", "bg"))
)
CYRILLIC_LANGUAGES: tuple[str, ...] = ("bg", "ru", "uk")



# A word shared by k languages weighs 1/k in each, so "de" (fr, es, nl, pt, ro, ...) says little and
# "und" says a lot.
def _word_weights() -> dict[str, dict[str, float]]:
    """word -> {language: 1/k}, k the number of profiles holding the word."""
    holders: dict[str, list[str]] = {}
    for lang, words in _FUNCTION_WORDS.items():
        for word in sorted(set(words.split())):
            holders.setdefault(word, []).append(lang)
    return {word: {lang: 1.0 / len(langs) for lang in langs} for word, langs in sorted(holders.items())}


_WORD_WEIGHTS = _word_weights()
_PROFILES: dict[str, frozenset[str]] = {
    lang: frozenset(words.split()) for lang, words in _FUNCTION_WORDS.items()
}

# Numbers with an optional unit ("230 V", "2,5 kg", "40°C", "10 min"), then tokens holding digits
# (model codes such as "WE-763E"): removed before counting letters and words, so that "W" (watts) is
# not the Polish "w", "l" (litres) not the French "l'", and "ZDLN" of "ZDLN5521" no word at all.
_UNITS = r"(?:°\s*[CFcf]?|%|kWh|Wh|kW|W|V|mA|A|Hz|kg|mg|g|mm|cm|m|ml|cl|dl|l|L|bar|MPa|kPa|min|h|s|rpm|dB)"
_NUMBER_UNIT = re.compile(r"(?<![^\W_])\d+(?:[.,]\d+)*(?:\s*" + _UNITS + r"(?![^\W\d_])|(?![^\W_]))")
# Anchored at a word start and with letters before the first digit, so a long word costs linear time.
_CODE_TOKEN = re.compile(r"(?<![^\W_])(?:[^\W\d_]+[-/])?[^\W\d_]*\d[^\W_]*")
_TOKEN = re.compile(r"[^\W\d_]+(?:['’][^\W\d_]+)*")
_APOSTROPHE = re.compile(r"['’]")


@dataclass(frozen=True)
class LanguageGuess:
    """A page's language (ISO 639-1, None when undetermined), how sure (0..1), and every candidate's score."""

    language: str | None
    confidence: float
    scores: dict[str, float] = field(default_factory=dict)


def _script(ch: str) -> str:
    """The script of one letter, coarsely: the ranges that decide a language on their own."""
    cp = ord(ch)
    if cp < 0x250 or 0x1E00 <= cp <= 0x1EFF:
        return "latin"
    if 0x370 <= cp <= 0x3FF or 0x1F00 <= cp <= 0x1FFF:
        return "greek"
    if 0x400 <= cp <= 0x52F:
        return "cyrillic"
    if 0x590 <= cp <= 0x5FF:
        return "hebrew"
    if 0x600 <= cp <= 0x6FF or 0x750 <= cp <= 0x77F or 0xFB50 <= cp <= 0xFEFF:
        return "arabic"
    if 0x3040 <= cp <= 0x30FF or 0x31F0 <= cp <= 0x31FF or 0xFF66 <= cp <= 0xFF9F:
        return "kana"
    if 0x1100 <= cp <= 0x11FF or 0x3130 <= cp <= 0x318F or 0xAC00 <= cp <= 0xD7AF:
        return "hangul"
    if 0x4E00 <= cp <= 0x9FFF or 0x3400 <= cp <= 0x4DBF or 0xF900 <= cp <= 0xFAFF:
        return "han"
    return "other"


def _normalise(text: str) -> str:
    """NFKC (ligatures such as "ﬁ" from PDF text layers), Romanian cedilla letters as comma letters."""
    text = unicodedata.normalize("NFKC", text)
    return text.replace("ş", "ș").replace("ţ", "ț").replace("Ş", "Ș").replace("Ţ", "Ț")


def _strip(text: str) -> str:
    """The text without numbers, their units and model codes."""
    return _CODE_TOKEN.sub(" ", _NUMBER_UNIT.sub(" ", text))


def _words(text: str) -> list[str]:
    """Lowercased words of a page, without numbers, units, model codes and single capital labels."""
    words: list[str] = []
    for match in _TOKEN.finditer(_strip(text)):
        token = match.group(0)
        for part in _APOSTROPHE.split(token):
            # A lone capital ("A", "B" in a parts legend) is a label, not the article "a".
            if len(part) == 1 and part.isupper() and not _APOSTROPHE.search(token):
                continue
            words.append(part.lower())
    return words


def _too_little(scores: dict[str, float] | None = None) -> LanguageGuess:
    """The guess for a page that cannot be judged: None, with no confidence."""
    return LanguageGuess(None, 0.0, scores or {})


def _cyrillic(text: str, share: float) -> LanguageGuess:
    """ru, uk or bg: letters found in only one of them, then function words."""
    lower = text.lower()
    marks = {
        "uk": sum(lower.count(c) for c in "іїєґ"),
        "ru": sum(lower.count(c) for c in "ыэё"),
        "bg": 0.0,
    }
    words = [w for w in _words(text) if _script(w[0]) == "cyrillic"]
    raw = {lang: 0.0 for lang in CYRILLIC_LANGUAGES}
    for word in words:
        for lang, weight in _WORD_WEIGHTS.get(word, {}).items():
            if lang in raw:
                raw[lang] += weight
    # Bulgarian has no ы/э and uses ъ as a vowel; Russian only as a rare hard sign.
    if marks["ru"] == 0 and marks["uk"] == 0:
        marks["bg"] = lower.count("ъ") * 0.5
    for lang in CYRILLIC_LANGUAGES:
        raw[lang] += marks[lang] * 0.5
    total = sum(raw.values())
    if total <= 0:
        return LanguageGuess("ru", round(0.5 * share, 4), {"ru": 1.0})  # the most common, unsure
    ranked = sorted(raw, key=lambda lang: (-raw[lang], lang))
    first, second = raw[ranked[0]], raw[ranked[1]]
    margin = (first - second) / first if first else 0.0
    confidence = share * (0.5 + 0.5 * margin)
    scores = {lang: round(v / total, 4) for lang, v in raw.items() if v}
    return LanguageGuess(ranked[0], round(confidence, 4), scores)


def _latin(words: list[str], text: str) -> LanguageGuess:
    """Function-word scores with a diacritic tie-breaker, and a pairwise margin over the runner-up."""
    score = {lang: 0.0 for lang in LATIN_LANGUAGES}
    hits = {lang: 0 for lang in LATIN_LANGUAGES}
    for word in words:
        for lang, weight in _WORD_WEIGHTS.get(word, {}).items():
            if lang in score:
                score[lang] += weight
                hits[lang] += 1
    lower = text.lower()
    marked = {ch: lower.count(ch) for ch in set("".join(_DIACRITICS.values()))}
    for lang, chars in _DIACRITICS.items():
        score[lang] += DIACRITIC_WEIGHT * sum(marked[ch] for ch in chars)
    total = sum(score.values())
    scores = {lang: round(v / total, 4) for lang, v in sorted(score.items()) if v > 0} if total else {}
    ranked = sorted(LATIN_LANGUAGES, key=lambda lang: (-score[lang], lang))
    best, runner = ranked[0], ranked[1]
    if hits[best] < MIN_HITS:
        return _too_little(scores)
    # The margin compares only what tells the two apart: words in one profile and not the other, and
    # their own diacritics. Shared words would make Danish and Norwegian (or a Danish text and a
    # Danish-English mix) look alike.
    only_best = _PROFILES[best] - _PROFILES[runner]
    only_runner = _PROFILES[runner] - _PROFILES[best]
    a = float(sum(1 for w in words if w in only_best))
    b = float(sum(1 for w in words if w in only_runner))
    marks_best, marks_runner = set(_DIACRITICS.get(best, "")), set(_DIACRITICS.get(runner, ""))
    a += DIACRITIC_WEIGHT * sum(marked[ch] for ch in marks_best - marks_runner)
    b += DIACRITIC_WEIGHT * sum(marked[ch] for ch in marks_runner - marks_best)
    margin = (a - b) / (a + b) if a + b > 0 else 0.0
    evidence = min(1.0, hits[best] / FULL_EVIDENCE_HITS)
    confidence = max(0.0, margin) * evidence
    if confidence < MIN_CONFIDENCE:
        return LanguageGuess(None, round(confidence, 4), scores)
    return LanguageGuess(best, round(confidence, 4), scores)


def detect_language(text: str) -> LanguageGuess:
    """Guess the language of one page of text; None when there is too little text or no clear winner."""
    text = _normalise(text)
    counts: dict[str, int] = {}
    for ch in _strip(text):
        if ch.isalpha():
            script = _script(ch)
            counts[script] = counts.get(script, 0) + 1
    letters = sum(counts.values())
    if letters < MIN_LETTERS:
        return _too_little()
    cjk = counts.get("han", 0) + counts.get("kana", 0)
    by_script = {
        "cyrillic": counts.get("cyrillic", 0),
        "greek": counts.get("greek", 0),
        "arabic": counts.get("arabic", 0),
        "hebrew": counts.get("hebrew", 0),
        "hangul": counts.get("hangul", 0),
        "cjk": cjk,
    }
    script, n = max(sorted(by_script.items()), key=lambda item: item[1])
    share = n / letters
    if share >= SCRIPT_SHARE:
        if script == "cyrillic":
            return _cyrillic(text, share)
        if script == "cjk":
            # Japanese mixes kana into Han; Chinese has none.
            lang = "ja" if counts.get("kana", 0) >= 0.05 * cjk else "zh"
        else:
            lang = {"greek": "el", "arabic": "ar", "hebrew": "he", "hangul": "ko"}[script]
        return LanguageGuess(lang, round(share, 4), {lang: round(share, 4)})
    words = [w for w in _words(text) if _script(w[0]) == "latin"]
    return _latin(words, text)


def page_languages(pages: list[str]) -> list[LanguageGuess]:
    """Per-page guesses, with undetermined pages filled from their language section's neighbours.

    A None page takes the language of the nearest determined pages before and after it when they
    agree; at a document edge (only one side determined) it takes that side's; between two different
    sections it takes the section it follows (sections start on a fresh page, so a leftover figure or
    blank page ends the previous one). A determined page is never changed.
    """
    raw = [detect_language(text) for text in pages]
    out = list(raw)
    for i, guess in enumerate(raw):
        if guess.language is not None:
            continue
        before = next((raw[j] for j in range(i - 1, -1, -1) if raw[j].language is not None), None)
        after = next((raw[j] for j in range(i + 1, len(raw)) if raw[j].language is not None), None)
        source = before if before is not None else after
        if source is None:
            continue
        confidence = source.confidence
        if before is not None and after is not None:
            confidence = min(before.confidence, after.confidence)
            if before.language != after.language:
                confidence *= SMOOTHED_FACTOR  # a section edge: a guess, said so
        out[i] = LanguageGuess(source.language, round(confidence * SMOOTHED_FACTOR, 4), guess.scores)
    return out


def language_sections(guesses: list[LanguageGuess]) -> dict[str, list[int]]:
    """Language -> its 1-based page numbers, in order of first appearance; undetermined pages under "und"."""
    sections: dict[str, list[int]] = {}
    for number, guess in enumerate(guesses, start=1):
        sections.setdefault(guess.language or "und", []).append(number)
    return sections
