"""mage_cli.review: the items of a draft, accept / edit / reject / add / box / undo, and what a save writes."""

from __future__ import annotations

import copy

import pytest

from mage_cli.errors import ReviewError
from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.validate import check_hag
from mage_cli.review.address import key_of, path_of
from mage_cli.review.items import items
from mage_cli.review.model import Review
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import shortest_plan
from tests.review.drafts import tiny_draft


@pytest.fixture
def review() -> Review:
    return Review(tiny_draft(), by="ann")


def finish(review: Review) -> None:
    """What a reviewer of the tiny draft does to finish it."""
    review.reject("parts/light")
    for layer in ("parts", "variables", "logic", "pages"):
        review.accept_layer(layer)
    review.set_meta(split="train")


def test_every_item_with_provenance_is_listed_by_layer(review: Review) -> None:
    found = {it.key: it for it in review.items()}
    assert list(found) == ["parts/door", "parts/timer", "parts/start", "parts/light", "variables/status",
                           "logic/rules/door_stops", "document", "pages/#0", "pages/#1", "pages/#2"]
    door = found["parts/door"]
    assert (door.layer, door.title, door.status, door.page, door.quote) == ("parts", "oven door (door)", "proposed", 2, "1 oven door")
    assert found["logic/rules/door_stops"].layer == "logic" and not found["document"].removable


def test_edges_and_nodes_with_provenance_are_items_of_the_state_layer() -> None:
    draft = tiny_draft()
    draft["parts"][0]["states"]["edges"][1]["provenance"] = {"status": "proposed", "by": "states-stage"}
    [edge] = [it for it in items(draft) if it.layer == "states"]
    assert edge.key == "parts/door/states/edges/#1" and edge.title == "oven door: open -> closed by close"
    assert edge.part == "door" and edge.page == 2  # its evidence: the part's page
    assert path_of(draft, edge.key) == ("parts", 0, "states", "edges", 1) and key_of(draft, edge.path) == edge.key


def test_accept_marks_verified_by_the_reviewer_and_keeps_the_evidence(review: Review) -> None:
    review.accept("parts/door")
    prov = review.data["parts"][0]["provenance"]
    assert prov == {"page": 2, "status": "verified", "by": "ann", "span": [6, 17], "quote": "1 oven door"}
    assert review.draft["parts"][0]["provenance"]["status"] == "proposed"  # the loaded draft is left as it was


def test_reject_removes_and_ids_keep_the_other_keys(review: Review) -> None:
    review.reject("parts/timer")
    assert [p["id"] for p in review.data["parts"]] == ["door", "start", "light"]
    review.accept("parts/start")  # still found by its id after the list shifted
    assert review.data["parts"][1]["provenance"]["status"] == "verified"
    with pytest.raises(ReviewError, match="no item 'parts/timer'"):
        review.accept("parts/timer")
    with pytest.raises(ReviewError, match="document cannot be rejected"):
        review.reject("document")


def test_edit_part_fields_and_states_as_yaml(review: Review) -> None:
    review.edit_part("parts/timer", name="timer dial", kind="dial", aliases=["timer", " timer "],
                     states="type: continuous\nunit: min\ninitial: t0\nnodes:\n- {id: t0, label: 0min, value: 0, angle: 0}\n"
                            "- {id: t5, label: 5min, value: 5, angle: 30}\nedges:\n"
                            "- {from: t0, to: t5, action: rotate, direction: clockwise, angle: 30}\n"
                            "- {from: t5, to: t0, action: rotate, direction: counterclockwise, angle: 30}\n")
    part = review.data["parts"][1]
    assert list(part)[:4] == ["id", "name", "aliases", "kind"] and part["aliases"] == ["timer"]
    assert (part["name"], part["kind"], len(part["states"]["nodes"])) == ("timer dial", "dial", 2)
    assert part["provenance"]["status"] == "verified" and part["provenance"]["quote"] == "2 timer knob"
    assert check_hag(review.data) == []


def test_bad_edits_are_refused_and_change_nothing(review: Review) -> None:
    before = copy.deepcopy(review.data)
    with pytest.raises(ReviewError, match="not a part kind"):
        review.edit_part("parts/door", name="door", kind="portal")
    with pytest.raises(ReviewError, match="YAML syntax error"):
        review.edit_part("parts/door", name="door", kind="door", states="type: [binary")
    with pytest.raises(ReviewError, match="not a mapping"):
        review.edit_yaml("variables/status", "- just a list")
    with pytest.raises(ReviewError, match="needs a name"):
        review.edit_part("parts/door", name="  ", kind="door")
    assert review.data == before and review.changes == []


def test_edit_any_item_as_yaml(review: Review) -> None:
    review.edit_yaml("variables/status", "id: status\nname: status\ntype: enum\nvalues: [idle, running, finished]\ninitial: idle\n")
    var = review.data["variables"][0]
    assert var["provenance"] == {"page": 3, "status": "verified", "by": "ann"}


