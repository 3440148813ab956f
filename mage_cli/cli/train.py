"""`mage train`: the AppliancePlan model on a dataset from `mage dataset build` (resumable)."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import check_input_dir, check_output_dir, log
from mage_cli.cli.options import derive
from mage_cli.errors import MageError
from mage_cli.extras import check_installed, requires_extra
from mage_cli.fileio import write_bytes_atomic
from mage_cli.train.config import TrainConfig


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


@derive
def train(
    config: TrainConfig,
    max_minutes: Annotated[Optional[float], typer.Option(min=0.0, help="Stop (and checkpoint) after this many minutes; rerun to resume.")] = None,
    until_step: Annotated[Optional[int], typer.Option(min=1, help="Stop (and checkpoint) at this step; rerun to resume.")] = None,
) -> None:
    """Train on the six objectives (grounding, open loop, closed loop + alignment, key steps, part state)."""
    check_installed("mage train", "torch", "transformers")
    # every path is checked before torch is even imported: a bad --out must not cost a training run
    for option, value in (("--lr", config.lr), ("--max-minutes", max_minutes)):
        if value is not None and value <= 0:  # typer's min= is inclusive; zero would train nothing
            raise typer.BadParameter(f"{value} is not > 0", param_hint=f"'{option}'")
    out = Path(config.out)
    check_input_dir(Path(config.dataset), "dataset", "pass the folder of `mage dataset build --out`")
    check_output_dir(out)
    base = Path(config.base) if config.base else None
    if base is not None and not base.is_dir():  # a missing local path must not turn into a hub download
        raise TrainSetupError("no such local checkpoint folder" if not base.exists() else "not a folder",
                              where=str(base), fix="pass a local Qwen2.5-VL checkpoint folder as --base, or leave it out")
    from tqdm import tqdm

    with requires_extra("mage train"):
        from mage_cli.train.loop import Trainer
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
