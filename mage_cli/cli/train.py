"""`mage train`: the AppliancePlan model on a dataset from `mage dataset build` (resumable)."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Annotated, List, Optional, Sequence

import typer

from mage_cli.cli.console import check_input_dir, check_output_dir, log
from mage_cli.errors import MageError
from mage_cli.extras import check_installed, requires_extra
from mage_cli.fileio import write_bytes_atomic


class TrainSetupError(MageError):
    """`mage train` cannot run here."""


def _loss_curve(losses: list[float], path: Path) -> bool:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    window = max(1, len(losses) // 50)
    smooth = [sum(losses[max(0, i - window + 1):i + 1]) / len(losses[max(0, i - window + 1):i + 1])
              for i in range(len(losses))]
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=100)
    ax.plot(range(1, len(losses) + 1), losses, color="#bbbbbb", linewidth=0.6, label="loss per step")
    ax.plot(range(1, len(losses) + 1), smooth, color="#1f5fa8", linewidth=1.5, label=f"mean of {window}")
    ax.set_xlabel("step")
    ax.set_ylabel("cross-entropy (answer tokens)")
    ax.set_yscale("log")
    ax.legend()
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    plt.close(fig)
    write_bytes_atomic(path, buffer.getvalue())
    return True


def parse_weights(specs: Sequence[str]) -> dict[str, float]:
    """The default objective weights with `NAME=W` overrides."""
    from mage_cli.train.loop import DEFAULT_WEIGHTS
    from mage_cli.train.samples import OBJECTIVES

    weights = dict(DEFAULT_WEIGHTS)
    for spec in specs:
        name, _, value = spec.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = -1.0
        if name.strip() not in OBJECTIVES or number < 0:
            raise TrainSetupError(f"--weight {spec!r} is not NAME=W with NAME an objective and W >= 0",
                                  fix=f"for example --weight grounding=8; objectives: {', '.join(OBJECTIVES)}")
        weights[name.strip()] = number
    return weights


def train(
    dataset: Annotated[Path, typer.Argument(help="Dataset folder from `mage dataset build`.")],
    out: Annotated[Path, typer.Option("--out", "-o", help="Run folder; the checkpoint is out/last (resumes).")],
    base: Annotated[Optional[Path], typer.Option(help="A local Qwen2.5-VL checkpoint to fine-tune (else a model from a config).")] = None,
    size: Annotated[str, typer.Option(help="Config-built model size: micro, tiny or small.")] = "tiny",
    manual: Annotated[str, typer.Option(help="Manual input, a comma list: digest (parts and states), text (page text), pages (page images).")] = "digest",
    max_pages: Annotated[int, typer.Option(min=1, help="Page images per prompt with --manual pages.")] = 4,
    observation: Annotated[str, typer.Option(help="Observation input: text (state caption) or image.")] = "text",
    no_aux: Annotated[Optional[List[str]], typer.Option("--no-aux", help="Drop an auxiliary objective: alignment, key_steps, part_state (repeatable).")] = None,
    steps: Annotated[int, typer.Option(min=1, help="Optimizer steps.")] = 1000,
    batch_size: Annotated[int, typer.Option(min=1, help="Samples per optimizer step (global, split over processes).")] = 16,
    grad_accum: Annotated[int, typer.Option(min=1, help="Micro-batches per optimizer step.")] = 1,
    lr: Annotated[float, typer.Option(min=0.0, help="Peak learning rate (cosine decay after warm-up).")] = 1e-3,
    warmup: Annotated[int, typer.Option(min=0, help="Warm-up steps.")] = 50,
    max_length: Annotated[int, typer.Option(min=16, help="Longest sample in tokens (longer ones are skipped and counted).")] = 768,
    vocab_size: Annotated[int, typer.Option(min=256, help="BPE vocabulary size of a config-built model.")] = 4096,
    seed: Annotated[int, typer.Option(help="Seed of initialisation and sample order.")] = 0,
    save_every: Annotated[int, typer.Option(min=1, help="Checkpoint every N steps.")] = 200,
    threads: Annotated[int, typer.Option(min=1, help="CPU threads for torch.")] = 2,
    freeze_vision: Annotated[Optional[bool], typer.Option("--freeze-vision/--train-vision", help="Freeze the vision encoder (default: frozen with --base, trained otherwise).")] = None,
    weight: Annotated[Optional[List[str]], typer.Option("--weight", help="Objective weight in the mixture, NAME=W (repeatable), e.g. --weight grounding=8.")] = None,
    lora: Annotated[int, typer.Option(min=0, help="LoRA rank on a --base model (0 = full fine-tuning).")] = 0,
    bf16: Annotated[bool, typer.Option(help="Load --base in bfloat16.")] = False,
    max_minutes: Annotated[Optional[float], typer.Option(min=0.0, help="Stop (and checkpoint) after this many minutes; rerun to resume.")] = None,
    until_step: Annotated[Optional[int], typer.Option(min=1, help="Stop (and checkpoint) at this step; rerun to resume.")] = None,
) -> None:
    """Train on the six objectives (grounding, open loop, closed loop + alignment, key steps, part state)."""
    check_installed("mage train", "torch", "transformers")
    # every path is checked before torch is even imported: a bad --out must not cost a training run
    for option, value in (("--lr", lr), ("--max-minutes", max_minutes)):
        if value is not None and value <= 0:  # typer's min= is inclusive; zero would train nothing
            raise typer.BadParameter(f"{value} is not > 0", param_hint=f"'{option}'")
    check_input_dir(dataset, "dataset", "pass the folder of `mage dataset build --out`")
    check_output_dir(out)
    if base is not None and not base.is_dir():  # a missing local path must not turn into a hub download
        raise TrainSetupError("no such local checkpoint folder" if not base.exists() else "not a folder",
                              where=str(base), fix="pass a local Qwen2.5-VL checkpoint folder as --base, or leave it out")
    from tqdm import tqdm

    with requires_extra("mage train"):
        from mage_cli.train.loop import TrainConfig, Trainer
    config = TrainConfig(dataset=str(dataset), out=str(out), base=str(base) if base else None, size=size,
                         manual=manual, max_pages=max_pages, observation=observation, no_aux=tuple(no_aux or ()), steps=steps,
                         batch_size=batch_size, grad_accum=grad_accum, lr=lr, warmup=warmup, max_length=max_length, vocab_size=vocab_size,
                         seed=seed, save_every=save_every, threads=threads,
                         freeze_vision=base is not None if freeze_vision is None else freeze_vision, lora=lora, bf16=bf16,
                         weights=parse_weights(weight or ()))
    trainer = Trainer(config)
    done = trainer.finished_step()
    if done is not None and done >= config.steps and until_step is None:
        log(f"{out / 'last'} has finished {done}/{config.steps} steps; nothing to do")
        return
    trainer.setup()
    params = sum(p.numel() for p in trainer.model.parameters())
    log(f"{params / 1e6:.2f} M parameters, samples per objective {trainer.counts}"
        + (f", resuming at step {trainer.state['step']}" if trainer.resumed else ""))
    bar = tqdm(total=config.steps, initial=trainer.state["step"], desc="train", unit="step")

    def report(progress) -> None:
        bar.update(1)
        bar.set_postfix(loss=f"{progress.loss:.3f}", lr=f"{progress.lr:.2e}", sps=f"{progress.samples_per_s:.1f}")

    state = trainer.train(report, max_seconds=max_minutes * 60 if max_minutes else None,
                          until_step=until_step)
    bar.close()
    curve = out / "loss.png"
    drawn = _loss_curve(state["losses"], curve)
    done = "finished" if state["step"] >= config.steps else "stopped early; rerun the same command to resume"
    log(f"step {state['step']}/{config.steps} ({done}), {state['elapsed_s'] / 60:.1f} min of training, "
        f"last loss {state['losses'][-1] if state['losses'] else float('nan'):.3f} -> {out / 'last'}"
        + (f", loss curve {curve}" if drawn else ""))


def register(app: typer.Typer) -> None:
    """Add `mage train` to the app."""
    app.command("train")(train)
