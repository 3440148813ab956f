"""mage_cli.annotate.parts: the part layer read from legends, with kinds and evidence."""

from __future__ import annotations

import pytest

from mage_cli.annotate.parts import find_legend, kind_of, part_id, propose_parts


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
