"""mage_cli.annotate.llm against a loopback endpoint playing recorded answers: what goes to the model, the
repair loop (the real validator's words go back), provenance normalisation, and the one-line failures."""

from __future__ import annotations

import copy
import socket
from typing import Iterator

import pytest
from mage_cli.annotate import llm
from mage_cli.annotate.draft import annotate_collected
from mage_cli.annotate.source import CollectedManual, read_collected
from mage_cli.errors import AnnotateError
from mage_cli.hag.validate import check_hag
from tests.annotate.llm_stub import MODEL, RecordedChat, collected_kettle

BY = f"llm:{MODEL}"


@pytest.fixture(scope="module")
def manual(tmp_path_factory: pytest.TempPathFactory) -> CollectedManual:
    return read_collected(collected_kettle(tmp_path_factory.mktemp("llm") / "kettle"))


@pytest.fixture
def chat(request: pytest.FixtureRequest) -> Iterator[RecordedChat]:
    server = RecordedChat(request.param)
    yield server
    server.close()


def _client(server: RecordedChat, timeout: float = 10.0) -> llm.ChatClient:
    return llm.openai_client(server.url, MODEL, None, timeout, retries=0)


def _text(manual: CollectedManual, page: int) -> str:
    return manual.texts[manual.numbers.index(page)]


@pytest.mark.parametrize("chat", ["good_first_time"], indirect=True)
def test_a_good_answer_is_taken_as_it_is_and_the_prompt_holds_spec_draft_and_pages(manual, chat) -> None:
    result = llm.annotate_with_llm(manual, _client(chat))
    assert result.rounds == 1 and len(chat.requests) == 1 and check_hag(result.draft) == []
    assert result.draft["draft"] == {"stage": "annotated", "by": f"mage-annotate --llm openai:{MODEL}", "rounds": 1,
                                     "lacks": ["boxes"]}
    assert [p["name"] for p in result.draft["parts"]] == ["lid", "jug", "temperature display", "temperature - button",
                                                          "temp + key", "start/stop button"]
    assert result.draft["document"] == manual.draft["document"] and result.draft["pages"] == manual.draft["pages"]
    body = chat.requests[0]["body"]
    assert chat.requests[0]["path"] == "/v1/chat/completions" and body["model"] == MODEL and body["temperature"] == 0
    system, user = body["messages"]
    assert system["role"] == "system" and "YAML" in system["content"]
    content = user["content"]
    assert "HAG draft format" in content and "states.type:" in content and "action: one of press" in content
    assert "quote: 6 - start/stop button" in content  # the offline draft, its starting point
    assert "=== page 6 (product_overview) ===" in content and _text(manual, 6).strip() in content


@pytest.mark.parametrize("chat", ["good_first_time"], indirect=True)
def test_provenance_is_the_models_with_only_quotes_found_in_their_page(manual, chat) -> None:
    result = llm.annotate_with_llm(manual, _client(chat))
    parts = {p["id"]: p for p in result.draft["parts"]}
    lid = parts["lid"]["provenance"]
    assert chat.answer(0).count("span: [0, 13]") == 1  # the model's own span for the lid: wrong
    assert lid["span"] != [0, 13] and _text(manual, 6)[lid["span"][0]:lid["span"][1]] == lid["quote"] == "1 - lid (top)"
    fake = parts["start_stop_button"]["provenance"]
    assert "descale" in chat.answer(0) and "descale" not in _text(manual, 9)  # a quote the page does not hold
    assert fake == {"page": 9, "status": "proposed", "by": BY}  # dropped with its span, never invented
    assert (result.quotes_kept, result.quotes_dropped) == (8, 1)
    logic = result.draft["logic"]
    items = [*result.draft["parts"], *result.draft["variables"], *logic["rules"],
             *(n for p in result.draft["parts"] for n in p["states"].get("nodes", []))]
    for item in items:
        prov = item["provenance"]
        assert prov["status"] == "proposed" and prov["by"] == BY
        if "quote" in prov:
            assert _text(manual, prov["page"])[prov["span"][0]:prov["span"][1]] == prov["quote"]
    assert parts["jug"]["states"]["nodes"][0]["provenance"] == {"page": 7, "status": "proposed", "by": BY}


@pytest.mark.parametrize("chat", ["fenced"], indirect=True)
def test_an_answer_in_a_fence_with_chat_around_it(manual, chat) -> None:
    assert chat.answer(0).startswith("Here is") and "```yaml" in chat.answer(0)
    result = llm.annotate_with_llm(manual, _client(chat))
    assert result.rounds == 1 and check_hag(result.draft) == [] and len(result.draft["parts"]) == 6


@pytest.mark.parametrize(("chat", "said"), [
    ("not_yaml_then_fixed", "is not valid YAML: expected <block end>, but found '<block mapping start>' at line 6"),
    ("duplicate_part_then_fixed", "names the part 'Start/Stop button' twice (parts[5] and parts[6])"),
    ("unknown_initial_then_fixed", "parts[1] (jug).states.initial: initial state 'on_the_base' is not a node of 'jug'"),
], indirect=["chat"])
def test_a_rejected_answer_goes_back_with_its_problem_then_the_fix_is_taken(manual, chat, said: str) -> None:
    heard: list[str] = []
    result = llm.annotate_with_llm(manual, _client(chat), progress=heard.append)
    assert result.rounds == 2 and result.draft["draft"]["rounds"] == 2 and check_hag(result.draft) == []
    assert len(chat.requests) == 2 and len(heard) == 1 and said in heard[0]
    first, second = (r["body"]["messages"] for r in chat.requests)
    assert second[:2] == first and second[2] == {"role": "assistant", "content": chat.answer(0)}
    repair = second[3]
    assert repair["role"] == "user" and repair["content"].startswith("Your answer ") and said in repair["content"]
    assert "Fix: " in repair["content"] and repair["content"].endswith("and nothing else.")


