"""Near-duplicate manuals: MinHash of the text, language-independent tokens, and the index."""

from __future__ import annotations

import hashlib

import pytest

from mage_cli.collect.dedup import (
    EDITION_THRESHOLD,
    NEAR_DUPLICATE_THRESHOLD,
    NUM_PERM,
    DupMatch,
    Fingerprint,
    NearDuplicateIndex,
    codes_overlap,
    edition_similarity,
    fingerprint,
    model_codes,
    number_tokens,
    text_similarity,
)
from mage_cli.library.manual import page_texts
from mage_cli.library.variants import build_instance

# A small kettle manual written for these tests, in English and in German and French editions with
# the same numbers and model code (the translations are the tests' own).
KETTLE_EN = [
    "Cordless kettle\nModel KT-2045X\nInstructions for use\nRead these instructions before first use.",
    "Safety\n- Connect the kettle only to 220-240 V ~ 50 Hz.\n- Do not fill above the MAX mark (1.7 l) "
    "or below the MIN mark (0.5 l).\n- The base must not get wet. Keep children away from the kettle.\n"
    "Power 2200 W. Weight 1.2 kg. Cable length 75 cm.",
    "Cleaning\nDescale every 4 weeks with 0.5 l of water and 2 spoons of vinegar. Boil, wait 30 min, "
    "rinse 3 times.\nKeep-warm setting | 40°C | 60°C | 80°C | 100°C\nFault E1: dry boil. Fault E2: "
    "sensor.\nKT-2045X 3",
]
KETTLE_DE = [
    "Kabelloser Wasserkocher\nModell KT-2045X\nGebrauchsanweisung\nLesen Sie diese Anleitung vor dem "
    "ersten Gebrauch.",
    "Sicherheit\n- Schließen Sie den Wasserkocher nur an 220-240 V ~ 50 Hz an.\n- Nicht über die "
    "MAX-Markierung (1,7 l) oder unter die MIN-Markierung (0,5 l) füllen.\n- Der Sockel darf nicht nass "
    "werden. Halten Sie Kinder vom Gerät fern.\nLeistung 2200 W. Gewicht 1,2 kg. Kabellänge 75 cm.",
    "Reinigung\nAlle 4 Wochen mit 0,5 l Wasser und 2 Löffeln Essig entkalken. Aufkochen, 30 min warten, "
    "3 Mal ausspülen.\nWarmhaltestufe | 40°C | 60°C | 80°C | 100°C\nFehler E1: Trockengehschutz. "
    "Fehler E2: Sensor.\nKT-2045X 3",
]
KETTLE_FR = [
    "Bouilloire sans fil\nModèle KT-2045X\nMode d'emploi\nLisez ces instructions avant la première "
    "utilisation.",
    "Sécurité\n- Branchez la bouilloire uniquement sur 220-240 V ~ 50 Hz.\n- Ne remplissez pas au-dessus "
    "du repère MAX (1,7 l) ni en dessous du repère MIN (0,5 l).\n- Le socle ne doit pas être mouillé. "
    "Tenez les enfants éloignés.\nPuissance 2200 W. Poids 1,2 kg. Longueur du cordon 75 cm.",
    "Nettoyage\nDétartrez toutes les 4 semaines avec 0,5 l d'eau et 2 cuillères de vinaigre. Faites "
    "bouillir, attendez 30 min, rincez 3 fois.\nMaintien au chaud | 40°C | 60°C | 80°C | 100°C\n"
    "Erreur E1 : chauffe à sec. Erreur E2 : capteur.\nKT-2045X 3",
]


def _edited(pages: list[str]) -> list[str]:
    """The same manual re-uploaded: two lines reworded, one line removed, one line added."""
    out = []
    for n, page in enumerate(pages):
        lines = page.split("\n")
        if n == 1 and len(lines) > 3:
            lines[2] = lines[2].replace("the", "this", 1) + " (revised)"
            del lines[3]
        if n == len(pages) // 2 and lines:
            lines[0] = lines[0].upper()
            lines.append("Printed in 2024, revision B.")
        out.append("\n".join(lines))
    return out


def _manual(category: str, index: int) -> list[str]:
    return page_texts(build_instance(category, index))


def test_fingerprint_deterministic() -> None:
    pages = _manual("dishwasher", 0)
    a, b = fingerprint(pages), fingerprint(list(pages))
    assert a == b
    assert a.signature_bytes() == b.signature_bytes()
    assert len(a.text_signature) == NUM_PERM
    assert a.page_count == len(pages)
    assert a.as_json()["model_codes"] == list(a.model_codes)
    # Normalised: case and punctuation do not change the signature.
    assert fingerprint(["one two three four five six"]).text_signature == fingerprint(
        ["ONE two, three; four five six!"]
    ).text_signature
    # Pinned: a change to the hashing would silently split a stored index from new fingerprints.
    pinned = fingerprint(["Press the on/off button. Set 40 °C, 230 V.", "Model KT-2045X page 2"])
    assert hashlib.blake2b(pinned.signature_bytes(), digest_size=8).hexdigest() == "7a0f137f7428b396"


