"""A small client for OpenAI-compatible chat endpoints (standard library only), shared by the
instruction rewriter and the `openai` planner: retries with backoff on 429/5xx and connection errors,
no proxy for local servers, one-line errors that name the URL and the fix."""

from __future__ import annotations

import json
import os
import time
import urllib.error
import urllib.parse
import urllib.request
from typing import Any, Callable

from mage_cli.errors import MageError


def one_line(text: str, limit: int = 160) -> str:
    """Whitespace folded to single spaces, cut to `limit` characters."""
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


class ChatClient:
    """`POST {endpoint}/chat/completions`; `label` names the caller in error messages."""

    def __init__(self, endpoint: str | None = None, model: str = "gpt-4o-mini", api_key: str | None = None,
                 timeout: float = 30.0, retries: int = 3, backoff: float = 1.0, label: str = "endpoint",
                 error: Callable[..., MageError] = MageError) -> None:
        self.endpoint = (endpoint or os.environ.get("OPENAI_BASE_URL") or "https://api.openai.com/v1").rstrip("/")
        self.model = model
        self.api_key = api_key if api_key is not None else os.environ.get("OPENAI_API_KEY") or None
        self.timeout = float(timeout)
        self.retries = max(0, int(retries))
        self.backoff = max(0.0, float(backoff))
        self.label = label
        self.error = error

    @property
    def url(self) -> str:
        """The chat-completions URL requests go to."""
        return f"{self.endpoint}/chat/completions"

    def _opener(self) -> urllib.request.OpenerDirector:
        host = urllib.parse.urlsplit(self.endpoint).hostname or ""
        if host in ("localhost", "127.0.0.1", "::1") or host.startswith("127."):
            return urllib.request.build_opener(urllib.request.ProxyHandler({}))  # never proxy a local server
        return urllib.request.build_opener()

    def _fail(self, where: str, message: str, fix: str) -> MageError:
        return self.error(one_line(message, 300), where=where, fix=fix)

    def post(self, payload: dict[str, Any], where: str) -> dict[str, Any]:
        """POST a JSON payload with retries; the decoded JSON object answer."""
        data = json.dumps(payload).encode("utf-8")
        headers = {"Content-Type": "application/json", "Accept": "application/json"}
        if self.api_key:
            headers["Authorization"] = f"Bearer {self.api_key}"
        opener, last = self._opener(), ""
        for attempt in range(self.retries + 1):
            delay = self.backoff * (2 ** attempt)
            request = urllib.request.Request(self.url, data=data, headers=headers, method="POST")
            try:
                with opener.open(request, timeout=self.timeout) as response:
                    body = response.read()
            except urllib.error.HTTPError as err:
                try:
                    detail = one_line(err.read().decode("utf-8", "replace"), 120)
                except OSError:
                    detail = ""
                finally:
                    err.close()
                if err.code != 429 and err.code < 500:
                    raise self._fail(where, f"{self.label} {self.url} answered HTTP {err.code}"
                                     + (f": {detail}" if detail else ""),
                                     "check the model name and api_key (or OPENAI_API_KEY)") from None
                last = f"HTTP {err.code}" + (f": {detail}" if detail else "")
                retry_after = (err.headers or {}).get("Retry-After", "")
                if str(retry_after).strip().isdigit():
                    delay = max(delay, min(float(retry_after), 60.0))
            except (urllib.error.URLError, TimeoutError, ConnectionError, OSError) as err:
                last = f"{getattr(err, 'reason', err)}"
            else:
                try:
                    answer = json.loads(body.decode("utf-8"))
                except (UnicodeDecodeError, ValueError):
                    raise self._fail(where, f"{self.label} {self.url} answered with something that is not "
                                     f"JSON: {one_line(body.decode('utf-8', 'replace'), 80)}",
                                     "point endpoint= at an OpenAI-compatible /v1 base URL") from None
                if not isinstance(answer, dict):
                    raise self._fail(where, f"{self.label} {self.url} answered with a JSON {type(answer).__name__}",
                                     "point endpoint= at an OpenAI-compatible /v1 base URL")
                return answer
            if attempt < self.retries:
                time.sleep(delay)
        raise self._fail(where, f"{self.label} {self.url} failed after {self.retries + 1} attempt(s): {last}",
                         "start the server or pass endpoint=<base URL ending in /v1>")

    def complete(self, messages: list[dict[str, Any]], where: str, **options: Any) -> str:
        """The content of the first choice for `messages` (options: temperature, seed, max_tokens...)."""
        answer = self.post({"model": self.model, "messages": messages, **options}, where)
        try:
            return str(answer["choices"][0]["message"]["content"] or "")
        except (KeyError, IndexError, TypeError):
            raise self._fail(where, f"{self.label} {self.url} answered without choices[0].message.content",
                             "point endpoint= at an OpenAI-compatible /v1 base URL") from None