@pytest.mark.parametrize("chat", ["unknown_initial_then_fixed"], indirect=True)
def test_the_repair_message_carries_the_validators_own_words(manual, chat) -> None:
    result = llm.annotate_with_llm(manual, _client(chat))
    broken = copy.deepcopy(result.draft)  # the accepted draft with the first answer's mistake put back
    broken["parts"][1]["states"]["initial"] = "on_the_base"
    [problem] = check_hag(broken)
    assert problem.message == "initial state 'on_the_base' is not a node of 'jug'"
    assert problem.message in chat.requests[1]["body"]["messages"][3]["content"]


@pytest.mark.parametrize("chat", ["broken_every_round"], indirect=True)
def test_broken_every_round_is_one_line_naming_the_folder_the_last_problem_and_the_fix(manual, chat) -> None:
    heard: list[str] = []
    with pytest.raises(AnnotateError) as err:
        llm.annotate_with_llm(manual, _client(chat), repair_rounds=2, progress=heard.append)
    line = err.value.one_line()
    assert len(chat.requests) == 3 and len(heard) == 3 and "\n" not in line
    assert line.startswith(f"{manual.folder}: the model's draft still fails after 2 repair round(s): your answer ")
    assert "initial state 'base' is not a node of 'jug'" in line  # the last answer's problem
    assert "fix: use the offline draft: drop --llm, or raise --repair-rounds" in line
    first_repair, second_repair = (chat.requests[n]["body"]["messages"][2 * n + 1]["content"] for n in (1, 2))
    assert "initial state 'on_the_base' is not a node of 'jug'" in first_repair
    assert "parts[1] (jug).kind: 'jug' is not one of ['door', 'lid'" in second_repair  # schema problems come first


@pytest.mark.parametrize("chat", ["unknown_initial_then_fixed"], indirect=True)
def test_no_repair_rounds_means_one_answer(manual, chat) -> None:
    with pytest.raises(AnnotateError, match=r"after 0 repair round\(s\)"):
        llm.annotate_with_llm(manual, _client(chat), repair_rounds=0)
    assert len(chat.requests) == 1


@pytest.mark.parametrize("chat", ["slow"], indirect=True)
def test_an_answer_slower_than_the_timeout_is_one_line_with_the_url_and_fix(manual, chat) -> None:
    with pytest.raises(AnnotateError) as err:
        llm.annotate_with_llm(manual, _client(chat, timeout=0.3))
    line = err.value.one_line()
    assert f"annotate endpoint {chat.url}/chat/completions failed after 1 attempt(s): timed out" in line
    assert line.startswith(str(manual.folder)) and "fix: raise --llm-timeout" in line


def test_a_closed_port_is_one_line_with_the_url(manual) -> None:
    with socket.socket() as sock:  # a port nothing listens on once closed
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    url = f"http://127.0.0.1:{port}/v1"
    with pytest.raises(AnnotateError) as err:
        llm.annotate_with_llm(manual, llm.openai_client(url, MODEL, None, 2.0, retries=0))
    line = err.value.one_line()
    assert f"{url}/chat/completions failed" in line and "fix: start the server" in line


def test_quotes_are_found_exactly_or_reflowed_never_guessed() -> None:
    text = "Start/stop button - item 6\n\nThe start/stop button is a push\nbutton on the right."
    assert llm.find_quote(text, "item 6") == (20, 26)
    start, end = llm.find_quote(text, "the START/STOP button is a push button") or (0, 0)
    assert text[start:end] == "The start/stop button is a push\nbutton"
    assert llm.find_quote(text, "a push button on the left") is None
    assert llm.find_quote(text, "6") is None  # too short to say where


def test_the_yaml_is_taken_from_a_fence_closed_or_cut_off() -> None:
    assert llm.answer_yaml("Sure:\n```yaml\nparts: []\n```\nDone.") == "parts: []\n"
    assert llm.answer_yaml("```\nparts: [a]\n") == "parts: [a]\n"  # the answer ran out of tokens
    assert llm.answer_yaml("parts: []") == "parts: []"


def test_long_manuals_send_the_telling_pages_first_within_the_budget(manual) -> None:
    everything = llm.select_pages(manual, 10**6)
    assert [n for n, _, _ in everything] == list(manual.numbers)
    chosen = llm.select_pages(manual, 4000)
    kinds = {kind for _, kind, _ in chosen}
    assert "product_overview" in kinds and "cover" not in kinds and "specifications" not in kinds
    assert [n for n, _, _ in chosen] == sorted(n for n, _, _ in chosen)
    cut = llm.MIN_CUT_CHARS + len("\n[... the rest of this page is left out]")
    assert sum(len(t) for _, _, t in chosen) <= 4000 + cut
    messages = llm.build_messages(manual, annotate_collected(manual)[0], 4000)
    assert "left out for length: 1," in messages[1]["content"]
