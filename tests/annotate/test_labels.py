"""mage_cli.annotate.labels: controls described key by key and labelled figures, neither with callout numbers
(in the layouts of vendor manuals; the names here are invented)."""

from __future__ import annotations

from mage_cli.annotate.labels import control_names, figure_labels, under_parts_heading
from mage_cli.annotate.parts import propose_parts

PANEL = """CONTROL PANEL
DISPLAY
Time and programme are shown here.
TIMER/CLOCK
Press to set the timer.
Use to set the clock.
SPEED (dial)
Turn the dial to set the speed.
RINSE HOLD
BUTTON
Press this button to keep the water in the tub.
CARE INSTRUCTIONS
When the cycle ends, unload at once.
"""

FIGURE = """Description of parts
Read this page first.
Lid
Be sure to keep the lid closed
during use.
Drain hose (Pump)
Fabric softener
dispenser
Adjust the length
of the legs when needed.
Adjustable feet
"""


def test_controls_described_key_by_key() -> None:
    found = [(name, kind) for name, kind, _ in control_names(PANEL, 4)]
    assert found == [("TIMER/CLOCK", "button"), ("Speed", "dial"), ("Rinse hold button", "button")]
    evidence = next(ev for name, _, ev in control_names(PANEL, 4) if name == "Rinse hold button")
    assert PANEL[evidence.span[0]:evidence.span[1]] == "RINSE HOLD\nBUTTON" and evidence.page == 4


def test_a_figure_labelled_with_bare_names() -> None:
    assert [name for name, _ in figure_labels(FIGURE, 7)] == ["Lid", "Drain hose (Pump)", "Fabric softener dispenser",
                                                              "Adjustable feet"]
    assert list(figure_labels("Lid\nDrain hose\n", 1)) == []  # no parts heading: no figure
    text = "x\nPRODUCT DIAGRAM\n1. Lid\n"
    assert under_parts_heading(text, text.index("1. Lid")) and not under_parts_heading(text, 0)


def test_a_manual_without_numbered_legends_still_gets_its_parts() -> None:
    parts = propose_parts(["Cover page", FIGURE, PANEL], ["cover", "installation", "operating_instructions"])
    names = [p.name for p in parts]
    assert names[:4] == ["Lid", "Drain hose (Pump)", "Fabric softener dispenser", "Adjustable feet"]
    assert names[4:] == ["TIMER/CLOCK", "Speed", "Rinse hold button"]
    assert [p.kind for p in parts[4:]] == ["button", "dial", "button"]
