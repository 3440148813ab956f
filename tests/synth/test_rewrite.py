"""Instruction rewriters: builtin paraphrases keep the meaning; openai talks to a local fake endpoint."""

from __future__ import annotations

import copy
import json
import random
import socket
import threading
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

import pytest

from mage_cli.errors import ResolveError
from mage_cli.synth.rewrite import (BuiltinRewriter, OpenAIRewriter, RewriteError, get_rewriter, missing_values,
                                    parse_answer, preserves_meaning, relative_goal, required_values, rewriters,
                                    setting_pairs)

MICROWAVE: dict[str, Any] = {
    "schema_version": 1, "id": "microwave_00003-t0002", "appliance": "microwave_00003", "category": "microwave",
    "split": "train", "template": "microwave.heat_food",
    "instruction": "Heat the cup of milk for 2min with the power knob at 30% and take it out afterwards.",
    "instruction_template": "{heat} the {object} for {duration}{with_settings} and take it out afterwards.",
    "attributes": {"heat": "heat", "object": "cup of milk", "source": "counter", "location": "turntable",
                   "settings": "the power knob at 30%", "with_settings": " with the power knob at 30%",
                   "duration": "2min"},
}

SEQUENCED: dict[str, Any] = {
    "id": "microwave_00003-t0007", "category": "microwave",
    "instruction": "I want to reheat the bowl of soup: put it on the turntable, cook for 8min with the power knob "
                   "at MedHigh, then put it back on the counter.",
    "instruction_template": "I want to {heat} the {object}: put it on the {location}, cook for {duration}"
                            "{with_settings}, then put it back on the {source}.",
    "attributes": {"heat": "reheat", "object": "bowl of soup", "source": "counter", "location": "turntable",
                   "settings": "the power knob at MedHigh", "with_settings": " with the power knob at MedHigh",
                   "duration": "8min"},
}

TOASTER: dict[str, Any] = {
    "id": "toaster_00001-t0004", "category": "toaster",
    "instruction": "Turn the browning knob up 2 steps.",
    "instruction_template": "Turn the {part} up {steps} steps.",
    "attributes": {"part": "browning knob", "value": "5", "steps": 2},
}

CANNED = "Please warm up the cup of milk for 2min with the power knob at 30%, then take it out."


# ----- the meaning check

def test_meaning_check_accepts_the_original_and_rejects_dropped_values() -> None:
    assert required_values(MICROWAVE) == ["cup of milk", "2min", "30%"]  # the turntable is not mentioned
    assert preserves_meaning(MICROWAVE, MICROWAVE["instruction"])
    assert preserves_meaning(MICROWAVE, "could you WARM the Cup Of Milk for 2min at 30% on the power knob?")
    assert missing_values(MICROWAVE, "Heat the cup of milk for 2 minutes at 30% power.") == ["2min"]
    assert not preserves_meaning(MICROWAVE, "Heat the milk for 2min with the power knob at 30%.")
    assert not preserves_meaning(MICROWAVE, "Heat the cup of milk for 12min with the power knob at 30%.")
    assert not preserves_meaning(MICROWAVE, "")
    assert setting_pairs("the weight key at 2.0 lb and the crust colour button at medium") == [
        ("weight key", "2.0 lb"), ("crust colour button", "medium")]


def test_meaning_check_accepts_step_counts_in_words() -> None:
    assert preserves_meaning(TOASTER, "Turn the browning knob up two steps.")
    assert not preserves_meaning(TOASTER, "Turn the browning knob up a bit.")


# ----- builtin

def test_builtin_gives_varied_phrasings_that_keep_the_meaning() -> None:
    rewriter = get_rewriter("builtin")
    texts = [rewriter.rewrite(copy.deepcopy(MICROWAVE), random.Random(seed)) for seed in range(10)]
    assert len(set(texts)) >= 3
    for text in texts:
        assert preserves_meaning(MICROWAVE, text), text
        assert "power knob" in text
    assert rewriter.rewrite(MICROWAVE, random.Random(7)) == rewriter.rewrite(MICROWAVE, random.Random(7))


