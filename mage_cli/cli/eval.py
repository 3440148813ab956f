"""`mage eval` and `mage bench`: evaluate a planner on mage-bench; build and verify the benchmark."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import log
from mage_cli.eval.bench import build_bench, load_bench, verify
from mage_cli.eval.planners import get_planner
from mage_cli.eval.report import markdown, write_report
from mage_cli.eval.tracks import run_track, summarize, tracks

bench_app = typer.Typer(help="mage-bench: the frozen benchmark of held-out appliances.", no_args_is_help=True)
LANDED_TRACKS = ("grounding", "open_loop", "closed_loop", "sequential")


@bench_app.command("build")
def bench_build(out: Annotated[Path, typer.Option("--out", "-o", help="Folder to write mage-bench into.")] = Path("build/mage-bench")) -> None:
    """Rebuild mage-bench deterministically and check it against the committed checksums."""
    build_bench(out)
    verify(out)
    log(f"mage-bench written to {out} and verified")


@bench_app.command("verify")
def bench_verify(root: Annotated[Path, typer.Argument(help="A built mage-bench folder.")]) -> None:
    """Compare a built benchmark with the committed checksums."""
    verify(root)
    log(f"{root}: matches the committed checksums")


def evaluate(
    track: Annotated[str, typer.Option(help="grounding, open_loop, closed_loop, sequential, or all.")] = "all",
    planner: Annotated[str, typer.Option(help="Planner name: random, oracle, or a plug-in.")] = "oracle",
    model: Annotated[Optional[Path], typer.Option(help="A checkpoint directory (the `hf` planner).")] = None,
    bench: Annotated[Path, typer.Option(help="Built mage-bench folder (`mage bench build`).")] = Path("build/mage-bench"),
    out: Annotated[Optional[Path], typer.Option(help="Write records, summary.json and report.md here.")] = None,
    limit: Annotated[Optional[int], typer.Option(help="Only the first N queries per track.")] = None,
    categories: Annotated[Optional[str], typer.Option(help="Comma-separated categories.")] = None,
    endpoint: Annotated[Optional[str], typer.Option(help="OpenAI-compatible base URL for --planner openai.")] = None,
    model_name: Annotated[Optional[str], typer.Option("--model-name", help="Model name for --planner openai.")] = None,
    constrain: Annotated[str, typer.Option(help="hf planner decoding: none, grammar or state (see `mage train`).")] = "state",
    temperature: Annotated[float, typer.Option(help="hf planner sampling temperature (0 = greedy).")] = 0.1,
) -> None:
    """Run the tracks; print the markdown tables (stdout) and write the report files."""
    if model is not None and planner == "oracle":
        planner = "hf"  # `--model DIR` alone means the checkpoint planner
    if track != "all":
        tracks.get(track)  # unknown names raise with "did you mean"
    names = LANDED_TRACKS if track == "all" else (track.strip().lower().replace("-", "_"),)
    options = {k: v for k, v in (("endpoint", endpoint), ("model", model_name)) if v and planner == "openai"}
    if planner == "hf":
        options = {"path": str(model) if model else None, "constrain": constrain, "temperature": temperature}
    chosen = get_planner(planner, **options)
    data = load_bench(bench)
    cats = tuple(c.strip() for c in categories.split(",")) if categories else ()
    results = {}
    for name in names:
        records = run_track(name, data, chosen, limit=limit, categories=cats)
        results[name] = (records, summarize(records))
        typer.echo(markdown(name, results[name][1]))
    if out is not None:
        path = write_report(out, planner, {"tracks": list(names), "limit": limit, "categories": list(cats),
                                             **({"model": str(model), "constrain": constrain, "temperature": temperature}
                                                if planner == "hf" else {})}, results)
        log(f"wrote {path}")


def register(app: typer.Typer) -> None:
    """Add `mage eval` and `mage bench` to the app."""
    app.command("eval")(evaluate)
    app.add_typer(bench_app, name="bench")
