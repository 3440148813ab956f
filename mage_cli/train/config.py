"""What fixes a training run: `TrainConfig`, its objective weights and their `NAME=W` parser.

Kept apart from `train/loop.py` (torch, transformers) so that the command line can offer these
fields as options when it starts, and say what is wrong with them, without importing torch.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, List, Optional, Sequence

from mage_cli.config import setting
from mage_cli.errors import MageError

DEFAULT_WEIGHTS = {"grounding": 3.0, "open_loop": 3.0, "closed_loop": 2.5,
                   "alignment": 1.0, "key_steps": 1.5, "part_state": 0.5}


class TrainError(MageError):
    """A training run cannot start or resume."""


def parse_weights(specs: Sequence[str] | None) -> dict[str, float]:
    """The default objective weights with `NAME=W` overrides (`--weight grounding=8`)."""
    weights = dict(DEFAULT_WEIGHTS)
    if not specs:
        return weights  # without importing the sample builders: `mage train` checks its paths first
    from mage_cli.train.samples import OBJECTIVES

    for spec in specs:
        name, _, value = spec.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = -1.0
        if name.strip() not in OBJECTIVES or number < 0:
            raise TrainError(f"--weight {spec!r} is not NAME=W with NAME an objective and W >= 0",
                             fix=f"for example --weight grounding=8; objectives: {', '.join(OBJECTIVES)}")
        weights[name.strip()] = number
    return weights


def _path_text(value: Path | None) -> str | None:
    # paths are kept as text: the config is saved in trainer_state.json and compared on resume
    return str(value) if value else None


@dataclass(frozen=True)
class TrainConfig:
    """Everything that fixes a training run (the field order is that of trainer_state.json)."""

    dataset: str = setting(argument=True, cli_type=Path, parse=str, help="Dataset folder from `mage dataset build`.")
    out: str = setting(names=("--out", "-o"), cli_type=Path, parse=str,
                       help="Run folder; the checkpoint is out/last (resumes).")
    # a local Qwen2.5-VL checkpoint; None builds `size` from a config
    base: str | None = setting(None, cli_type=Optional[Path], parse=_path_text,
                               help="A local Qwen2.5-VL checkpoint to fine-tune (else a model from a config).")
    size: str = setting("tiny", help="Config-built model size: micro, tiny or small.")
    manual: str = setting("digest", help="Manual input, a comma list: digest (parts and states), text (page text), "
                                         "pages (page images).")
    max_pages: int = setting(4, min=1, help="Page images per prompt with --manual pages.")
    observation: str = setting("text", help="Observation input: text (state caption) or image.")
    no_aux: tuple[str, ...] = setting((), names=("--no-aux",), cli_type=Optional[List[str]], cli_default=None,
                                      parse=lambda names: tuple(names or ()),
                                      help="Drop an auxiliary objective: alignment, key_steps, part_state "
                                           "(repeatable).")
    weights: dict[str, float] = setting(default_factory=lambda: dict(DEFAULT_WEIGHTS), names=("--weight",),
                                        cli_type=Optional[List[str]], cli_default=None, parse=parse_weights,
                                        help="Objective weight in the mixture, NAME=W (repeatable), e.g. "
                                             "--weight grounding=8.")
    steps: int = setting(1000, min=1, help="Optimizer steps.")
    # samples per optimizer step on each process
    batch_size: int = setting(16, min=1, help="Samples per optimizer step (global, split over processes).")
    # micro-batches per optimizer step (batch_size is split into them)
    grad_accum: int = setting(1, min=1, help="Micro-batches per optimizer step.")
    lr: float = setting(1e-3, min=0.0, help="Peak learning rate (cosine decay after warm-up).")
    warmup: int = setting(50, min=0, help="Warm-up steps.")
    weight_decay: float = setting(0.01, cli=False)
    max_length: int = setting(768, min=16, help="Longest sample in tokens (longer ones are skipped and counted).")
    vocab_size: int = setting(4096, min=256, help="BPE vocabulary size of a config-built model.")
    seed: int = setting(0, help="Seed of initialisation and sample order.")
    save_every: int = setting(200, min=1, help="Checkpoint every N steps.")
    threads: int = setting(2, min=1, help="CPU threads for torch.")
    # the paper freezes the vision encoder of a pretrained base
    freeze_vision: bool = setting(False, names=("--freeze-vision/--train-vision",), cli_type=Optional[bool],
                                  cli_default=None,
                                  help="Freeze the vision encoder (default: frozen with --base, trained otherwise).")
    # LoRA rank (peft) on a base model
    lora: int = setting(0, min=0, help="LoRA rank on a --base model (0 = full fine-tuning).")
    bf16: bool = setting(False, names=("--bf16/--no-bf16",), help="Load --base in bfloat16.")

    @classmethod
    def from_cli(cls, values: dict[str, Any]) -> "TrainConfig":
        """The config from command-line values: the vision encoder is frozen by default exactly when
        fine-tuning a --base checkpoint."""
        if values.get("freeze_vision") is None:
            values = {**values, "freeze_vision": values.get("base") is not None}
        return cls(**values)

    def objectives(self) -> tuple[str, ...]:
        """The objectives this run trains (main ones always, auxiliary unless dropped)."""
        from mage_cli.train.samples import OBJECTIVES

        return tuple(o for o in OBJECTIVES if o not in self.no_aux)

    def check(self) -> None:
        """Refuse settings that cannot work, naming the fix."""
        from mage_cli.train.samples import AUX_OBJECTIVES

        bad = sorted(set(self.no_aux) - set(AUX_OBJECTIVES))
        if bad:
            raise TrainError(f"--no-aux {bad[0]!r} is not an auxiliary objective",
                             fix=f"choose from {', '.join(AUX_OBJECTIVES)}")
        if self.base is None:
            from mage_cli.train.model import PRESETS  # torch: only when a size is to be built

            if self.size not in PRESETS:
                raise TrainError(f"unknown model size {self.size!r}", fix=f"choose from {', '.join(PRESETS)}")
        from mage_cli.train.prompts import manual_modes

        try:
            manual_modes(self.manual)
        except ValueError as err:
            raise TrainError(str(err), fix="for example --manual digest or --manual text,pages") from None
        if self.observation not in ("text", "image"):
            raise TrainError(f"--observation {self.observation!r} is not text or image", fix="--observation text")
