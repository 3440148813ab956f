"""mage_cli.annotate.parts: the part layer read from legends, with kinds and evidence."""

from __future__ import annotations

import pytest

from mage_cli.annotate.parts import find_legend, find_legends, is_indicator, kind_of, part_id, propose_parts


@pytest.mark.parametrize("sep", [" ", ": ", ". ", " - ", ") "])
def test_a_numbered_legend_in_each_common_form(sep: str) -> None:
    text = f"Parts\n1\n2\n3\nFig. 1\n1{sep}Lid\n2{sep}Water tank (back)\n3{sep}On/off switch\n4{sep}Drip tray\nPage 5 of 20\n"
    legend = find_legend(text, 5)
    assert [(n, name) for n, name, _ in legend] == [(1, "Lid"), (2, "Water tank"), (3, "On/off switch"), (4, "Drip tray")]
    ev = legend[1][2]
    assert ev.page == 5 and text[ev.span[0]:ev.span[1]].strip() == ev.text and "Water tank" in ev.text


def test_items_run_together_on_one_line_are_split() -> None:
    legend = find_legend("Description\n1 Cup tray 2 Drip tray 3 Steam wand\n4 Selector knob\n", 2)
    assert [name for _, name, _ in legend] == ["Cup tray", "Drip tray", "Steam wand", "Selector knob"]


def test_numbered_sentences_and_short_runs_are_not_legends() -> None:
    steps = "1. Fill the tank with fresh water up to the MAX mark.\n2. Insert the tank.\n3. Press the button.\n"
    assert find_legend(steps, 1) == []  # instructions end with a full stop
    assert find_legend("1 Lid\n2 Tank\nsee page 4\n", 1) == []  # fewer than three items


def test_kinds_from_the_description_then_the_name() -> None:
    assert kind_of("time dial", "rotary dial on the right of the front") == "dial"
    assert kind_of("start button", "push button under the door") == "button"
    assert kind_of("door handle") == "handle"
    assert kind_of("start/pause key") == "button" and kind_of("number 5 key") == "key"
    assert kind_of("rotary speed switch") == "dial" and kind_of("crust setting", "slide control on the top") == "slider"
    assert kind_of("water container") == "other"


def test_ids_are_valid_and_unique() -> None:
    taken: set[str] = set()
    assert [part_id(n, taken) for n in ("On/off button", "on-off button", "3D fan", "-")] == \
        ["on_off_button", "on_off_button_2", "part_3d_fan", "part"]


def test_a_generated_manual_gives_exactly_its_parts() -> None:
    from mage_cli.collect import pagetype as pt
    from mage_cli.library.manual import build_pages
    from mage_cli.library.manual.pdf import manual_pdf
    from mage_cli.library.variants import build_instance

    hag = build_instance("microwave", 100, seed=0)
    pages = pt._pdf_page_inputs(manual_pdf(build_pages(hag), hag))
    parts = propose_parts([p.text for p in pages], [p["type"] for p in hag["pages"]])
    assert [(p.name, p.kind) for p in parts] == [(t["name"], t["kind"]) for t in hag["parts"]]
    overview = next(p["number"] for p in hag["pages"] if p["type"] == "product_overview")
    assert all(p.evidence.page == overview and p.number == i + 1 for i, p in enumerate(parts))
    assert all(p.kind_evidence is not None and p.kind_evidence.page != overview for p in parts)
    assert all(overview in p.pages for p in parts)


def test_letter_keys_no_space_after_the_bracket_and_items_that_go_on_the_next_line() -> None:
    text = ("DESCRIPTION\nA. Cup tray\nB. Steam knob\nC. Frother (Milk\nFrother)\nD. Water tank (removable)\n"
            "Control panel\n1) On/off button\n2) 1 cup and coffee temperature ready light\n3)One cup button\n"
            "4) Coffee quantity selector dial (short, normal or\nlong)\n1\n16 15 14\n")
    legends = find_legends(text, 6)
    assert [[name for _, name, _ in leg] for leg in legends] == [
        ["Cup tray", "Steam knob", "Frother", "Water tank"],
        ["On/off button", "1 cup and coffee temperature ready light", "One cup button", "Coffee quantity selector dial"]]
    frother = legends[0][2][2]
    assert frother.text == "C. Frother (Milk\nFrother)" and text[frother.span[0]:frother.span[1]] == frother.text


def test_every_legend_of_the_overview_pages_and_no_lights() -> None:
    texts = ["Contents\n1 Safety 2\n2 Description 3\n3 Use 5\n",
             "Parts\n1 Lid\n2 Filter basket\n3 Water tank\n",
             "Control panel\n1 Power button\n2 Ready light\n3 Strength dial\n4 Indicators\n",
             "Using\nFill the water tank and put the filter basket in. Press the power button. Turn the strength dial.\n",
             "Features\n1 Aroma Plus system\n2 Frother (Milk Frother)\n3 Eco mode\n", "Use the milk frother for milk.\n"]
    parts = propose_parts(texts, ["cover", "product_overview", "product_overview", "operating_instructions",
                                  "product_overview", "operating_instructions"])
    # a feature list's items are named nowhere else and name no kind of part: only the frother, used on page 6
    assert [p.name for p in parts] == ["Lid", "Filter basket", "Water tank", "Power button", "Strength dial", "Frother"]
    assert [p.kind for p in parts] == ["lid", "other", "other", "button", "dial", "other"]
    assert parts[-1].aliases == ("Milk Frother",) and parts[-1].pages == (5, 6)
    assert parts[3].pages == (3, 4) and parts[3].evidence.page == 3
    assert [p.name for p in propose_parts(texts)] == ["Lid", "Filter basket", "Water tank"]  # untyped: the first
    # legend (the contents list, whose items end in page numbers, is none)
    assert is_indicator("General warning indicator light") and not is_indicator("indicator panel")
