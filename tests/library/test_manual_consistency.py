"""The overview page does not contradict itself: the faces its legend gives the controls ('(side)')
agree with its sentence about where the control panel is.

Checked on the page text a reader sees, for instances of every category (all panel styles) and the
example HAGs. Issue 11 found toasters whose legend put every control on the side while the page
said "the control panel is on the front".
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from mage_cli.fileio import read_yaml_with_lines
from mage_cli.library.manual import page_texts
from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.library.variants import build_instance

# What a person operates or reads; doors, lids, trays and drawers are not on a control panel.
CONTROL_KINDS = {"button", "knob", "dial", "switch", "slider", "key", "display", "lever"}
# How the panel sentence names each face (positions on the front all end in "front").
FACE_WORDS = {"top": "on the top of the appliance", "side": "on the side of the appliance",
              "inside": "inside the appliance"}
PANEL_OPENINGS = ("The control panel is", "All controls are grouped", "Most controls are grouped")
LEGEND_LINE = re.compile(r"^(\d+)(?:  | - |\. |: )(.+)$")
SUFFIX = re.compile(r"^(.*) \((\w[\w ]*)\)$")
EXAMPLES = sorted(Path(__file__).resolve().parents[2].glob("examples/hag/*.yaml"))


def legend_faces(text: str) -> dict[str, str]:
    """name -> face, from the numbered legend lines of an overview page ('3. timer knob (side)')."""
    out = {}
    for line in text.splitlines():
        match = LEGEND_LINE.match(line)
        if not match:
            continue
        entry = match.group(2)
        suffix = SUFFIX.match(entry)
        name, face = (suffix.group(1), suffix.group(2)) if suffix else (entry, "front")
        out[name] = face
    return out


def claimed_face(sentence: str) -> str:
    """The face named by the first sentence about the panel."""
    for face, words in FACE_WORDS.items():
        if words in sentence:
            return face
    assert re.search(r"\b(of|on) the front\.$", sentence), f"panel sentence names no face: {sentence!r}"
    return "front"


def check_overview(hag: dict) -> int:
    """Assert the overview's legend and panel sentence agree; return how many pages had a panel sentence."""
    overview = [p["number"] for p in hag["pages"] if p["type"] == "product_overview"]
    texts = page_texts(hag)
    controls = {str(p["name"]) for p in hag["parts"] if p.get("kind") in CONTROL_KINDS}
    checked = 0
    for number in overview:
        text = texts[number - 1]
        faces = legend_faces(text)
        panel = [chunk for chunk in text.split("\n\n") if chunk.startswith(PANEL_OPENINGS)]
        if not panel:
            continue
        checked += 1
        sentences = [s.strip() + "." for s in panel[0].split(".") if s.strip()]
        main = claimed_face(sentences[0])
        on_face = {face: [n for n in controls if faces.get(n) == face] for face in set(faces.values())}
        assert len(on_face.get(main, [])) == max(len(v) for v in on_face.values()), \
            f"{hag['id']}: the panel is said to be {main} but most controls are elsewhere: {faces}"
        for name in controls:
            face = faces[name]
            if face == main:
                continue
            assert not sentences[0].startswith("All controls"), \
                f"{hag['id']}: 'all controls' on the {main}, but the {name} is listed ({face})"
            told = [s for s in sentences[1:] if f"the {name}" in s.lower()]
            want = FACE_WORDS.get(face, f"on the {face}")
            assert told and want in told[0], \
                f"{hag['id']}: the {name} is listed ({face}) but the panel sentence does not say so: {panel[0]!r}"
    return checked


@pytest.mark.parametrize("category", ALL_CATEGORIES)
def test_overview_legend_agrees_with_the_panel_sentence(category: str) -> None:
    for index in range(12):
        for seed in (0, 3):
            check_overview(build_instance(category, index, seed))


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_manuals_agree_too(path: Path) -> None:
    check_overview(read_yaml_with_lines(path)[0])


def test_side_panel_toaster_no_longer_says_front() -> None:
    """The case from the issue: a toaster whose controls are all on the side."""
    side = [h for h in (build_instance("toaster", i) for i in range(12))
            if all(p["layout"]["face"] == "side" for p in h["parts"] if p["kind"] in ("button", "knob", "key"))]
    assert side, "expected side-panel toasters among the first 12"
    for hag in side:
        assert check_overview(hag) == 1
        overview = next(p["number"] for p in hag["pages"] if p["type"] == "product_overview")
        assert "on the front." not in page_texts(hag)[overview - 1]
