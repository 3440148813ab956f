"""`mage eval` and `mage bench`: evaluate a planner on mage-bench (resumable, optionally in worker
processes, with rendered observations for planners that look at images), compare runs; build and
verify the benchmark."""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Annotated, List, Optional

import typer

from mage_cli.cli.console import log
from mage_cli.eval.bench import BENCH_VERSION, build_bench, load_bench, verify
from mage_cli.eval.images import Observations, rendering_available
from mage_cli.eval.planners import get_planner
from mage_cli.eval.report import (compare_text, markdown, paper_table, read_summary, run_labels, write_charts,
                                  write_report)
from mage_cli.eval.runner import EvalError, Progress, TrackRunner, open_run
from mage_cli.eval.tracks import summarize, tracks
from mage_cli.fileio import write_text_atomic

bench_app = typer.Typer(help="mage-bench: the frozen benchmark of held-out appliances.", no_args_is_help=True)
eval_app = typer.Typer(help="Evaluate a planner on mage-bench, or compare runs.", invoke_without_command=True)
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


def _progress() -> Progress:
    """A progress callback that logs each track's count to stderr, at most every 5 s and when done."""
    last: dict[str, float] = {}

    def report(track: str, done: int, total: int) -> None:
        now = time.monotonic()
        if track not in last:
            last[track] = now
            if done:
                log(f"{track}: resuming, {done}/{total} records already done")
            return
        if done == total or now - last[track] >= 5.0:
            last[track] = now
            log(f"{track}: {done}/{total}")

    return report


def evaluate(
    ctx: typer.Context,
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
    no_images: Annotated[bool, typer.Option("--no-images", help="Never render observations (planners get the state as text).")] = False,
    images: Annotated[Optional[Path], typer.Option(help="Observation image cache (default OUT/observations, else BENCH/observations).")] = None,
    jobs: Annotated[int, typer.Option(help="Worker processes (appliances split between them; same records).")] = 1,
    fresh: Annotated[bool, typer.Option("--fresh", help="Discard the records of an earlier run in --out instead of resuming.")] = False,
    threads: Annotated[int, typer.Option(help="hf planner: torch threads per worker (0 = the CPUs split over --jobs).")] = 0,
    monitor: Annotated[bool, typer.Option("--monitor/--no-monitor", help="hf planner: follow the plan while the state is as it predicts; ask the model only after a disturbance.")] = True,
) -> None:
    """Run the tracks; print the tables (stdout) and write records, summary.json, report.md and charts to
    --out. A run killed midway resumes when started again with the same options and --out."""
    if ctx.invoked_subcommand is not None:
        return
    if model is not None and planner == "oracle":
        planner = "hf"  # `--model DIR` alone means the checkpoint planner
    if track != "all":
        tracks.get(track)  # unknown names raise with "did you mean"
    names = LANDED_TRACKS if track == "all" else (track.strip().lower().replace("-", "_"),)
    options = {k: v for k, v in (("endpoint", endpoint), ("model", model_name)) if v and planner == "openai"}
    if planner == "hf":
        # one thread per core in all: torch threads of several workers oversubscribe a small CPU badly
        per_worker = threads if threads > 0 else max(1, (os.cpu_count() or 1) // max(1, jobs))
        options = {"path": str(model) if model else None, "constrain": constrain, "temperature": temperature,
                   "threads": per_worker, "monitor": monitor}
    chosen = get_planner(planner, **options)
    cats = tuple(c.strip() for c in categories.split(",")) if categories else ()
    render = not no_images and getattr(chosen, "uses_images", True)
    if render and not rendering_available():
        log("pybullet is not installed: observations go to the planner as text (pip install 'mage-cli[sim]')")
        render = False
    folder = (images or (out or bench) / "observations") if render else None
    if out is not None:
        run = {"planner": planner, "options": {k: str(v) for k, v in options.items()}, "limit": limit,
               "categories": list(cats), "images": render, "benchmark": BENCH_VERSION}
        if open_run(out, run, fresh=fresh):
            log(f"{out}: resuming the earlier run (--fresh to start over)")
    data = load_bench(bench)
    results = {}
    with TrackRunner(data, chosen, jobs=jobs, observations=Observations(folder) if folder else None) as runner:
        for name in names:
            records = runner.run(name, limit=limit, categories=cats, progress=_progress(),
                                 journal=out / f"{name}.records.jsonl" if out is not None else None)
            results[name] = (records, summarize(records))
            typer.echo(paper_table(name, [(planner, results[name][1])]))
            typer.echo(markdown(name, results[name][1]))
        if runner.observations is not None:
            runner.observations.close()
            counts = (f": {runner.observations.renders} drawn, {runner.observations.hits} reused"
                      if runner.jobs == 1 else " (rendered by the workers)")
            log(f"observation images in {folder}{counts}")
    if out is not None:
        path = write_report(out, planner, {"tracks": list(names), "limit": limit, "categories": list(cats),
                                           "images": str(folder) if folder else None, "jobs": jobs,
                                             **({"model": str(model), "constrain": constrain, "temperature": temperature,
                                                 "monitor": monitor}
                                                if planner == "hf" else {})}, results)
        log(f"wrote {path}")


def compare(
    runs: Annotated[List[Path], typer.Argument(help="summary.json files (or eval --out folders), two or more.")],
    out: Annotated[Optional[Path], typer.Option("--out", "-o", help="Also write compare.md and charts here.")] = None,
) -> None:
    """Print runs side by side in the paper's layout, with the change of every total from the first run."""
    if len(runs) < 2:
        raise EvalError("compare needs at least two summaries", fix="mage eval compare A/summary.json B/summary.json")
    summaries = [read_summary(path) for path in runs]
    labels = run_labels(summaries, runs)
    text = compare_text(summaries, labels)
    typer.echo(text)
    if out is not None:
        write_text_atomic(out / "compare.md", text)
        charts = write_charts(out, [(label, s["tracks"]) for label, s in zip(labels, summaries)], prefix="compare-")
        log(f"wrote {out / 'compare.md'}" + (f" and {len(charts)} charts" if charts else ""))


def register(app: typer.Typer) -> None:
    """Add `mage eval` (and `mage eval compare`) and `mage bench` to the app."""
    eval_app.callback(invoke_without_command=True)(evaluate)
    eval_app.command("compare")(compare)
    app.add_typer(eval_app, name="eval")
    app.add_typer(bench_app, name="bench")
