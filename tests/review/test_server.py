"""mage_cli.review.server through Flask's test client: the token, the panels, each action, and errors."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from mage_cli.review.server import PANELS, create_app
from mage_cli.review.session import ReviewSession
from tests.review.drafts import write_tiny_draft

TOKEN = "t0ken"


@pytest.fixture
def client(tmp_path: Path) -> Any:
    session = ReviewSession(write_tiny_draft(tmp_path / "manual"), by="ann")
    app = create_app(session, TOKEN)
    app.testing = True
    client = app.test_client()
    client.session_under_review = session
    return client


def post(client: Any, op: str, **body: Any) -> tuple[int, dict[str, Any]]:
    response = client.post(f"/api/{op}", json=body, headers={"X-Review-Token": TOKEN})
    return response.status_code, response.get_json()


def test_every_request_needs_the_token(client: Any) -> None:
    assert client.get("/").status_code == 403
    assert client.get("/?token=wrong").status_code == 403
    assert client.get("/static/review.js").status_code == 403
    assert client.post("/api/accept", json={"key": "parts/door"}).status_code == 403
    assert client.get(f"/static/review.js?token={TOKEN}").status_code == 200


def test_the_page_shows_the_first_proposal_with_its_evidence(client: Any) -> None:
    html = client.get(f"/?token={TOKEN}").get_data(as_text=True)
    assert '<mark id="evidence-mark">1 oven door</mark>' in html
    assert f'src="/page/2.png?token={TOKEN}"' in html and 'data-part="door"' in html
    for heading in ("Parts", "Variables", "Logic", "Document and pages", "Try it", "Validation"):
        assert heading in html
    image = client.get(f"/page/2.png?token={TOKEN}")
    assert image.status_code == 200 and image.mimetype == "image/png"
    assert client.get(f"/page/9.png?token={TOKEN}").status_code == 404


def test_actions_change_the_draft_and_answer_with_every_panel(client: Any) -> None:
    status, answer = post(client, "accept", key="parts/door", view={"key": "parts/door", "page": 2})
    assert status == 200 and answer["ok"] and answer["message"] == "accepted oven door (door)"
    assert set(answer["panels"]) == set(PANELS) and answer["view"] == {"key": "parts/door", "page": 2}
    status, answer = post(client, "edit", key="parts/timer", name="timer knob", kind="knob", aliases="timer\n", states="")
    assert answer["ok"] and client.session_under_review.data["parts"][1]["aliases"] == ["timer"]
    status, answer = post(client, "reject", key="parts/light")
    assert answer["ok"] and "light switch" not in answer["panels"]["proposals"]
    status, answer = post(client, "box", part="door", page=2, box=[0.1, 0.2, 0.6, 0.6], view={"key": "parts/door"})
    assert answer["ok"] and 'class="box selected"' in answer["panels"]["evidence"]
    status, answer = post(client, "add_part", name="fan", kind="button", page="3")
    assert answer["ok"] and answer["view"]["key"] == "parts/fan"
    status, answer = post(client, "add", target="logic/rules", yaml="id: r2\nwhen: {door: open}\nset: {status: idle}\n")
    assert answer["ok"] and answer["message"] == "added to logic/rules" and "rule r2" in answer["panels"]["proposals"]
    status, answer = post(client, "undo")
    assert answer["message"] == "undid add"
    assert len(client.session_under_review.history.read_text().splitlines()) == 1 + 5


def test_a_refused_action_is_a_400_with_the_one_line_message(client: Any) -> None:
    status, answer = post(client, "edit", key="parts/door", name="door", kind="portal")
    assert status == 400 and not answer["ok"] and "'portal' is not a part kind" in answer["message"]
    assert "fix:" in answer["message"] and set(answer["panels"]) == set(PANELS)
    status, answer = post(client, "box", part="", page=2, box=[0, 0, 1, 1])
    assert status == 400 and "no part selected" in answer["message"]
    assert client.post("/api/nonsense", json={}, headers={"X-Review-Token": TOKEN}).status_code == 404


def test_try_it_and_save(client: Any) -> None:
    status, answer = post(client, "try_apply", action="open(oven door)")
    assert answer["message"] == "open(oven door): door=open" and "close(oven door)" in answer["panels"]["tryit"]
    post(client, "try_reset")
    status, answer = post(client, "try_plan", goal="status=running")
    assert answer["message"] == "plan: plan (2 step(s) from the current state)" and "press(start button, 1)" in answer["panels"]["tryit"]
    status, answer = post(client, "save")
    assert answer["ok"] and "still a draft" in answer["message"]
    for layer in ("parts", "variables", "logic", "pages"):
        post(client, "accept_layer", layer=layer)
    post(client, "reject", key="parts/light")
    status, answer = post(client, "save")
    assert answer["ok"] and "still a draft" in answer["message"] and "split" in answer["message"]
    post(client, "meta", split="train")
    status, answer = post(client, "save")
    assert answer["ok"] and answer["message"].startswith("saved the verified HAG")
    assert "draft" not in yaml.safe_load(client.session_under_review.out.read_text())


def test_an_unexpected_error_is_answered_in_json(client: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    client.application.testing = False  # as served: the error handler answers instead of raising
    client.application.config["PROPAGATE_EXCEPTIONS"] = False

    def broken(*keys: str) -> None:
        raise RuntimeError("boom")

    monkeypatch.setattr(client.session_under_review.review, "accept", broken)
    status, answer = post(client, "accept", key="parts/door")
    assert status == 500 and not answer["ok"] and answer["message"].startswith("internal error: RuntimeError: boom")
    assert client.get("/").status_code == 403  # HTTP errors keep their own answer
