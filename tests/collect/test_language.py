"""Language of manual pages: function-word profiles, scripts, too little text, and section smoothing."""

from __future__ import annotations

import pytest

from mage_cli.collect.language import (
    LanguageGuess,
    detect_language,
    language_sections,
    page_languages,
)
from mage_cli.library.manual import page_texts
from mage_cli.library.variants import build_instance

# Manual-like paragraphs written for these tests: a safety warning, cleaning advice, a program table
# with numbers and units, the way appliance manuals mix them.
PARAGRAPHS: dict[str, str] = {
    "en": (
        "WARNING: Before cleaning the appliance, switch it off and remove the plug from the socket. "
        "Do not immerse the base in water. Children must not play with the appliance.\n"
        "Programme | Temperature | Duration\nEco | 50°C | 3 h 40 min\nIntensive | 70°C | 2 h 10 min\n"
        "Clean the filter after each use and check that the spray arms can turn freely."
    ),
    "fr": (
        "AVERTISSEMENT : avant de nettoyer l'appareil, éteignez-le et débranchez la fiche de la prise. "
        "Ne plongez jamais la base dans l'eau. Les enfants ne doivent pas jouer avec l'appareil.\n"
        "Programme | Température | Durée\nÉco | 50°C | 3 h 40 min\nIntensif | 70°C | 2 h 10 min\n"
        "Nettoyez le filtre après chaque utilisation et vérifiez que les bras d'aspersion tournent librement."
    ),
    "de": (
        "WARNUNG: Schalten Sie das Gerät vor der Reinigung aus und ziehen Sie den Netzstecker. "
        "Tauchen Sie den Sockel nicht in Wasser. Kinder dürfen nicht mit dem Gerät spielen.\n"
        "Programm | Temperatur | Dauer\nEco | 50°C | 3 Std. 40 min\nIntensiv | 70°C | 2 Std. 10 min\n"
        "Reinigen Sie den Filter nach jeder Benutzung und prüfen Sie, ob sich die Sprüharme frei drehen."
    ),
    "it": (
        "ATTENZIONE: prima di pulire l'apparecchio, spegnerlo e togliere la spina dalla presa. "
        "Non immergere la base nell'acqua. I bambini non devono giocare con l'apparecchio.\n"
        "Programma | Temperatura | Durata\nEco | 50°C | 3 h 40 min\nIntensivo | 70°C | 2 h 10 min\n"
        "Pulire il filtro dopo ogni uso e controllare che i bracci irroratori girino liberamente."
    ),
    "es": (
        "ADVERTENCIA: antes de limpiar el aparato, apáguelo y desenchufe el cable de la toma de corriente. "
        "No sumerja la base en agua. Los niños no deben jugar con el aparato.\n"
        "Programa | Temperatura | Duración\nEco | 50°C | 3 h 40 min\nIntensivo | 70°C | 2 h 10 min\n"
        "Limpie el filtro después de cada uso y compruebe que los brazos aspersores giran sin dificultad."
    ),
    "nl": (
        "WAARSCHUWING: schakel het apparaat uit en trek de stekker uit het stopcontact voordat u het "
        "reinigt. Dompel de voet niet onder in water. Kinderen mogen niet met het apparaat spelen.\n"
        "Programma | Temperatuur | Duur\nEco | 50°C | 3 u 40 min\nIntensief | 70°C | 2 u 10 min\n"
        "Reinig het filter na elk gebruik en controleer of de sproeiarmen vrij kunnen draaien."
    ),
    "pt": (
        "AVISO: antes de limpar o aparelho, desligue-o e retire a ficha da tomada. "
        "Não mergulhe a base em água. As crianças não devem brincar com o aparelho.\n"
        "Programa | Temperatura | Duração\nEco | 50°C | 3 h 40 min\nIntensivo | 70°C | 2 h 10 min\n"
        "Limpe o filtro depois de cada utilização e verifique se os braços aspersores rodam livremente."
    ),
    "sv": (
        "VARNING: stäng av apparaten och dra ut kontakten ur uttaget innan du rengör den. "
        "Sänk inte ner foten i vatten. Barn får inte leka med apparaten.\n"
        "Program | Temperatur | Tid\nEco | 50°C | 3 h 40 min\nIntensiv | 70°C | 2 h 10 min\n"
        "Rengör filtret efter varje användning och kontrollera att spolarmarna kan rotera fritt."
    ),
    "da": (
        "ADVARSEL: sluk for apparatet og tag stikket ud af stikkontakten, før du rengør det. "
        "Nedsænk ikke foden i vand. Børn må ikke lege med apparatet, og det skal altid stå på en "
        "plan flade.\nProgram | Temperatur | Tid\nEco | 50°C | 3 t 40 min\nIntensiv | 70°C | 2 t 10 min\n"
        "Rengør filteret efter hver brug og kontroller, at spulearmene kan dreje frit. Hvis der er "
        "fejl, skal du kontakte service."
    ),
    "no": (
        "ADVARSEL: slå av apparatet og trekk støpselet ut av stikkontakten før du rengjør det. "
        "Senk ikke foten ned i vann. Barn må ikke leke med apparatet, og det skal alltid stå på en "
        "plan flate.\nProgram | Temperatur | Tid\nEco | 50°C | 3 t 40 min\nIntensiv | 70°C | 2 t 10 min\n"
        "Rengjør filteret etter hver bruk og kontroller at spylearmene kan dreie fritt. Hvis det er "
        "feil, må du kontakte service."
    ),
    "fi": (
        "VAROITUS: katkaise laitteesta virta ja irrota pistoke pistorasiasta ennen puhdistusta. "
        "Älä upota jalustaa veteen. Lapset eivät saa leikkiä laitteella, ja se on aina pidettävä "
        "kuivana.\nOhjelma | Lämpötila | Kesto\nEco | 50°C | 3 h 40 min\nTehokas | 70°C | 2 h 10 min\n"
        "Puhdista suodatin jokaisen käytön jälkeen ja tarkista, että suihkuvarret pyörivät vapaasti. "
        "Jos laite ei toimi, ota yhteys huoltoon."
    ),
    "pl": (
        "OSTRZEŻENIE: przed czyszczeniem urządzenia należy je wyłączyć i wyjąć wtyczkę z gniazdka. "
        "Nie zanurzać podstawy w wodzie. Dzieci nie mogą bawić się urządzeniem.\n"
        "Program | Temperatura | Czas\nEco | 50°C | 3 h 40 min\nIntensywny | 70°C | 2 h 10 min\n"
        "Po każdym użyciu należy wyczyścić filtr i sprawdzić, czy ramiona spryskujące obracają się swobodnie."
    ),
    "cs": (
        "VAROVÁNÍ: před čištěním spotřebič vypněte a vytáhněte zástrčku ze zásuvky. "
        "Neponořujte podstavec do vody. Děti si se spotřebičem nesmí hrát.\n"
        "Program | Teplota | Doba\nEco | 50°C | 3 h 40 min\nIntenzivní | 70°C | 2 h 10 min\n"
        "Po každém použití vyčistěte filtr a zkontrolujte, zda se ostřikovací ramena volně otáčejí. "
        "Pokud spotřebič nefunguje, je nutné kontaktovat servis."
    ),
    "hu": (
        "FIGYELMEZTETÉS: a készülék tisztítása előtt kapcsolja ki, és húzza ki a csatlakozót a "
        "konnektorból. Az alapot ne merítse vízbe. A gyermekek nem játszhatnak a készülékkel.\n"
        "Program | Hőmérséklet | Időtartam\nEco | 50°C | 3 óra 40 perc\nIntenzív | 70°C | 2 óra 10 perc\n"
        "Minden használat után tisztítsa meg a szűrőt, és ellenőrizze, hogy a szórókarok szabadon forognak."
    ),
    "ro": (
        "AVERTISMENT: înainte de curățarea aparatului, opriți-l și scoateți ștecărul din priză. "
        "Nu scufundați baza în apă. Copiii nu trebuie să se joace cu aparatul.\n"
        "Program | Temperatură | Durată\nEco | 50°C | 3 h 40 min\nIntensiv | 70°C | 2 h 10 min\n"
        "Curățați filtrul după fiecare utilizare și verificați dacă brațele de pulverizare se rotesc liber."
    ),
    "tr": (
        "UYARI: cihazı temizlemeden önce kapatın ve fişi prizden çekin. Tabanı suya daldırmayın. "
        "Çocuklar cihaz ile oynamamalıdır ve bu cihaz her zaman düz bir yüzeyde kullanılmalıdır.\n"
        "Program | Sıcaklık | Süre\nEco | 50°C | 3 sa 40 dk\nYoğun | 70°C | 2 sa 10 dk\n"
        "Her kullanımdan sonra filtreyi temizleyin ve püskürtme kollarının serbestçe döndüğünü kontrol edin."
    ),
    "ru": (
        "ВНИМАНИЕ: перед чисткой прибора выключите его и выньте вилку из розетки. "
        "Не погружайте основание в воду. Дети не должны играть с прибором.\n"
        "Программа | Температура | Время\nЭко | 50°C | 3 ч 40 мин\n"
        "После каждого использования очистите фильтр и проверьте, что разбрызгиватели вращаются свободно."
    ),
    "uk": (
        "УВАГА: перед чищенням приладу вимкніть його та вийміть вилку з розетки. "
        "Не занурюйте основу у воду. Діти не повинні гратися з приладом.\n"
        "Програма | Температура | Час\nЕко | 50°C | 3 год 40 хв\n"
        "Після кожного використання очистіть фільтр і перевірте, що розпилювачі вільно обертаються."
    ),
    "el": (
        "ΠΡΟΕΙΔΟΠΟΙΗΣΗ: πριν από τον καθαρισμό της συσκευής, απενεργοποιήστε την και αποσυνδέστε το "
        "φις από την πρίζα. Μη βυθίζετε τη βάση σε νερό. Τα παιδιά δεν πρέπει να παίζουν με τη συσκευή."
    ),
    "zh": "警告：清洁本机前，请关闭电源并拔下插头。请勿将底座浸入水中。儿童不得玩耍本机。每次使用后请清洁过滤网。",
    "ja": "警告：お手入れの前に電源を切り、電源プラグをコンセントから抜いてください。本体を水につけないでください。",
    "ko": "경고: 제품을 청소하기 전에 전원을 끄고 콘센트에서 플러그를 뽑으십시오. 본체를 물에 담그지 마십시오.",
    "ar": "تحذير: قبل تنظيف الجهاز، قم بإيقاف تشغيله وافصل القابس من المقبس. لا تغمر القاعدة في الماء.",
    "he": "אזהרה: לפני ניקוי המכשיר יש לכבות אותו ולנתק את התקע מהשקע. אין לטבול את הבסיס במים.",
}


