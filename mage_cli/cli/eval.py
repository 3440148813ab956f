"""`mage eval` and `mage bench`: evaluate a planner on mage-bench (resumable, optionally in worker
processes, with rendered observations for planners that look at images), compare runs; build and
verify the benchmark."""

from __future__ import annotations

import time
from contextlib import nullcontext
from pathlib import Path
from typing import Annotated, Callable, List, Optional

import typer

from mage_cli.cli.console import check_input_dir, check_output_dir, log, require_endpoint
from mage_cli.cli.options import derive
from mage_cli.errors import MageError
from mage_cli.eval.config import EvalConfig
from mage_cli.executor.config import ExecutorOptions

bench_app = typer.Typer(help="mage-bench: the frozen benchmark of held-out appliances.", no_args_is_help=True)
eval_app = typer.Typer(help="Evaluate a planner on mage-bench, or compare runs.", invoke_without_command=True)
LANDED_TRACKS = ("grounding", "open_loop", "closed_loop", "sequential")


class CheckpointError(MageError):
    """A --model folder is not a loadable checkpoint."""


@bench_app.command("build")
@derive
def bench_build(run: ExecutorOptions,
                out: Annotated[Path, typer.Option("--out", "-o", help="Folder to write mage-bench into.")] = Path("build/mage-bench"),
                jobs: Annotated[int, typer.Option(min=1, help="Worker processes (instances split between them; same "
                                                              "bytes).")] = 1) -> None:
    """Rebuild mage-bench deterministically and check it against the committed checksums."""
    from mage_cli.eval.bench import build_bench, verify

    check_output_dir(out)
    run.check()
    with run.open(jobs) as executor:
        build_bench(out, executor)
    verify(out)
    log(f"mage-bench written to {out} and verified")


@bench_app.command("verify")
def bench_verify(root: Annotated[Path, typer.Argument(help="A built mage-bench folder.")],
                 version: Annotated[Optional[str], typer.Option(
                     "--version", help="Check as this mage-bench version (default: its manifest's, else the "
                                       "current one).")] = None) -> None:
    """Compare a built benchmark with the committed checksums of its version."""
    from mage_cli.eval.bench import verify

    check_input_dir(root, "mage-bench", "run `mage bench build --out DIR` first")
    matched = verify(root, version)
    log(f"{root}: matches the committed checksums of {matched}")


def _progress() -> Callable[[str, int, int], None]:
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


@derive
def evaluate(ctx: typer.Context, config: EvalConfig) -> None:
    """Run the tracks; print the tables (stdout) and write records, summary.json, report.md and charts to
    --out. A run killed midway resumes when started again with the same options and --out."""
    if ctx.invoked_subcommand is not None:
        return
    from mage_cli.eval.bench import load_bench, resolve_version
    from mage_cli.eval.images import Observations, rendering_available
    from mage_cli.eval.planners import get_planner
    from mage_cli.eval.report import markdown, paper_table, write_report
    from mage_cli.eval.runner import PlannerSpec, TrackRunner, check_concurrency, open_run
    from mage_cli.eval.tracks import summarize, tracks

    # every check before any work: a bad option must not cost a model load or a half-written run
    # (--categories is checked as the config is built: unknown and library-only names are refused)
    out, bench, model, planner, cats = config.out, config.bench, config.hf.path, config.planner, config.categories
    check_output_dir(out)
    check_output_dir(config.images, "--images")
    if planner == "openai":
        require_endpoint("--planner", planner, config.openai.endpoint)
    if model is not None:
        check_input_dir(model, "checkpoint", "pass a `mage train --out` folder (its last/ checkpoint) as --model")
    check_input_dir(bench, "mage-bench", "run `mage bench build --out DIR`, or pass --bench DIR")
    version = resolve_version(bench, config.bench_version)  # an unknown --bench-version is refused before any work
    track = config.track
    if track != "all":
        tracks.get(track)  # unknown names raise with "did you mean"
    names = LANDED_TRACKS if track == "all" else (track.strip().lower().replace("-", "_"),)
    config.run.check()  # unknown names: "did you mean"
    local = config.run.is_local()
    options = config.planner_options()
    try:
        chosen = get_planner(planner, **options)
    except (OSError, ValueError) as err:  # transformers/json on a folder of junk (UnicodeDecodeError is a ValueError)
        raise CheckpointError(f"not a loadable checkpoint ({type(err).__name__}: {' '.join(str(err).split())[:160]})",
                              where=str(model) if model else planner,
                              fix="pass the folder `mage train --out` wrote (or its last/ checkpoint)") from None
    check_concurrency(chosen, config.concurrency, distributed=not local)
    render = not config.no_images and getattr(chosen, "uses_images", True)
    if render and not rendering_available():
        log("pybullet is not installed: observations go to the planner as text (pip install 'mage-cli[sim]')")
        render = False
    folder = (config.images or (out or bench) / "observations") if render else None
    if out is not None:
        run = {"planner": planner, "options": {k: str(v) for k, v in options.items()}, "limit": config.limit,
               "categories": list(cats), "images": render, "benchmark": version}
        if open_run(out, run, fresh=config.fresh):
            log(f"{out}: resuming the earlier run (--fresh to start over)")
    data = load_bench(bench, version)
    results = {}
    executor = None if local else config.run.open(config.jobs)  # local: the forked workers of --jobs
    runner = TrackRunner(data, chosen, jobs=config.jobs, observations=Observations(folder) if folder else None,
                         executor=executor, spec=PlannerSpec(planner, options), concurrency=config.concurrency)
    with runner, executor if executor is not None else nullcontext():
        for name in names:
            records = runner.run(name, limit=config.limit, categories=cats, progress=_progress(),
                                 journal=out / f"{name}.records.jsonl" if out is not None else None)
            results[name] = (records, summarize(records))
            typer.echo(paper_table(name, [(planner, results[name][1])]))
            typer.echo(markdown(name, results[name][1]))
        if runner.observations is not None:
            runner.observations.close()
            counts = (f": {runner.observations.renders} drawn, {runner.observations.hits} reused"
                      if runner.jobs == 1 and executor is None else " (rendered by the workers)")
            log(f"observation images in {folder}{counts}")
    if out is not None:
        hf = config.hf
        path = write_report(out, planner, {"tracks": list(names), "limit": config.limit, "categories": list(cats),
                                           "images": str(folder) if folder else None, "jobs": config.jobs,
                                           "executor": config.run.executor, "concurrency": config.concurrency,
                                           **({"model": str(model), "constrain": hf.constrain,
                                               "temperature": hf.temperature, "monitor": hf.monitor}
                                              if planner == "hf" else {})}, results, benchmark=data.version)
        log(f"wrote {path}")


def compare(
    runs: Annotated[List[Path], typer.Argument(help="summary.json files (or eval --out folders), two or more.")],
    out: Annotated[Optional[Path], typer.Option("--out", "-o", help="Also write compare.md and charts here.")] = None,
) -> None:
    """Print runs side by side in the paper's layout, with the change of every total from the first run."""
    from mage_cli.eval.report import compare_text, read_summary, run_labels, write_charts
    from mage_cli.eval.runner import EvalError
    from mage_cli.cli.console import check_output_dir
    from mage_cli.fileio import write_text_atomic

    check_output_dir(out)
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
