"""The `hf` planner: a transformers checkpoint directory (the model `mage train` writes, or a fine-tuned
Qwen2.5-VL) serving every track, with the prompts it was trained on and optional grammar-constrained
decoding (`constrain=none|grammar|state`, see `mage_cli.train.decode`).

Generation samples at temperature 0.1 by default (the paper's setting), seeded per query so a run is
reproducible; `temperature=0` decodes greedily.

Step queries use execution monitoring by default (`monitor=True`, models that read the state as text):
while the observed state is the one the reference plan predicts, the answer is the plan's next step;
the model is asked only when the state deviates, i.e. to adjust after a disturbance. Benchmark
closed-loop steps are all disturbed, so there the model always answers.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

from mage_cli.errors import MageError
from mage_cli.eval.config import HFOptions
from mage_cli.eval.planners import GroundQuery, PlannerError, PlanQuery, StepQuery
from mage_cli.extras import install_hint
from mage_cli.hag.model import Hag
from mage_cli.plan.text import parse_plan
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.train.prompts import (ground_prompt, manual_block, manual_modes, manual_page_numbers, observation_block,
                                    plan_prompt, plan_progress, step_prompt)

try:  # the `train` extra: without it this module still imports, and building the planner says what is missing
    import torch

    from mage_cli.train.decode import CONSTRAINTS, constraint_for, reachable_actions
    from mage_cli.train.encode import Encoder
    from mage_cli.train.model import ImageInputs, load_model
    from mage_cli.train.tokenizer import load_tokenizer
except ImportError as _err:
    _MISSING: str | None = _err.name or "torch"
else:
    _MISSING = None


class HFPlanner:
    """A checkpoint as a planner; `path` is a folder with config.json, safetensors weights and tokenizer."""

    name = "hf"
    Options = HFOptions  # what `mage eval` offers for it

    def __init__(self, path: str | None = None, temperature: float = 0.1, constrain: str = "state",
                 max_new_tokens: int = 320, seed: int = 0, threads: int = 2, grammar_states: int = 4000,
                 monitor: bool = True) -> None:
        if not path:
            raise PlannerError("the hf planner needs a checkpoint", fix="pass --model DIR (a `mage train` output folder)")
        if _MISSING is not None:
            raise PlannerError(f"the hf planner needs torch and transformers ({_MISSING} is missing)",
                               fix=install_hint("train"))
        folder = self._folder(Path(path))
        if constrain not in CONSTRAINTS:
            raise PlannerError(f"unknown constraint {constrain!r}", fix=f"choose from {', '.join(CONSTRAINTS)}")
        torch.set_num_threads(int(threads))
        self.torch = torch
        state = json.loads((folder / "trainer_state.json").read_text(encoding="utf-8")) \
            if (folder / "trainer_state.json").exists() else {}
        config = state.get("config", {})
        self.manual_mode = config.get("manual", "digest")
        self.observation_mode = config.get("observation", "text")
        self.max_pages = int(config.get("max_pages", 4))
        self.uses_images = self.observation_mode == "image"  # grounding images come with the bench anyway
        try:
            self.model = load_model(folder)
        except MageError as err:
            raise PlannerError(err.message, fix=err.fix) from None
        self.tok = load_tokenizer(folder)
        self.model.eval()
        self.encoder = Encoder(self.tok, ImageInputs(int(state.get("image_size", 112))), 1 << 16)
        self.temperature = float(temperature)
        # A model that reads images has not seen the true state, so the decoder must not track it either.
        self.constrain = "grammar" if constrain == "state" and self.observation_mode == "image" else constrain
        self.max_new_tokens = int(max_new_tokens)
        self.seed = int(seed)
        self.grammar_states = int(grammar_states)
        self.monitor = bool(monitor)
        self._sims: dict[str, Simulator] = {}
        self._grammars: dict[str, list[str]] = {}
        self._manuals: dict[str, tuple[str, tuple[str, ...]]] = {}

    @staticmethod
    def _folder(path: Path) -> Path:
        if (path / "last" / "config.json").exists():  # a `mage train --out` folder
            return path / "last"
        return path

    # ----- helpers
    def _sim(self, hag: Hag) -> Simulator:
        if hag.id not in self._sims:
            self._sims[hag.id] = Simulator(hag)
        return self._sims[hag.id]

    def _grammar(self, hag: Hag) -> list[str]:
        if hag.id not in self._grammars:
            sim = self._sim(hag)
            self._grammars[hag.id] = reachable_actions(sim, sim.initial_state(), self.grammar_states)
        return self._grammars[hag.id]

    def _manual(self, hag: Hag, pages: tuple[str, ...], page_images: tuple[str, ...]) -> tuple[str, tuple[str, ...]]:
        if hag.id not in self._manuals:
            images: tuple[str, ...] = ()
            if "pages" in manual_modes(self.manual_mode):
                numbers = manual_page_numbers(hag, self.max_pages)
                images = tuple(page_images[n - 1] for n in numbers if n - 1 < len(page_images))
                if len(images) != len(numbers):
                    raise PlannerError(f"{hag.id}: this checkpoint reads manual page images, the query has too few",
                                       fix="evaluate on a benchmark built with its manuals")
            self._manuals[hag.id] = (manual_block(hag, self.manual_mode, pages, page_images=len(images)), images)
        return self._manuals[hag.id]

    def _observation(self, hag: Hag, state: dict[str, Any], image: str | None) -> tuple[str, tuple[str, ...]]:
        use_image = self.observation_mode == "image" and image is not None
        return observation_block(hag, state, use_image), ((image,) if use_image and image else ())

    def _generate(self, prompt: str, images: tuple[str, ...], kind: str, hag: Hag | None = None,
                  state: dict[str, Any] | None = None, box_limit: int = 224) -> str:
        batch = self.encoder.prompt_batch(prompt, images)
        length = batch["input_ids"].shape[1]
        sim = self._sim(hag) if hag is not None else None
        allowed = constraint_for(kind, self.tok, length, mode=self.constrain, sim=sim,
                                 state=sim.from_dict(state or {}) if sim is not None else None,
                                 grammar=self._grammar(hag) if hag is not None and self.constrain == "grammar" else None,
                                 box_limit=box_limit)
        digest = hashlib.sha256(f"{self.seed}:{prompt}".encode()).digest()
        self.torch.manual_seed(int.from_bytes(digest[:4], "little"))
        sampling = {"do_sample": True, "temperature": self.temperature, "top_k": 0} if self.temperature > 0 \
            else {"do_sample": False}
        with self.torch.no_grad():
            out = self.model.generate(**batch, max_new_tokens=self.max_new_tokens if kind == "plan" else 48,
                                      prefix_allowed_tokens_fn=allowed, eos_token_id=self.tok.eos_token_id,
                                      pad_token_id=self.tok.pad_token_id, **sampling)
        new = out[0, length:].tolist()
        text = self.tok.decode(new, skip_special_tokens=True).strip()
        if allowed is not None and kind != "box" and (not new or new[-1] != self.tok.eos_token_id) and "\n" in text:
            text = text.rsplit("\n", 1)[0]  # cut by the token limit: drop the unfinished last line
        return text

    # ----- the planner interface
    def plan(self, query: PlanQuery) -> str:
        """The whole plan for the instruction, one action per line."""
        observation, seen = self._observation(query.hag, query.initial, query.observation)
        manual, pages = self._manual(query.hag, query.manual_pages, query.manual_images)
        return self._generate(plan_prompt(manual, observation, query.instruction), pages + seen, "plan",
                              query.hag, query.initial)

    def _planned_step(self, query: StepQuery) -> str | None:
        """Execution monitoring: the plan's next step when the observed state is the one the plan predicts
        after the steps the history has done (the manual's HAG predicts it), else None: the state was
        disturbed, so the model is asked for the adjustment."""
        lines = [line.strip() for line in query.reference_plan.splitlines() if line.strip()]
        done = plan_progress(lines, [h.strip() for h in query.history])
        if done >= len(lines):
            return None
        sim = self._sim(query.hag)
        try:
            state, _, refusal = sim.run(sim.from_dict(query.initial), parse_plan("\n".join(lines[:done])))
        except MageError:  # an unconstrained plan may hold lines that do not parse
            return None
        if refusal is not None:
            return None
        return lines[done] if sim.to_dict(state) == sim.to_dict(sim.from_dict(query.state)) else None

    def next_action(self, query: StepQuery) -> str:
        """The next action after the executed history, from the current observation (with monitoring,
        the plan's next step while the state is as the plan predicts)."""
        if self.monitor and self.observation_mode == "text":
            planned = self._planned_step(query)
            if planned is not None:
                return planned
        observation, seen = self._observation(query.hag, query.state, query.observation)
        manual, pages = self._manual(query.hag, query.manual_pages, query.manual_images)
        prompt = step_prompt(manual, observation, query.instruction, query.reference_plan, query.history)
        return self._generate(prompt, pages + seen, "action", query.hag, query.state)

    def ground(self, query: GroundQuery) -> str:
        """The box of the named part in the query's image."""
        return self._generate(ground_prompt(query.part), (query.image,), "box", box_limit=min(query.size))

