"""text_quality: real manual text in Latin-script languages is usable; glyph-id and symbol garbage is not."""

from __future__ import annotations

import pytest

from mage_cli.collect.pdf import extract_pdf
from mage_cli.collect.textlayer import USABLE_SCORE, text_quality
from tests.collect.docs_fixtures import GARBAGE_LAYER, garbage_text_pdf, library_page_texts

FRENCH = """Consignes de sécurité
- Ne pas ouvrir la porte pendant le programme : de la vapeur très chaude peut s'échapper.
- Température de lavage : 65 °C, durée 2 h 30 min.
Tableau des programmes
Programme | Température | Durée
Éco | 45 °C | 227 min
Intensif | 70 °C | 160 min
Capacité : 13 couverts, poids 42 kg, puissance 1 900 W"""

GERMAN = """Sicherheitshinweise
• Öffnen Sie die Tür nicht während des Programms; heißer Dampf kann austreten.
• Schneidwaren mit der Spitze nach unten einordnen.
Programmübersicht
Programm   Temperatur   Dauer
Eco        45 °C        3 Std 47 min
Intensiv   70 °C        160 min
Füllmenge: 7 kg, Schleuderdrehzahl 1400 U/min, Energieverbrauch 0,85 kWh"""

ITALIAN = "Istruzioni di sicurezza\nNon aprire la porta durante il lavaggio.\nTemperatura: 60 °C, 2 kg, 95 min"
SPANISH = "Instrucciones de seguridad\nNo abra la puerta durante el programa.\nTemperatura: 60 °C, 1,5 kg, 3 h"


def test_library_manual_pages_are_usable() -> None:
    for category in ("dishwasher", "washing_machine", "microwave"):
        for number, text in enumerate(library_page_texts(category), start=1):
            quality = text_quality(text)
            assert quality.usable, (category, number, quality)
            assert quality.score >= USABLE_SCORE


@pytest.mark.parametrize("text", [FRENCH, GERMAN, ITALIAN, SPANISH])
def test_other_languages_with_units_and_tables_are_usable(text: str) -> None:
    quality = text_quality(text)
    assert quality.usable and quality.reason == "ok", quality


def test_numeric_table_page_is_usable() -> None:
    table = "\n".join(f"{p} | {40 + 5 * i} °C | {90 + 7 * i} min | {0.8 + i / 10:.1f} kWh"
                      for i, p in enumerate(["Eco", "Auto", "Quick", "Glass", "Rinse", "Hygiene"]))
    assert text_quality("Programme chart\n" + table).usable


def test_garbage_text_pdf_layer_is_flagged() -> None:
    page = extract_pdf(garbage_text_pdf(), where="garbage.pdf", render=False)[0]
    assert page.text_source == "text_layer" and "/g123" in page.text
    quality = text_quality(page.text)
    assert not quality.usable and quality.reason == "glyph_garbage"
    assert page.text_layer_score == quality.score < USABLE_SCORE


@pytest.mark.parametrize("text,reason", [
    ("", "empty"),
    ("   \n\t ", "empty"),
    ("12", "near_empty"),
    (GARBAGE_LAYER, "glyph_garbage"),
    ("(cid:3)(cid:4)(cid:5)(cid:6) (cid:7)(cid:8) (cid:9)(cid:10) Filter", "glyph_garbage"),
    ("g12g45g9 g3g4g77 g1g2g3 g8g9g10 g11g12", "glyph_garbage"),
    ("\ue010\ue011\ue012\ue013 \ue014\ue015\ue016 \ue017\ue018\ue019\ue01a\ue01b ok", "bad_chars"),
    ("\ufffd\ufffd\ufffd\ufffd \ufffd\ufffd\ufffd\ufffd\ufffd \ufffd\ufffd the", "bad_chars"),
    ("\x01\x02\x03\x04\x05\x06 \x07\x08\x0e\x0f\x10\x11 ab", "bad_chars"),
    ('!"#$ %&\'( )*+, -./0 12 34 !!## ;;::', "few_letters"),
    ("xkcd qwrtp zzkr gfdh bxnm tplk srtz", "not_words"),
    ("tHeRmOsTaT cLeAnInG fIlTeR wAtEr dOoR", "not_words"),
])
def test_faults_have_their_reason(text: str, reason: str) -> None:
    quality = text_quality(text)
    assert not quality.usable
    assert quality.reason == reason, quality
    assert 0.0 <= quality.score <= 1.0