@pytest.mark.parametrize("lang", sorted(PARAGRAPHS))
def test_each_paragraph_is_detected(lang: str) -> None:
    guess = detect_language(PARAGRAPHS[lang])
    assert guess.language == lang, (guess.language, guess.confidence, guess.scores)
    assert 0.0 < guess.confidence <= 1.0


@pytest.mark.parametrize("lang", ["en", "fr", "de", "it", "es", "nl", "pt", "sv", "pl", "cs", "hu", "ro"])
def test_uppercase_heading_style_is_detected(lang: str) -> None:
    # Warnings in capitals are common; case must not matter.
    assert detect_language(PARAGRAPHS[lang].upper()).language == lang


@pytest.mark.parametrize(
    "text",
    [
        "",
        "12 34 56 78",
        "230 V ~ 50 Hz 2100 W 2.5 kg 40°C 600 x 551 x 816 mm",
        "ZDLN5521 SW75V9W ESAM3300 WE-763E",
        "Page 3",
        "A B C D 1 2 3 4",
        "Eco | 50 | 3:40\nAuto | 65 | 2:10\nQuick | 40 | 0:30",
        # A cover with "Instructions" in four languages: no language dominates.
        "Instructions for use\nMode d'emploi\nGebrauchsanweisung\nIstruzioni per l'uso\nESAM3300",
    ],
)
def test_too_little_text_is_undetermined(text: str) -> None:
    guess = detect_language(text)
    assert guess.language is None
    assert guess.confidence < 0.2