def test_number_tokens_are_language_independent() -> None:
    assert number_tokens("230 V ~ 50 Hz, 2.5 kg, 40°C, 1,200 rpm, 0.50 W") == [
        "230V", "50Hz", "2.5kg", "40°C", "1200rpm", "0.5W",
    ]
    assert number_tokens("230 V ~ 50 Hz, 2,5 kg, 40 °C, 1.200 U/min, 0,50 W") == [
        "230V", "50Hz", "2.5kg", "40°C", "1200rpm", "0.5W",
    ]
    assert number_tokens("step 3 of 12") == ["3", "12"]


def test_model_codes() -> None:
    text = "Model ZDLN5521, washer SW75V9W, WE-763E, meets EN 60436 and EN60335; 2100W 50HZ 230V A12"
    assert model_codes(text) == {"ZDLN5521", "SW75V9W", "WE763E"}


def test_edited_manual_is_near_duplicate() -> None:
    pages = _manual("dishwasher", 0)
    index = NearDuplicateIndex()
    index.add("dishwasher-0", fingerprint(pages), "en")
    found = index.match(fingerprint(_edited(pages)), "en")
    assert found is not None
    assert found.kind == "near_duplicate" and found.doc_id == "dishwasher-0"
    assert found.similarity >= NEAR_DUPLICATE_THRESHOLD


@pytest.mark.parametrize("category", ["dishwasher", "washing_machine", "microwave", "kettle", "ice_maker"])
def test_same_category_instances_are_not_duplicates(category: str) -> None:
    # Instances of one category share the template text; the thresholds must separate them.
    a, b = fingerprint(_manual(category, 0)), fingerprint(_manual(category, 1))
    assert text_similarity(a, b) < NEAR_DUPLICATE_THRESHOLD - 0.2
    assert codes_overlap(a, b) == 0.0
    assert edition_similarity(a, b) < EDITION_THRESHOLD
    index = NearDuplicateIndex()
    index.add("first", a, "en")
    assert index.match(b, "en") is None
    assert index.match(b, "de") is None
    edited = fingerprint(_edited(_manual(category, 0)))
    assert text_similarity(a, edited) >= NEAR_DUPLICATE_THRESHOLD + 0.05


@pytest.mark.parametrize("edition", [KETTLE_DE, KETTLE_FR])
def test_translated_edition_is_language_edition(edition: list[str]) -> None:
    index = NearDuplicateIndex()
    index.add("kettle-en", fingerprint(KETTLE_EN), "en")
    found = index.match(fingerprint(edition), "de")
    assert found is not None
    assert found.kind == "language_edition" and found.doc_id == "kettle-en"
    assert found.similarity >= EDITION_THRESHOLD
    # Same language label: an edition match is only across languages.
    assert index.match(fingerprint(edition), "en") is None


def test_other_model_with_same_numbers_is_not_an_edition() -> None:
    other = [page.replace("KT-2045X", "KT-3050Y") for page in KETTLE_DE]
    index = NearDuplicateIndex()
    index.add("kettle-en", fingerprint(KETTLE_EN), "en")
    fp = fingerprint(other)
    assert edition_similarity(fp, fingerprint(KETTLE_EN)) >= EDITION_THRESHOLD  # numbers agree...
    assert index.match(fp, "de") is None  # ...but the model does not


def test_first_added_wins_and_best_match() -> None:
    pages = _manual("kettle", 0)
    fp = fingerprint(pages)
    index = NearDuplicateIndex()
    index.add("a", fp, "en")
    index.add("b", fp, "en")  # the caller would not, but ties must still go to the first
    assert index.match(fp, "en") == DupMatch("a", 1.0, "near_duplicate")
    with pytest.raises(ValueError):
        index.add("a", fp, "en")
    assert len(index) == 2


def test_near_duplicate_beats_edition() -> None:
    index = NearDuplicateIndex()
    index.add("de", fingerprint(KETTLE_DE), "de")
    index.add("en", fingerprint(KETTLE_EN), "en")
    # A tiny manual: one added line is a small change (heavier edits move most of its few shingles).
    reupload = KETTLE_EN[:-1] + [KETTLE_EN[-1] + "\nPrinted in 2024."]
    found = index.match(fingerprint(reupload), "en")
    assert found is not None and found.doc_id == "en" and found.kind == "near_duplicate"


def test_empty_documents_never_match() -> None:
    empty = fingerprint(["", "  "])
    assert empty.text_signature == () and empty.numbers == ()
    assert isinstance(empty, Fingerprint)
    index = NearDuplicateIndex()
    index.add("empty", empty, None)
    assert index.match(fingerprint([""]), None) is None
    assert index.match(fingerprint([""]), "en") is None
    assert text_similarity(empty, empty) == 0.0 and edition_similarity(empty, empty) == 0.0
