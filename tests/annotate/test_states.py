"""mage_cli.annotate.sections and .states: a part's section, and its settings and moves read from it."""

from __future__ import annotations

import pytest

from mage_cli.annotate.sections import Section, fold, part_sections
from mage_cli.annotate.states import propose_states, split_list


def _section(text: str, page: int = 3) -> Section:
    return Section("x", page, 0, len(text), fold(text), text)


def test_sections_run_from_a_part_heading_to_the_next_heading_across_a_page_break() -> None:
    pages = ["How to use\n1. Door\nOpen the door. Close the\n", "How to use\ndoor gently.\n2 Timer knob\nTurn it.\nCleaning\nWipe.\n"]
    found = part_sections(pages, ["operating_instructions"] * 2, [6, 7], [("door", "door"), ("timer knob", "timer")])
    assert [(s.page, s.text.strip()) for s in found["door"]] == [(6, "1. Door Open the door. Close the"), (7, "door gently.")]
    assert [s.text.strip() for s in found["timer"]] == ["2 Timer knob Turn it."]  # 'Cleaning' ends it
    first = found["door"][0]
    assert pages[0][first.start:first.end].replace("\n", " ") == first.text  # spans are the page's


def test_list_splitting_keeps_an_items_own_and() -> None:
    assert split_list("off, top and bottom heat, grill and defrost") == ["off", "top and bottom heat", "grill", "defrost"]
    assert split_list("Eco, then Quick, then Intensive") == ["Eco", "Quick", "Intensive"]
    assert split_list("1.5 lb or 2 lb") == ["1.5 lb", "2 lb"]


def test_a_button_that_cycles_and_wraps() -> None:
    text = ("The Programme button selects the programme. Press it repeatedly to step through the settings in this "
            "order: Eco, Quick, Intensive, and then back to Eco. The default setting is Quick.")
    graph = propose_states("button", [_section(text)]).graph
    assert [n["label"] for n in graph["nodes"]] == ["Eco", "Quick", "Intensive"] and graph["initial"] == "quick"
    assert [(e["from"], e["to"], e["action"]) for e in graph["edges"]] == [
        ("eco", "quick", "press"), ("quick", "intensive", "press"), ("intensive", "eco", "press")]


def test_a_dial_with_clicks_and_end_stops() -> None:
    text = ("The temperature dial sets the oven temperature from 50 to 250 °C. The scale reads 50°C, 150°C and "
            "250°C. Turn the dial anticlockwise to increase the temperature. Each click is 30 degrees.\nIt starts at 50°C.")
    graph = propose_states("dial", [_section(text)]).graph
    assert graph["type"] == "continuous" and graph["unit"] == "°C"
    assert [n["value"] for n in graph["nodes"]] == [50, 150, 250]
    up = [e for e in graph["edges"] if e["direction"] == "counterclockwise"]
    assert [(e["from"], e["to"], e["angle"]) for e in up] == [("50_c", "150_c", 30), ("150_c", "250_c", 30)]
    assert len(graph["edges"]) == 4  # both ways, no wrap


def test_a_dial_takes_its_angles_from_a_settings_table() -> None:
    text = ("The scale reads 0, 50°C, 100°C and 150°C. Turn the knob clockwise to increase the temperature.\n"
            "Temperature knob Position Value Dial angle Operation 0 0 °C 0° default 50°C 50 °C 20° turn 20° clockwise "
            "100°C 100 °C 45° turn 45° clockwise 150°C 150 °C 70° turn 70° clockwise")
    graph = propose_states("knob", [_section(text)]).graph
    assert [n["angle"] for n in graph["nodes"]] == [0, 20, 45, 70]
    up = [(e["from"], e["to"], e["angle"]) for e in graph["edges"] if e["direction"] == "clockwise"]
    assert up == [("0", "50_c", 20), ("50_c", "100_c", 25), ("100_c", "150_c", 25)]


def test_a_door_opens_and_closes_and_a_lid_that_only_closes() -> None:
    door = propose_states("door", [_section("The door has two positions, closed and open; it is closed when the "
                                            "appliance is delivered. Open the door. Close the door.")]).graph
    assert [(e["from"], e["to"], e["action"]) for e in door["edges"]] == [("closed", "open", "open"), ("open", "closed", "close")]
    lid = propose_states("lid", [_section("It offers 2 settings: closed and open. The default setting is closed. "
                                          "Closing the lid changes it from open to closed.")]).graph
    assert [(e["from"], e["to"], e["action"]) for e in lid["edges"]] == [("open", "closed", "close")]


def test_a_slider_set_directly_and_a_button_without_settings() -> None:
    slider = propose_states("slider", [_section("You can choose between light, medium and dark; medium is selected "
                                                "at first. Slide the switch to the position you want.")]).graph
    assert slider["initial"] == "medium" and {e["action"] for e in slider["edges"]} == {"set"} and len(slider["edges"]) == 6
    assert propose_states("button", [_section("Press the start button to begin.")]).graph == {"type": "momentary"}


@pytest.mark.parametrize("steps", ["Select a programme, close the door and press Start.",
                                   "Choose the programme, then close the door."])
def test_a_list_of_steps_is_not_a_list_of_settings(steps: str) -> None:
    assert propose_states("button", [_section(steps)]).graph == {"type": "momentary"}


def test_a_control_panel_in_capitals_with_options_apart_by_spaces() -> None:
    page = ("CONTROL PANEL\nPOWER BUTTON Press this button once to turn the power on.\nWATER SUPPLY\nBUTTON\n"
            "Press this button repeatedly to cycle through the water options:\nCold  Cold & Hot  Hot  Cold\n")
    found = part_sections([page], ["operating_instructions"], [11], [("power button", "power"),
                                                                    ("water supply button", "water")])
    assert set(found) == {"power", "water"} and found["power"][0].text.startswith("POWER BUTTON Press")
    graph = propose_states("button", found["water"]).graph
    assert [n["label"] for n in graph["nodes"]] == ["Cold", "Cold & Hot", "Hot"]
    assert [(e["from"], e["to"]) for e in graph["edges"]] == [("cold", "cold_hot"), ("cold_hot", "hot"), ("hot", "cold")]


def test_options_apart_by_arrow_glyphs() -> None:
    raw = "Press this button to toggle between the options:\n30 Min \uf0d2 15 Min \uf0d2 Off \uf0d2 30 Min\n"
    graph = propose_states("button", [Section("x", 12, 0, len(raw), fold(raw), raw)]).graph
    assert [n["label"] for n in graph["nodes"]] == ["30 Min", "15 Min", "Off"] and len(graph["edges"]) == 3


def test_a_time_scale_in_mixed_units_is_read_in_one_unit() -> None:
    text = ("The timer dial sets the toasting time. The positions are marked 0min, 30s, 1min, 1min30s and 2min. "
            "Turn the dial clockwise to increase the time.\nIt starts at 0min.")
    graph = propose_states("dial", [_section(text)]).graph
    assert graph["unit"] == "min"
    assert [n["value"] for n in graph["nodes"]] == [0, 0.5, 1, 1.5, 2]