def test_units_are_not_words() -> None:
    # "W" (watts) and "V" must not count as Polish/Czech prepositions on a specification page.
    spec = (
        "Rated voltage 220-240 V 50 Hz\nConnected load 2100 W\nWater pressure 0.5-8 bar\n"
        "Power of the heating element 2000 W\nPower in standby 0.5 W\nWeight of the appliance 45 kg"
    )
    assert detect_language(spec).language == "en"


def test_mixed_page_picks_dominant_language() -> None:
    page = PARAGRAPHS["en"] + "\n" + PARAGRAPHS["en"] + "\nMode d'emploi\nGebrauchsanweisung"
    assert detect_language(page).language == "en"


def test_balanced_mix_is_undetermined() -> None:
    page = "\n".join(PARAGRAPHS[lang] for lang in ("en", "fr", "de", "it"))
    guess = detect_language(page)
    assert guess.language is None, guess


def test_generated_english_pages() -> None:
    pages = page_texts(build_instance("dishwasher", 0))
    guesses = [detect_language(text) for text in pages]
    langs = {g.language for g in guesses}
    assert langs <= {"en", None}
    # Nearly every page of a generated manual has enough prose.
    assert sum(g.language == "en" for g in guesses) >= len(pages) - 2


def test_deterministic() -> None:
    assert detect_language(PARAGRAPHS["da"]) == detect_language(PARAGRAPHS["da"])


