"""A loopback OpenAI-compatible chat server for the planner tests and the concurrency benchmark: each
POST is recorded and answered (from a list, in order, or by a function of the request body) after an
optional fixed delay, with the most requests ever in flight at once counted."""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Callable


class ChatStub:
    """`url` is the /v1 base to give a planner; `close()` stops it."""

    def __init__(self, answers: list[str] | Callable[[dict], str], delay: float = 0.0) -> None:
        self.answers, self.delay = answers, delay
        self.requests: list[dict] = []
        self.in_flight = self.most = 0
        lock = threading.Lock()
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 - the http.server hook
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                with lock:
                    outer.requests.append({"path": self.path, "body": body})
                    outer.in_flight += 1
                    outer.most = max(outer.most, outer.in_flight)
                    answer = outer.answers(body) if callable(outer.answers) else outer.answers.pop(0)
                time.sleep(outer.delay)
                reply = json.dumps({"choices": [{"message": {"content": answer}}]}).encode()
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(reply)))
                self.end_headers()
                self.wfile.write(reply)
                with lock:
                    outer.in_flight -= 1

            def log_message(self, *args: object) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def close(self) -> None:
        """Stop serving."""
        self.httpd.shutdown()
