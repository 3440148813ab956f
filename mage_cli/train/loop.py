"""Training: the objective mixture, AdamW with warm-up and cosine decay, checkpoints that resume.

A run is fixed by its `TrainConfig`: the sample order is drawn once from the seed, so a resumed run
continues with exactly the batches it would have seen. Checkpoints are `save_pretrained` folders
(safetensors weights, config, tokenizer) plus `training_state.safetensors` (optimizer moments, no
pickles) and `trainer_state.json` (step, losses, config, data manifest).
"""

from __future__ import annotations

import json
import math
import shutil
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Callable

import torch
import transformers
from safetensors.torch import load_file, save_file

from mage_cli import __version__
from mage_cli.fileio import write_json
from mage_cli.train.config import DEFAULT_WEIGHTS, TrainConfig, TrainError  # noqa: F401 - their old home
from mage_cli.train.encode import Encoded, Encoder
from mage_cli.train.model import PRESETS, ImageInputs, build_model, load_model
from mage_cli.train.samples import DatasetReader, InputConfig, bucketed, build_samples, mixture
from mage_cli.train.tokenizer import load_tokenizer, train_tokenizer

STATE_FILE = "trainer_state.json"
OPTIMIZER_FILE = "training_state.safetensors"


@dataclass
class Progress:
    """What a step reports to the caller (the CLI's tqdm bar)."""

    step: int
    steps: int
    loss: float
    lr: float
    samples_per_s: float


def _manifest(root: Path) -> dict[str, Any]:
    data = json.loads((root / "dataset.json").read_text(encoding="utf-8"))
    return {"path": str(root), "files": data.get("files", {}), "counts": data.get("counts", {}),
            "config": data.get("config", {})}


def _base_image_size(base: str) -> int:
    """The image size a `--base` checkpoint was trained at: its trainer_state.json says when `mage train`
    wrote it (a stage-two run on our own checkpoint); 224 for other Qwen2.5-VL checkpoints."""
    path = Path(base) / STATE_FILE
    if path.exists():
        return int(json.loads(path.read_text(encoding="utf-8")).get("image_size", 224))
    return 224


def _lr_at(step: int, config: TrainConfig) -> float:
    if step < config.warmup:
        return config.lr * (step + 1) / config.warmup
    progress = (step - config.warmup) / max(1, config.steps - config.warmup)
    return config.lr * 0.5 * (1 + math.cos(math.pi * min(1.0, progress)))


def answer_loss(model: Any, batch: dict[str, Any]) -> torch.Tensor:
    """Cross-entropy on the answer tokens only; the vocabulary projection runs on those positions alone
    (for a small model it would otherwise cost as much as the transformer)."""
    labels = batch.pop("labels")
    inner = model.get_base_model() if hasattr(model, "get_base_model") else model
    hidden = inner.model(**batch).last_hidden_state
    targets = labels[:, 1:]
    keep = targets != -100
    logits = inner.lm_head(hidden[:, :-1][keep])
    return torch.nn.functional.cross_entropy(logits.float(), targets[keep])