def test_builtin_keeps_sequenced_steps_in_order() -> None:
    assert required_values(SEQUENCED) == ["bowl of soup", "8min", "turntable", "counter", "MedHigh"]
    rewriter = BuiltinRewriter()
    for seed in range(20):
        text = rewriter.rewrite(SEQUENCED, random.Random(seed))
        assert preserves_meaning(SEQUENCED, text), text
        assert text.index("turntable") < text.index("8min") < text.index("counter"), text


def test_builtin_works_without_a_template() -> None:
    record = {k: v for k, v in MICROWAVE.items() if k != "instruction_template"}
    texts = {BuiltinRewriter().rewrite(record, random.Random(seed)) for seed in range(10)}
    assert len(texts) >= 3 and all(preserves_meaning(record, t) for t in texts)


def test_builtin_phrases_relative_changes_indirectly() -> None:
    assert relative_goal(TOASTER) == ("make the toast darker", "up")
    rewriter = BuiltinRewriter()
    texts = [rewriter.rewrite(TOASTER, random.Random(seed)) for seed in range(12)]
    assert any("darker" in t for t in texts), texts
    assert all(preserves_meaning(TOASTER, t) and "browning knob" in t for t in texts)
    down = {**TOASTER, "instruction": "Turn the browning knob down 1 step.",
            "instruction_template": "Turn the {part} down {steps} step.",
            "attributes": {"part": "browning knob", "value": "2", "steps": 1}}
    assert any("lighter" in rewriter.rewrite(down, random.Random(seed)) for seed in range(12))
    fan = {"instruction": "Turn the fan speed knob up 1 step.",
           "instruction_template": "Turn the {part} up {steps} step.",
           "attributes": {"part": "fan speed knob", "value": "3", "steps": 1}}
    assert relative_goal(fan) == ("make it run faster", "up")
    assert relative_goal(MICROWAVE) is None  # no `steps`: no indirect goal


def test_builtin_falls_back_when_its_rewrite_would_change_the_meaning(monkeypatch: pytest.MonkeyPatch) -> None:
    rewriter = BuiltinRewriter()
    monkeypatch.setattr(rewriter, "compose", lambda record, rng: "Heat the milk.")
    assert rewriter.rewrite(MICROWAVE, random.Random(0)) == MICROWAVE["instruction"]


def test_none_keeps_the_instruction() -> None:
    assert get_rewriter("none").rewrite(MICROWAVE, random.Random(0)) == MICROWAVE["instruction"]


# ----- registry

def test_registry_names_and_did_you_mean() -> None:
    assert {"none", "builtin", "openai"} <= set(rewriters.names())
    with pytest.raises(ResolveError) as info:
        get_rewriter("builtn")
    assert "did you mean 'builtin'" in info.value.one_line()
    with pytest.raises(RewriteError, match="does not take option"):
        get_rewriter("none", endpoint="http://localhost:1/v1")


# ----- openai against a local fake server