def test_add_part_gets_an_id_a_page_and_default_states(review: Review) -> None:
    ident = review.add_part("Oven light", "button", page=2)
    assert ident == "oven_light"
    part = review.data["parts"][-1]
    assert part == {"id": "oven_light", "name": "Oven light", "kind": "button", "pages": [2],
                    "states": {"type": "momentary"}, "provenance": {"page": 2, "status": "verified", "by": "ann"}}
    assert review.add_part("oven light", "knob") == "oven_light_2"
    with pytest.raises(ReviewError, match="no page 9"):
        review.add_part("fan", "button", page=9)


def test_a_box_is_stored_under_the_page_image_in_fractions(review: Review) -> None:
    review.set_box("door", 2, [0.1, 0.2, 0.55557, 0.6])
    assert review.data["parts"][0]["boxes"] == {"page-02": {
        "box": [0.1, 0.2, 0.5556, 0.6], "image": "pages/page-02.png",
        "provenance": {"page": 2, "status": "verified", "by": "ann"}}}
    assert check_hag(review.data) == []
    with pytest.raises(ReviewError, match="empty"):
        review.set_box("door", 2, [0.1, 0.2, 0.1, 0.6])
    with pytest.raises(ReviewError, match="no part 'nope'"):
        review.set_box("nope", 2, [0.1, 0.2, 0.3, 0.6])


def test_undo_takes_back_one_change_at_a_time(review: Review) -> None:
    review.accept("parts/door")
    review.reject("parts/light")
    assert review.undo()["op"] == "reject"
    assert [p["id"] for p in review.data["parts"]][-1] == "light"
    assert review.undo()["op"] == "accept"
    assert review.data == review.draft
    with pytest.raises(ReviewError, match="nothing to undo"):
        review.undo()


def test_replaying_the_changes_gives_the_same_document(review: Review) -> None:
    finish(review)
    review.add_part("fan", "button", page=3)
    again = Review(tiny_draft(), by="someone else")
    again.replay(review.changes)
    assert again.data == review.data  # each record says who made it


def test_outcome_stays_a_draft_while_anything_is_proposed(review: Review) -> None:
    result = review.outcome()
    assert not result.finished and "draft" in result.data and result.problems == ()
    assert result.reasons[0] == "10 item(s) still proposed (first: oven door (door))"
    assert any("'split' is a required property" in r for r in result.reasons)


def test_outcome_is_a_finished_hag_that_plans(review: Review) -> None:
    finish(review)
    result = review.outcome()
    assert result.finished and result.reasons == () and "draft" not in result.data
    sim = Simulator(load_hag_dict(result.data))
    goal = dict([sim.resolve_condition("status=running")])
    assert [str(a) for a in shortest_plan(sim, sim.initial_state(), goal)] == [
        "rotate(timer knob, 5min, clockwise 30°)", "press(start button, 1)"]


def test_a_change_that_breaks_validation_is_kept_and_reported(review: Review) -> None:
    review.reject("parts/timer")  # the program's duration reads the timer
    assert review.problems() and any("timer" in p for p in review.problems())
    assert review.outcome().problems  # a save refuses it


def test_a_parts_other_fields_are_edited_as_yaml(review: Review) -> None:
    review.add_part("LED display", "display", page=2, states="type: display")
    assert any("shows" in p for p in review.problems())  # a display must say what it shows
    review.edit_part("parts/led_display", name="LED display", kind="display",
                     other="pages: [2, 3]\nshows: [timer, status]\n")
    part = review.data["parts"][-1]
    assert list(part) == ["id", "name", "kind", "pages", "shows", "states", "provenance"]
    assert review.problems() == ()
    with pytest.raises(ReviewError, match="boxes cannot be set among the other fields"):
        review.edit_part("parts/led_display", name="LED display", kind="display", other="boxes: {}\n")


def test_variables_and_logic_the_draft_missed_are_added_as_yaml(review: Review) -> None:
    review.add("variables", "id: light_on\nname: light on\ntype: enum\nvalues: ['off', 'on']\ninitial: 'off'\n")
    review.add("logic/interlocks", {"id": "door_blocks_start", "when": {"door": "open"}, "blocks": {"parts": ["start"]}})
    review.add("logic/program", {"status": "status", "duration": {"value": "3min"}, "on_finish": {"set": {"status": "finished"}}})
    assert review.data["variables"][-1]["provenance"] == {"status": "verified", "by": "ann"}
    assert review.data["logic"]["interlocks"][0]["provenance"]["status"] == "verified"
    assert "provenance" not in review.data["logic"]["program"]  # the schema has no place for it there
    assert review.problems() == ()
    assert [it.key for it in review.items() if it.layer == "logic"][-1] == "logic/interlocks/door_blocks_start"
    with pytest.raises(ReviewError, match="cannot add to 'parts'"):
        review.add("parts", {"id": "x"})