def _accelerator(config: TrainConfig) -> Any:
    """An `accelerate.Accelerator` when the run was started by `accelerate launch`, else None.

    Under DeepSpeed, `accelerator.backward` also calls the engine's step, which only updates at
    gradient-accumulation boundaries, so the engine is told our micro-batch size and accumulation.
    """
    import os

    if int(os.environ.get("WORLD_SIZE", "1")) <= 1 and not os.environ.get("ACCELERATE_USE_DEEPSPEED"):
        return None
    from accelerate import Accelerator

    accelerator = Accelerator(gradient_accumulation_steps=config.grad_accum)
    plugin = getattr(accelerator.state, "deepspeed_plugin", None)
    if plugin is not None:
        world = accelerator.num_processes
        micro = max(1, config.batch_size // max(1, world) // config.grad_accum)
        plugin.deepspeed_config.update(train_micro_batch_size_per_gpu=micro, gradient_accumulation_steps=config.grad_accum,
                                       train_batch_size=micro * config.grad_accum * world)
    return accelerator


class Trainer:
    """Builds data, tokenizer and model for a config, trains, checkpoints, resumes."""

    def __init__(self, config: TrainConfig) -> None:
        config.check()
        self.config = config
        self.out = Path(config.out)
        self.reader = DatasetReader(config.dataset, InputConfig(config.manual, config.observation, max_pages=config.max_pages))
        self.state: dict[str, Any] = {"step": 0, "losses": [], "elapsed_s": 0.0}
        self.resumed = False

    # ----- setup
    def finished_step(self) -> int | None:
        """The step of the run's last checkpoint, if there is one (settings are checked by `setup`)."""
        state = self._resume_state()
        return None if state is None else int(state["step"])

    def _resume_state(self) -> dict[str, Any] | None:
        path = self.out / "last" / STATE_FILE
        if not path.exists():
            return None
        state = json.loads(path.read_text(encoding="utf-8"))
        saved = dict(state["config"])
        mine = json.loads(json.dumps(asdict(self.config)))
        ignore = {"steps", "save_every", "threads", "out"}
        changed = sorted(k for k in mine if k not in ignore and saved.get(k) != mine[k])
        if changed:
            raise TrainError(f"{self.out} holds a run with other settings ({', '.join(changed)})",
                             fix="use another --out, the same settings, or delete the folder")
        return state

    def setup(self) -> None:
        """Samples, tokenizer, model and optimizer; from the last checkpoint when one exists."""
        torch.set_num_threads(self.config.threads)
        transformers.utils.logging.disable_progress_bar()  # our own bar is the one on stderr
        samples = build_samples(self.reader, self.config.objectives())
        self.counts = {name: len(items) for name, items in samples.items()}
        previous = self._resume_state()
        if previous is not None:
            self.tok = load_tokenizer(self.out / "last")
            # a LoRA run resumes from its base plus the saved adapter (see `_freeze`)
            self.model = load_model(self.config.base if self.config.lora and self.config.base else self.out / "last")
            self.state = previous
            self.resumed = True
        elif self.config.base:
            self.tok = load_tokenizer(self.config.base)
            self.model = load_model(self.config.base, torch.bfloat16 if self.config.bf16 else None)
        else:
            texts = [s.prompt + "\n" + s.answer for items in samples.values() for s in items]
            self.tok = train_tokenizer(texts, self.config.vocab_size)
            self.model = build_model(PRESETS[self.config.size], self.tok, self.config.seed)
        image_size = PRESETS[self.config.size].image_size if not self.config.base else _base_image_size(self.config.base)
        self.encoder = Encoder(self.tok, ImageInputs(image_size), self.config.max_length)
        self._freeze()
        weights = {k: v for k, v in self.config.weights.items() if k in self.counts}
        order = mixture(samples, weights, self.config.steps * self.config.batch_size, self.config.seed)
        self.order = bucketed(order, self.config.batch_size)
        self.skipped = 0
        params = [p for p in self.model.parameters() if p.requires_grad]
        self.optimizer = torch.optim.AdamW(params, lr=self.config.lr, weight_decay=self.config.weight_decay,
                                           betas=(0.9, 0.98))
        if self.resumed:
            self._load_optimizer(self.out / "last" / OPTIMIZER_FILE)
        self.accelerator = _accelerator(self.config)
        if self.accelerator is not None:  # launched by `accelerate launch` (multi-GPU, DeepSpeed ZeRO-3)
            self.model, self.optimizer = self.accelerator.prepare(self.model, self.optimizer)

    def _freeze(self) -> None:
        if self.config.freeze_vision:
            for name, param in self.model.named_parameters():
                if ".visual." in f".{name}":
                    param.requires_grad = False
        if self.config.lora:
            adapter = self.out / "last" / "adapter"
            self.model = self._lora_wrap(self.model, adapter if self.resumed and adapter.exists() else None)

    def _lora_wrap(self, model: Any, adapter: Path | None) -> Any:
        """LoRA on the language model's attention projections (peft); from a saved adapter when resuming."""
        from peft import LoraConfig, PeftModel, get_peft_model

        if adapter is not None:
            return PeftModel.from_pretrained(model, str(adapter), is_trainable=True)
        target = r".*language_model.*\.(q_proj|k_proj|v_proj|o_proj)"
        return get_peft_model(model, LoraConfig(r=self.config.lora, lora_alpha=2 * self.config.lora,
                                                target_modules=target))

    def _named_trainable(self) -> list[tuple[str, torch.nn.Parameter]]:
        return [(n, p) for n, p in self.model.named_parameters() if p.requires_grad]

    def _save_optimizer(self, path: Path) -> None:
        tensors: dict[str, torch.Tensor] = {}
        for name, param in self._named_trainable():
            slot = self.optimizer.state.get(param)
            if slot:
                tensors[f"{name}::exp_avg"] = slot["exp_avg"].contiguous()
                tensors[f"{name}::exp_avg_sq"] = slot["exp_avg_sq"].contiguous()
                tensors[f"{name}::step"] = torch.as_tensor(slot["step"], dtype=torch.float64).reshape(1)
        save_file(tensors, str(path))

    def _load_optimizer(self, path: Path) -> None:
        if not path.exists():
            return
        tensors = load_file(str(path))
        for name, param in self._named_trainable():
            if f"{name}::exp_avg" in tensors:
                self.optimizer.state[param] = {"exp_avg": tensors[f"{name}::exp_avg"],
                                               "exp_avg_sq": tensors[f"{name}::exp_avg_sq"],
                                               "step": tensors[f"{name}::step"].reshape(()).float()}

    # ----- training
    def _encoded_batch(self, step: int) -> list[Encoded]:
        size = self.config.batch_size
        rank, world = (self.accelerator.process_index, self.accelerator.num_processes) if self.accelerator else (0, 1)
        items = []
        # every process trains on its own slice of the same global batch
        for sample in self.order[step * size:(step + 1) * size][rank::world]:
            encoded = self.encoder.sample(sample)
            if encoded is None:
                self.skipped += 1
            else:
                items.append(encoded)
        return items

    def train(self, report: Callable[[Progress], None] | None = None, max_seconds: float | None = None,
              until_step: int | None = None) -> dict[str, Any]:
        """Train to `config.steps` (or until `max_seconds` or step `until_step`), saving every `save_every`
        steps and at the end."""
        self.model.train()
        started = time.perf_counter()
        last_save = self.state["step"]
        while self.state["step"] < self.config.steps:
            step = self.state["step"]
            tick = time.perf_counter()
            items = self._encoded_batch(step)
            lr = _lr_at(step, self.config)
            for group in self.optimizer.param_groups:
                group["lr"] = lr
            loss = float("nan")
            if items:
                loss = self._optimizer_step(items)
            self.state["step"] = step + 1
            self.state["losses"].append(round(loss, 5))
            self.state["elapsed_s"] += time.perf_counter() - tick
            if report:
                report(Progress(step + 1, self.config.steps, loss, lr, len(items) / max(1e-9, time.perf_counter() - tick)))
            if self.state["step"] - last_save >= self.config.save_every:
                self.save()
                last_save = self.state["step"]
            if max_seconds is not None and time.perf_counter() - started > max_seconds:
                break
            if until_step is not None and self.state["step"] >= until_step:
                break
        self.save(final=self.state["step"] >= self.config.steps)
        return self.state

    def _optimizer_step(self, items: list[Encoded]) -> float:
        """Forward and backward over `grad_accum` micro-batches, then one clipped AdamW step."""
        parts = max(1, min(self.config.grad_accum, len(items)))
        chunks = [items[k::parts] for k in range(parts)]
        total = 0.0
        for chunk in chunks:
            loss = answer_loss(self.model, self.encoder.batch(chunk)) * (len(chunk) / len(items))
            if self.accelerator is not None:
                self.accelerator.backward(loss)
            else:
                loss.backward()
            total += float(loss.detach())
        torch.nn.utils.clip_grad_norm_([p for p in self.model.parameters() if p.requires_grad], 1.0)
        self.optimizer.step()
        self.optimizer.zero_grad(set_to_none=True)
        return total

    def save(self, final: bool = False) -> Path:
        """Write the checkpoint atomically to `out/last` (a new folder renamed over the old one)."""
        target = self.out / "last"
        work = self.out / ".last.tmp"
        if work.exists():
            shutil.rmtree(work)
        work.mkdir(parents=True)
        if self.accelerator is not None:
            self.accelerator.wait_for_everyone()
            model = self.accelerator.unwrap_model(self.model)
            weights = self.accelerator.get_state_dict(self.model)  # gathers ZeRO-3 shards
            if not self.accelerator.is_main_process:
                return target
            model.save_pretrained(str(work), state_dict=weights, safe_serialization=True)
        elif self.config.lora:  # the adapter to resume from; merged weights any loader reads, at the end
            self.model.save_pretrained(str(work / "adapter"))
            if final:
                self.model = self.model.merge_and_unload(safe_merge=True)
                self.model.save_pretrained(str(work), safe_serialization=True)
        else:
            self.model.save_pretrained(str(work), safe_serialization=True)
            self._save_optimizer(work / OPTIMIZER_FILE)
        self.tok.save_pretrained(str(work))
        state = dict(self.state)
        state.update(config=json.loads(json.dumps(asdict(self.config))), counts=self.counts,
                     skipped_samples=self.skipped, data=_manifest(self.reader.root),
                     versions={"mage": __version__, "torch": torch.__version__,
                               "transformers": transformers.__version__},
                     image_size=self.encoder.images.image_size)
        write_json(work / STATE_FILE, state, indent=1)
        old = self.out / ".last.old"
        if target.exists():
            target.rename(old)
        work.rename(target)
        if old.exists():
            shutil.rmtree(old)
        return target
