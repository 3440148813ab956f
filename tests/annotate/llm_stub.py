"""Test helpers for `mage annotate --llm`: a small collected manual folder, and a loopback chat endpoint that
plays the recorded answers of a fixture file (tests/fixtures/llm_annotate/*.json) in order.

A fixture is `{"about": str, "sleep_s": float (optional), "responses": [chat-completion objects]}`; the
server answers the n-th request with the n-th response, after `sleep_s` seconds when given.
"""

from __future__ import annotations

import json
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "llm_annotate"
MODEL = "qwen2.5-7b-instruct"  # the model the recorded answers name


def collected_kettle(folder: Path) -> Path:
    """`folder` as `mage collect` would write it for the library kettle 0's manual (page texts from the
    generator, the draft from collect's own builder): seconds faster than rendering and collecting a PDF."""
    from mage_cli.collect.draft import build_draft
    from mage_cli.collect.identify import Identity
    from mage_cli.collect.model import PageRecord
    from mage_cli.hag.io import save_hag
    from mage_cli.library.manual import page_texts
    from mage_cli.library.variants import build_instance

    hag = build_instance("kettle", 0)
    records = [PageRecord(number=page["number"], text=text, text_source="text_layer", language="en", type=page["type"])
               for page, text in zip(hag["pages"], page_texts(hag))]
    (folder / "pages").mkdir(parents=True)
    for record in records:
        (folder / "pages" / f"page-{record.number:03d}.txt").write_text(record.text, encoding="utf-8")
    draft = build_draft(identity=Identity(hag["document"]["brand"], hag["document"]["model"], "kettle"),
                        hag_id="hollis_ho_502b_0a1b2c3d", source="manuals/ho-502b.pdf", sha256="0a1b2c3d" * 8,
                        file_name=None, page_count=len(records), language="en",
                        languages={"en": [r.number for r in records]}, pages=records, images=False)
    save_hag(draft, folder / "hag.yaml")
    return folder


class RecordedChat:
    """A loopback OpenAI-compatible endpoint playing one fixture; `requests` holds each request's JSON body
    and headers."""

    def __init__(self, fixture: str) -> None:
        data = json.loads((FIXTURES / f"{fixture}.json").read_text(encoding="utf-8"))
        self.responses: list[dict[str, Any]] = list(data["responses"])
        self.sleep_s = float(data.get("sleep_s", 0.0))
        self.requests: list[dict[str, Any]] = []
        self.released = threading.Event()  # set at close: a sleeping handler returns at once
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 (http.server's name)
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                outer.requests.append({"path": self.path, "body": body, "headers": dict(self.headers)})
                if outer.sleep_s:
                    outer.released.wait(outer.sleep_s)
                index = len(outer.requests) - 1
                if index >= len(outer.responses):  # 400: not retried, so a test asking too often fails fast
                    self._send(400, {"error": {"message": f"the fixture has only {len(outer.responses)} answer(s)"}})
                else:
                    self._send(200, outer.responses[index])

            def _send(self, code: int, payload: dict[str, Any]) -> None:
                reply = json.dumps(payload).encode("utf-8")
                try:
                    self.send_response(code)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(reply)))
                    self.end_headers()
                    self.wfile.write(reply)
                except (BrokenPipeError, ConnectionResetError):  # the client gave up (its timeout)
                    pass

            def log_message(self, *args: object) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True).start()

    def answer(self, index: int) -> str:
        """The content of the recorded response `index`."""
        return str(self.responses[index]["choices"][0]["message"]["content"])

    def close(self) -> None:
        """Stop serving (and wake a sleeping handler)."""
        self.released.set()
        self.httpd.shutdown()
        self.httpd.server_close()
