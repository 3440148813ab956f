"""Brand, model and category of a collected manual, read off its first pages (a draft's guesses: the
review confirms them)."""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass

# Appliance brands a manual's cover or first pages name; a brand not listed is taken from the cover line
# that carries the model number.
KNOWN_BRANDS = (
    "AEG", "Amana", "Ariston", "Beko", "Bosch", "Breville", "Candy", "Cuisinart", "De'Longhi", "Electrolux",
    "Fisher & Paykel", "Frigidaire", "GE", "Gorenje", "Haier", "Hisense", "Hoover", "Hotpoint", "Indesit",
    "Jura", "KitchenAid", "Krups", "LG", "Miele", "Moulinex", "Neff", "Nespresso", "Panasonic", "Philips",
    "Russell Hobbs", "Saeco", "Samsung", "Sharp", "Siemens", "Smeg", "Tefal", "Toshiba", "Whirlpool",
    "Zanussi", "Zojirushi", "Tiger", "Cuckoo", "Instant Pot", "Ninja", "Dyson", "Daewoo", "Midea", "Gree",
)
# A model number: letters and digits with at least two digits, optionally dashed (ESAM3300, SW75V9W,
# ZDLN5521, KX-2150, DW 395 HCG is caught as DW395HCG by the squeezed form below).
_MODEL = re.compile(r"\b(?=[A-Z0-9-]*\d[A-Z0-9-]*\d)(?=[A-Z0-9-]*[A-Z])[A-Z][A-Z0-9]{1,6}(?:-?[A-Z0-9]{1,8})\b")
_NOT_MODELS = {"CE", "EN", "IEC", "ISO", "DIN", "EC", "EU", "UK", "USA", "AC", "DC", "LED", "USB", "WEEE"}

# category id -> words that name it in a manual (English); counted over the kept pages
CATEGORY_WORDS: dict[str, tuple[str, ...]] = {
    "air_fryer": ("air fryer",), "air_purifier": ("air purifier", "purifier"), "blender": ("blender",),
    "bread_machine": ("bread maker", "bread machine", "breadmaker"), "clothes_dryer": ("tumble dryer", "dryer"),
    "coffee_machine": ("coffee machine", "espresso", "coffee maker"), "deep_fryer": ("deep fryer", "deep-fat fryer", "deep fat fryer"),
    "dishwasher": ("dishwasher",), "electric_fan": ("fan",), "hot_pot": ("hot pot",), "ice_maker": ("ice maker",),
    "induction_cooktop": ("induction hob", "induction cooktop", "cooktop", "hob"), "kettle": ("kettle",),
    "microwave": ("microwave",), "mixer": ("stand mixer", "mixer"), "oven": ("oven",),
    "refrigerator": ("refrigerator", "fridge", "freezer"), "rice_cooker": ("rice cooker",),
    "slow_cooker": ("slow cooker",), "toaster": ("toaster",), "waffle_maker": ("waffle maker", "waffle"),
    "washing_machine": ("washing machine", "washer"),
}


@dataclass(frozen=True)
class Identity:
    """What a manual is for, as far as its text says: brand, model, category (None: not found)."""

    brand: str | None
    model: str | None
    category: str | None


def _models(text: str) -> Counter[str]:
    found: Counter[str] = Counter()
    for match in _MODEL.finditer(text):
        token = match.group(0)
        # a norm (EN, IEC) is never a model; a short code (A12, KX2) only with three or more digits
        short = re.fullmatch(r"[A-Z]{1,3}\d{1,4}", token) and not re.search(r"\d{3,}", token)
        if token not in _NOT_MODELS and not short:
            found[token] += 1
    return found


def guess_model(texts: list[str]) -> str | None:
    """The model number the first pages name most (the cover counts three times)."""
    counts: Counter[str] = Counter()
    for i, text in enumerate(texts[:6]):
        for token, n in _models(text).items():
            counts[token] += n * (3 if i == 0 else 1)
    if not counts:
        return None
    best = max(counts.items(), key=lambda kv: (kv[1], len(kv[0]), kv[0]))
    return best[0]


def _fold_quotes(text: str) -> str:
    return text.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")


def _brand_hits(brand: str, text: str) -> int:
    """Occurrences of a brand as printed: its own capitalisation or all capitals, apostrophe optional
    ("sharp knives" is not Sharp)."""
    hits = 0
    for form in {brand, brand.upper()}:
        pattern = re.escape(form).replace("'", "'?")
        hits += len(re.findall(rf"(?<![\w']){pattern}(?![\w'])", text))
    return hits


# words printed before a model number that are not brands
_LABEL_WORDS = {"Manual", "Guide", "Instructions", "Handbook", "Type", "Model", "Modell", "Modelo", "Modele", "Modèle", "No", "Nr", "Art", "Ref", "Product", "Produkt"}


def guess_brand(texts: list[str], model: str | None) -> str | None:
    """A known brand the first pages name; else the word before the model number on the cover."""
    head = _fold_quotes("\n".join(texts[:4]))
    counts = {brand: _brand_hits(brand, head) for brand in KNOWN_BRANDS}
    brand, hits = max(counts.items(), key=lambda kv: (kv[1], kv[0]))
    if hits:
        return brand
    if model and texts:
        for match in re.finditer(rf"([A-Z][A-Za-z'&]+)\s+{re.escape(model)}", _fold_quotes(texts[0])):
            if match.group(1) not in _LABEL_WORDS:
                return match.group(1)
    return _cover_name(texts[0]) if texts else None


_GENERIC_COVER = re.compile(r"manual|instruction|guide|handbook|owner|user|contents|model|read|" +
                            "|".join(w for words in CATEGORY_WORDS.values() for w in words), re.IGNORECASE)


def _cover_name(cover: str) -> str | None:
    """A cover line of one or two capitalised words before the model line that is neither a title nor a
    category name: how a cover prints a brand it has no logo text for."""
    for line in cover.splitlines()[:8]:
        line = line.strip()
        if re.match(r"model\b", line, re.IGNORECASE):
            break
        if re.fullmatch(r"[A-Z][a-z'&][A-Za-z'&]*(?: [A-Z][A-Za-z'&]+)?", line) and not _GENERIC_COVER.search(line):
            return line
    return None


def guess_category(texts: list[str]) -> str | None:
    """The library category most pages name, the cover counting ten times (a microwave's
    manual says "the oven" on every page, its cover says "microwave"); pages that name it are counted,
    not occurrences. None when no category word occurs."""
    scores: Counter[str] = Counter()
    for i, text in enumerate(texts):
        # "microwave oven", "toaster oven": the compound names the first category, not the oven
        body = re.sub(r"\b(microwave|toaster|steam) ovens?\b", r"\1", text.lower())
        weight = 10 if i == 0 else 1
        for category, words in CATEGORY_WORDS.items():
            # pages that name it, not occurrences: one chatty page does not outvote the cover
            named = any(re.search(rf"\b{re.escape(word)}s?\b", body) for word in words)
            scores[category] += weight * named
    if not scores:
        return None
    best, score = max(scores.items(), key=lambda kv: (kv[1], kv[0]))
    return best if score >= 2 else None


def identify(texts: list[str]) -> Identity:
    """Brand, model and category from the texts of a manual's pages in order."""
    model = guess_model(texts)
    return Identity(brand=guess_brand(texts, model), model=model, category=guess_category(texts))
