"""mage_cli.review.session: loading a draft with its pages, the history beside the output, resuming, saving."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from mage_cli.errors import HagError, ReviewError
from mage_cli.hag.io import load_hag
from mage_cli.review.session import ReviewSession
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import shortest_plan
from tests.review.drafts import write_tiny_draft
from tests.review.test_model import finish


@pytest.fixture
def draft(tmp_path: Path) -> Path:
    return write_tiny_draft(tmp_path / "manual")


def test_a_session_writes_its_history_after_every_change(draft: Path) -> None:
    session = ReviewSession(draft, by="ann")
    assert session.out == draft.with_name("verified.yaml") and session.history.name == "verified.yaml.history.jsonl"
    session.review.accept("parts/door")
    session.record()
    lines = [json.loads(line) for line in session.history.read_text().splitlines()]
    assert lines[0]["mage_review_history"] == 1 and lines[0]["draft"] == str(draft)
    assert lines[1:] == [{"op": "accept", "keys": ["parts/door"], "by": "ann"}]
    session.undo()
    assert len(session.history.read_text().splitlines()) == 1


def test_a_new_session_resumes_the_history(draft: Path) -> None:
    first = ReviewSession(draft, by="ann")
    first.change({"op": "reject", "key": "parts/light", "by": "ann"})
    first.change({"op": "meta", "split": "train", "by": "ann"})
    again = ReviewSession(draft, by="bob")
    assert again.resumed == 2 and again.data == first.data and again.unsaved
    fresh = ReviewSession(draft, by="bob", fresh=True)
    assert fresh.resumed == 0 and fresh.data == yaml.safe_load(draft.read_text())


def test_a_history_of_another_draft_is_refused_with_the_fix(draft: Path) -> None:
    session = ReviewSession(draft, by="ann")
    session.change({"op": "accept", "keys": ["parts/door"], "by": "ann"})
    draft.write_text(draft.read_text().replace("Testco", "Testco2"))
    with pytest.raises(ReviewError, match="another version of the draft") as err:
        ReviewSession(draft, by="ann")
    assert "--fresh" in err.value.fix
    session.history.write_text("not json\n")
    with pytest.raises(ReviewError, match="cannot be read"):
        ReviewSession(draft, by="ann")


def test_save_writes_a_finished_hag_that_loads_and_plans(draft: Path, tmp_path: Path) -> None:
    out = tmp_path / "elsewhere" / "oven.yaml"
    session = ReviewSession(draft, by="ann", out=out)
    finish(session.review)
    session.review.set_box("door", 2, [0.1, 0.2, 0.6, 0.6])
    saved = session.save()
    assert saved.finished and saved.path == out and not session.unsaved
    hag = load_hag(out)  # validated, and no longer a draft
    assert hag.pages[1]["file"] == "../manual/pages/page-02.png"  # the page files are found from the new folder
    assert (out.parent / hag.pages[1]["file"]).is_file()
    assert hag.parts[0].boxes["page-02"]["image"] == "../manual/pages/page-02.png"
    sim = Simulator(hag)
    assert shortest_plan(sim, sim.initial_state(), dict([sim.resolve_condition("door=open")]))
    assert all(p["provenance"]["status"] == "verified" for p in yaml.safe_load(out.read_text())["parts"])


def test_save_keeps_a_draft_and_says_why(draft: Path) -> None:
    session = ReviewSession(draft, by="ann")
    session.review.accept("parts/door")
    saved = session.save()
    assert not saved.finished and "still proposed" in saved.summary()
    written = yaml.safe_load(session.out.read_text())
    assert written["draft"]["stage"] == "annotated" and written["parts"][0]["provenance"]["status"] == "verified"


def test_save_refuses_a_document_that_fails_validation(draft: Path) -> None:
    session = ReviewSession(draft, by="ann")
    session.review.reject("parts/timer")  # the program's duration reads it
    with pytest.raises(ReviewError, match="not saved: ") as err:
        session.save()
    assert "timer" in err.value.message and not session.out.exists()


def test_the_output_may_not_be_the_draft(draft: Path) -> None:
    with pytest.raises(ReviewError, match="the draft itself"):
        ReviewSession(draft, by="ann", out=draft)


@pytest.mark.parametrize("breakage,message", [
    ("missing", "no such file"),
    ("not_yaml", "YAML syntax error"),
    ("a_list", "top level is a list"),
    ("invalid", "is not one of"),
    ("no_image", "page 2's image pages/page-02.png is missing"),
])
def test_a_bad_draft_is_one_error_naming_the_file(draft: Path, breakage: str, message: str) -> None:
    if breakage == "missing":
        draft.unlink()
    elif breakage == "not_yaml":
        draft.write_text("parts: [unclosed\n")
    elif breakage == "a_list":
        draft.write_text("- 1\n- 2\n")
    elif breakage == "invalid":
        draft.write_text(draft.read_text().replace("kind: door", "kind: portal"))
    else:
        (draft.parent / "pages" / "page-02.png").unlink()
    with pytest.raises(HagError, match=message) as err:
        ReviewSession(draft, by="ann")
    assert str(draft) in err.value.one_line() and err.value.fix and "\n" not in err.value.one_line()
