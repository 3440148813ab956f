"""The `openai` planner: any OpenAI-compatible chat endpoint with images (GPT, Gemini via a proxy, a
vLLM-served Qwen-VL...). The prompt follows the paper: manual pages (text, and page images when
given), the current observation, the instruction, the action set, and for closed loop the reference
plan and the executed history."""

from __future__ import annotations

import base64
import mimetypes
from pathlib import Path
from typing import Any

from mage_cli.eval.config import OpenAIOptions
from mage_cli.eval.planners import PlannerError, PlanQuery, StepQuery
from mage_cli.llm import ChatClient
from mage_cli.synth.export import action_set_text, describe_state

SYSTEM = ("You operate household appliances by following their manuals. Answer only with actions, one per line, "
          "in the form name(arg, arg, ...), using the part, state, object and location names of the manual.")


def _image(path: str) -> dict[str, Any]:
    kind = mimetypes.guess_type(path)[0] or "image/png"
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return {"type": "image_url", "image_url": {"url": f"data:{kind};base64,{data}"}}


class OpenAIPlanner:
    """Chat-completions planner; `max_pages` bounds how much of the manual goes into one prompt. It looks
    at observation images (`uses_images`): with one, the state is shown as the image, else as text."""

    name = "openai"
    uses_images = True
    concurrent = True  # thread-safe and waits on the server: `mage eval --concurrency N` keeps N requests in flight
    Options = OpenAIOptions  # what `mage eval` offers for it

    def __init__(self, endpoint: str | None = None, model: str = "gpt-4o-mini", api_key: str | None = None,
                 temperature: float = 0.1, max_pages: int = 12, timeout: float = 60.0, retries: int = 3,
                 backoff: float = 1.0) -> None:
        self.client = ChatClient(endpoint, model, api_key, timeout, retries, backoff, label="planner endpoint",
                                 error=PlannerError)
        self.temperature = float(temperature)
        self.max_pages = int(max_pages)

    def _content(self, pages: tuple[str, ...], images: tuple[str, ...], observation: str | None,
                 text: str) -> list[dict[str, Any]]:
        content: list[dict[str, Any]] = [_image(p) for p in images[: self.max_pages]]
        manual = "\n\n".join(f"[page {k}]\n{page}" for k, page in enumerate(pages[: self.max_pages], start=1))
        if manual:
            content.append({"type": "text", "text": f"Manual:\n{manual}"})
        if observation:
            content.append(_image(observation))
        content.append({"type": "text", "text": text})
        return content

    def _ask(self, content: list[dict[str, Any]], where: str) -> str:
        messages = [{"role": "system", "content": SYSTEM}, {"role": "user", "content": content}]
        return self.client.complete(messages, where, temperature=self.temperature)

    def plan(self, query: PlanQuery) -> str:
        """The full plan for an instruction."""
        observed = "" if query.observation else f"Observation: {describe_state(query.initial, query.hag)}\n"
        text = (f"{observed}Instruction: {query.instruction}\nAvailable actions:\n{action_set_text()}\n"
                "Write the complete plan, one action per line.")
        return self._ask(self._content(query.manual_pages, query.manual_images, query.observation, text), query.hag.id)

    def next_action(self, query: StepQuery) -> str:
        """The next action after the executed history, given the current observation."""
        observed = "" if query.observation else f"Current observation: {describe_state(query.state, query.hag)}\n"
        history = "\n".join(query.history) or "(nothing yet)"
        text = (f"Instruction: {query.instruction}\nReference plan:\n{query.reference_plan}\nExecuted so far:\n{history}\n"
                f"{observed}Available actions:\n{action_set_text()}\n"
                "Something may have gone wrong during execution. Give only the next action.")
        return self._ask(self._content(query.manual_pages, query.manual_images, query.observation, text), query.hag.id)