def _doc(*parts: tuple[str, int]) -> list[str]:
    return [PARAGRAPHS[lang] if lang != "-" else "12 | 34\n56 | 78" for lang, count in parts for _ in range(count)]


def test_page_languages_smooths_sections() -> None:
    pages = _doc(("en", 5), ("-", 1), ("fr", 4), ("-", 1), ("fr", 2), ("de", 3), ("-", 2))
    guesses = page_languages(pages)
    langs = [g.language for g in guesses]
    # Page 6 lies between the English and the French section: it ends the English one; page 11 lies
    # inside the French section; the last two pages end the German one (a document edge).
    assert langs == ["en"] * 6 + ["fr"] * 7 + ["de"] * 5
    for raw, smoothed in zip((detect_language(p) for p in pages), guesses):
        if raw.language is not None:
            assert smoothed == raw  # a confident page is never overridden
        else:
            assert smoothed.confidence <= 0.5


def test_page_languages_leading_and_empty() -> None:
    assert [g.language for g in page_languages(["", "1 2 3", PARAGRAPHS["it"]])] == ["it", "it", "it"]
    assert [g.language for g in page_languages(["", "7"])] == [None, None]
    assert page_languages([]) == []


def test_page_languages_keeps_confident_island() -> None:
    # A single German page between English ones (a safety insert) stays German.
    pages = [PARAGRAPHS["en"], PARAGRAPHS["de"], PARAGRAPHS["en"]]
    assert [g.language for g in page_languages(pages)] == ["en", "de", "en"]


def test_language_sections() -> None:
    guesses = [
        LanguageGuess("en", 0.9),
        LanguageGuess("en", 0.9),
        LanguageGuess(None, 0.0),
        LanguageGuess("fr", 0.8),
    ]
    assert language_sections(guesses) == {"en": [1, 2], "und": [3], "fr": [4]}
    assert language_sections([]) == {}
