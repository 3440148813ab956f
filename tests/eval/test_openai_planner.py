"""The `openai` planner against a local OpenAI-compatible server: prompt shape, scoring of its answers."""

from __future__ import annotations

import json
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Iterator

import pytest

from mage_cli.eval.planners import PlannerError, PlanQuery, StepQuery, get_planner
from mage_cli.hag.io import load_hag


class _Server:
    def __init__(self, answers: list[str]) -> None:
        self.answers = answers
        self.requests: list[dict] = []
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                outer.requests.append({"path": self.path, "body": body})
                reply = json.dumps({"choices": [{"message": {"content": outer.answers.pop(0)}}]}).encode()
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(reply)))
                self.end_headers()
                self.wfile.write(reply)

            def log_message(self, *args: object) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()


@pytest.fixture
def server() -> Iterator[_Server]:
    srv = _Server(["Sure:\nopen(oven door)\nrotate(timer knob, 5min, clockwise 30°)", "close(oven door)"])
    yield srv
    srv.httpd.shutdown()


def test_prompt_carries_manual_instruction_and_history(server: _Server, tiny_oven_path: Path, tmp_path: Path) -> None:
    hag = load_hag(tiny_oven_path)
    page = tmp_path / "page-01.png"
    page.write_bytes(b"\x89PNG fake")
    planner = get_planner("openai", endpoint=server.url, model="qwen-vl")
    plan = planner.plan(PlanQuery(hag=hag, instruction="Set 5 minutes.", manual_pages=("Turn the timer knob.",),
                                  manual_images=(str(page),), initial={"door": "closed", "timer": "t0"}))
    assert "rotate(timer knob, 5min, clockwise 30°)" in plan
    body = server.requests[0]["body"]
    assert server.requests[0]["path"] == "/v1/chat/completions" and body["model"] == "qwen-vl"
    content = body["messages"][1]["content"]
    assert content[0]["type"] == "image_url" and content[0]["image_url"]["url"].startswith("data:image/png;base64,")
    texts = "\n".join(c["text"] for c in content if c["type"] == "text")
    assert "Turn the timer knob." in texts and "Set 5 minutes." in texts and "oven door: closed" in texts
    step = planner.next_action(StepQuery(hag=hag, instruction="Set 5 minutes.", reference_plan=plan,
                                         history=("open(oven door)",), state={"door": "open"}))
    assert step == "close(oven door)"
    assert "Executed so far:\nopen(oven door)" in server.requests[1]["body"]["messages"][1]["content"][-1]["text"]


def test_unreachable_endpoint_is_a_planner_error(tiny_oven_path: Path) -> None:
    planner = get_planner("openai", endpoint="http://127.0.0.1:9/v1", retries=0)
    with pytest.raises(PlannerError) as info:
        planner.plan(PlanQuery(hag=load_hag(tiny_oven_path), instruction="x"))
    assert "planner endpoint http://127.0.0.1:9/v1/chat/completions failed" in info.value.one_line()