class FakeServer:
    """Replies from a queue of (status, body) and records each request."""

    def __init__(self) -> None:
        self.replies: list[tuple[int, Any]] = []
        self.requests: list[dict[str, Any]] = []
        fake = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 (http.server's naming)
                length = int(self.headers.get("Content-Length", "0"))
                fake.requests.append({"path": self.path, "headers": dict(self.headers),
                                      "body": json.loads(self.rfile.read(length))})
                status, body = fake.replies.pop(0) if fake.replies else (200, completion(CANNED))
                data = json.dumps(body).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def log_message(self, *args: Any) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.endpoint = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        self.thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.01},
                                       daemon=True)
        self.thread.start()

    def close(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()


def completion(content: str) -> dict[str, Any]:
    return {"id": "x", "object": "chat.completion",
            "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}]}


@pytest.fixture
def server() -> Iterator[FakeServer]:
    fake = FakeServer()
    yield fake
    fake.close()


def test_openai_sends_a_chat_request_and_returns_the_checked_answer(server: FakeServer) -> None:
    server.replies.append((200, completion(f'\n  "{CANNED}"  \nI kept every value.')))
    rewriter = get_rewriter("openai", endpoint=server.endpoint, model="tiny-chat", api_key="sk-test", backoff=0.01)
    assert rewriter.rewrite(MICROWAVE, random.Random(3)) == CANNED
    (request,) = server.requests
    assert request["path"] == "/v1/chat/completions"
    assert request["headers"]["Authorization"] == "Bearer sk-test"
    body = request["body"]
    assert body["model"] == "tiny-chat" and body["temperature"] == 0.7
    assert body["seed"] == random.Random(3).getrandbits(31)
    roles = [m["role"] for m in body["messages"]]
    assert roles == ["system", "user"]
    assert "rephrase" in body["messages"][0]["content"].lower()
    assert MICROWAVE["instruction"] in body["messages"][1]["content"]
    assert "30%" in body["messages"][1]["content"]


def test_openai_sends_no_authorization_without_a_key(server: FakeServer, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    rewriter = OpenAIRewriter(endpoint=server.endpoint + "/", model="m", backoff=0.01)
    assert rewriter.rewrite(MICROWAVE, random.Random(0)) == CANNED
    assert "Authorization" not in server.requests[0]["headers"]
    assert server.requests[0]["path"] == "/v1/chat/completions"


def test_openai_answer_that_drops_a_value_falls_back_or_raises(server: FakeServer) -> None:
    dropped = completion("Please warm up the milk for a couple of minutes.")
    server.replies += [(200, dropped), (200, dropped)]
    rewriter = get_rewriter("openai", endpoint=server.endpoint, model="m", backoff=0.01)
    assert rewriter.rewrite(MICROWAVE, random.Random(0)) == MICROWAVE["instruction"]
    assert rewriter.failures == 1
    strict = get_rewriter("openai", endpoint=server.endpoint, model="m", backoff=0.01, fallback=False)
    with pytest.raises(RewriteError) as info:
        strict.rewrite(MICROWAVE, random.Random(0))
    assert server.endpoint in info.value.message and "2min" in info.value.message and info.value.fix


def test_openai_retries_server_errors(server: FakeServer) -> None:
    server.replies += [(500, {"error": "busy"}), (429, {"error": "slow down"}), (200, completion(CANNED))]
    rewriter = get_rewriter("openai", endpoint=server.endpoint, model="m", backoff=0.01, fallback=False)
    assert rewriter.rewrite(MICROWAVE, random.Random(0)) == CANNED
    assert len(server.requests) == 3


def test_openai_client_errors_are_not_retried(server: FakeServer) -> None:
    server.replies.append((401, {"error": "bad key"}))
    rewriter = get_rewriter("openai", endpoint=server.endpoint, model="m", backoff=0.01, fallback=False)
    with pytest.raises(RewriteError, match="HTTP 401"):
        rewriter.rewrite(MICROWAVE, random.Random(0))
    assert len(server.requests) == 1


def test_openai_unreachable_endpoint_raises_one_line_error() -> None:
    with socket.socket() as sock:  # a port nobody listens on
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    endpoint = f"http://127.0.0.1:{port}/v1"
    rewriter = get_rewriter("openai", endpoint=endpoint, model="m", backoff=0.001, timeout=2, fallback=False)
    with pytest.raises(RewriteError) as info:
        rewriter.rewrite(MICROWAVE, random.Random(0))
    line = info.value.one_line()
    assert endpoint in line and "fix:" in line and "\n" not in line and "\n" not in str(info.value)
    lenient = get_rewriter("openai", endpoint=endpoint, model="m", backoff=0.001, retries=0)
    assert lenient.rewrite(MICROWAVE, random.Random(0)) == MICROWAVE["instruction"]
    assert lenient.failures == 1


def test_parse_answer_strips_quotes_and_labels() -> None:
    assert parse_answer('\n\n"Warm it up."\nmore') == "Warm it up."
    assert parse_answer("Rewritten instruction: “Warm it up.”") == "Warm it up."
    assert parse_answer("Change the power level: set it to High.") == "Change the power level: set it to High."
