"""`mage robot`: a Franka Panda in the pybullet appliance scene runs plans with motion primitives.

- `mage robot run HAG --task ... --planner oracle|random|hf|openai --out DIR`: the closed loop;
  `--plan FILE` runs a given plan open loop instead.
- `mage robot reach HAG`: where the arm stands and which parts it reaches.
- `mage robot table --bench DIR --out DIR`: the paper's real-robot table in simulation.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from mage_cli.cli.console import check_input_dir, check_output_dir, log, read_text_input, require_endpoint
from mage_cli.errors import MageError
from mage_cli.extras import requires_extra

robot_app = typer.Typer(help="Drive a simulated Franka Panda with a planner (closed loop) or a plan.",
                        no_args_is_help=True)


class RobotTaskError(MageError):
    """No task could be made from the options given."""


PlannerOpt = Annotated[str, typer.Option("--planner", help="oracle, random, hf (with --model) or openai.")]
ModelOpt = Annotated[Optional[Path], typer.Option("--model", help="A `mage train --out` folder (the hf planner).")]
EndpointOpt = Annotated[Optional[str], typer.Option("--endpoint", help="OpenAI-compatible base URL (--planner openai).")]
ModelNameOpt = Annotated[Optional[str], typer.Option("--model-name", help="Model name for --planner openai.")]
NoiseOpt = Annotated[str, typer.Option("--noise", help="Execution noise: off, low or high.")]
SeedOpt = Annotated[int, typer.Option("--seed", help="Seed of the execution noise.")]


def _planner_options(planner: str, model: Path | None, endpoint: str | None, model_name: str | None) -> dict[str, Any]:
    if planner == "openai":
        require_endpoint("--planner", planner, endpoint)
        return {k: v for k, v in (("endpoint", endpoint), ("model", model_name)) if v}
    if planner == "hf":
        if model is None:
            raise RobotTaskError("--planner hf needs a checkpoint", fix="pass --model RUN (a `mage train --out` folder)")
        check_input_dir(model, "checkpoint", "pass a `mage train --out` folder as --model")
        return {"path": str(model)}
    return {}


def _task(hag: Any, sim: Any, task: str | None, goal: list[str] | None) -> dict[str, Any]:
    """A synthesized task named by id or instruction, or a task of the instruction and --goal."""
    from mage_cli.plan.goal import parse_goal
    from mage_cli.synth.plans import SynthConfig, tasks_for_hag

    if goal:
        parsed = parse_goal(sim, goal)
        return {"id": None, "instruction": task or "; ".join(goal), "initial": {},
                "goal_conditions": parsed.plain() or parsed.to_json(), "plan": []}
    tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=10))
    if task is None:
        if not tasks:
            raise RobotTaskError(f"{hag.id}: no task could be synthesized", fix="give --goal name=value")
        return tasks[0]
    for candidate in tasks:
        if task in (candidate["id"], candidate["instruction"]):
            return candidate
    listed = ", ".join(t["id"] for t in tasks[:5])
    raise RobotTaskError(f"{hag.id}: no synthesized task is {task!r}",
                         fix=f"name one ({listed}, ...) or give the goal with --goal name=value")


@robot_app.command("run")
def run(
    hag_path: Annotated[Path, typer.Argument(metavar="HAG", help="HAG YAML file.")],
    out: Annotated[Path, typer.Option("--out", help="Episode folder: steps.jsonl, episode.json, GIF, sheet.")],
    task: Annotated[Optional[str], typer.Option("--task", help="A synthesized task's id or instruction (the first by default), or the instruction of --goal.")] = None,
    goal: Annotated[Optional[list[str]], typer.Option("--goal", "-g", help="The goal, as `mage plan --goal` takes it.")] = None,
    plan: Annotated[Optional[Path], typer.Option("--plan", help="Run this plan (text, one action per line) open loop; - for stdin.")] = None,
    planner: PlannerOpt = "oracle",
    model: ModelOpt = None,
    endpoint: EndpointOpt = None,
    model_name: ModelNameOpt = None,
    noise: NoiseOpt = "off",
    seed: SeedOpt = 0,
    max_steps: Annotated[Optional[int], typer.Option("--max-steps", min=1, help="Step budget (default: twice the reference plan, plus 4).")] = None,
    gif: Annotated[bool, typer.Option("--gif/--no-gif", help="Record episode.gif (5 frames per simulated second).")] = True,
    gui: Annotated[bool, typer.Option("--gui", help="Open the pybullet window.")] = False,
) -> None:
    """Run one episode; print its summary as JSON (stdout). Exit 1 when the goal was not reached."""
    import json

    from mage_cli.eval.planners import get_planner
    from mage_cli.hag.io import load_hag
    from mage_cli.plan.text import parse_plan
    from mage_cli.robot.noise import noise_level
    from mage_cli.sim.symbolic.engine import Simulator

    check_output_dir(out)
    level = noise_level(noise)
    hag = load_hag(hag_path)
    sim = Simulator(hag)
    chosen = None
    actions = None
    if plan is not None:
        text, _source = read_text_input(None if str(plan) == "-" else plan, "plan")
        actions = list(parse_plan(text))
    else:
        name = "hf" if model is not None and planner == "oracle" else planner  # --model alone: the checkpoint
        chosen = get_planner(name, **_planner_options(name, model, endpoint, model_name))
    episode_task = _task(hag, sim, task, goal)
    with requires_extra("mage robot"):  # pybullet: only once the options are good, before any output
        from mage_cli.robot.episode import EpisodeConfig, run_episode

    config = EpisodeConfig(noise=level, noise_name=noise, seed=seed, max_steps=max_steps,
                           frame_every=48 if gif else 0, gui=gui)
    log(f"{hag.id}: {episode_task['instruction']}")
    episode = run_episode(hag, episode_task, chosen, config, out, plan=actions)
    for k, r in enumerate(episode.results, 1):
        log(f"  {k}. {r.action}: {'ok' if r.ok else r.failure} {r.detail}".rstrip())
    log(f"{'goal reached' if episode.success else 'goal not reached'} ({episode.ended}), completion "
        f"{episode.completion:.0%}; {out}")
    typer.echo(json.dumps(episode.record, sort_keys=True))
    if not episode.success:
        raise typer.Exit(1)


@robot_app.command("reach")
def reach(hag_path: Annotated[Path, typer.Argument(metavar="HAG", help="HAG YAML file.")]) -> None:
    """Print where the Panda stands and, per part, how it is approached and whether it is in reach (JSON
    lines); exit 1 when a part is out of reach."""
    from mage_cli.fileio import json_line
    from mage_cli.hag.io import load_hag

    with requires_extra("mage robot"):
        from mage_cli.robot.world import RobotWorld

    world = RobotWorld(load_hag(hag_path))
    try:
        typer.echo(json_line({"placement": world.placement.to_json()}))
        missing = 0
        for pid, r in world.reach.items():
            missing += not r.ok
            typer.echo(json_line({"part": pid, "primitive": world.touches[pid].kind, "reachable": r.ok,
                                  "ik_error_mm": round(r.error * 1000, 1), "tilt_degrees": r.tilt}))
    finally:
        world.close()
    if missing:
        log(f"{missing} part(s) out of reach")
        raise typer.Exit(1)


@robot_app.command("table")
def table(
    bench: Annotated[Path, typer.Option("--bench", help="Built mage-bench folder (`mage bench build`).")],
    out: Annotated[Path, typer.Option("--out", help="episodes.jsonl (resumable), summary.json, table.md.")],
    planner: Annotated[Optional[list[str]], typer.Option("--planner", help="Planners (repeatable; default oracle, and hf when --model is given).")] = None,
    model: ModelOpt = None,
    noise: Annotated[str, typer.Option("--noise", help="Comma-separated noise levels.")] = "off,high",
    tasks: Annotated[int, typer.Option("--tasks", min=1, help="Tasks per appliance.")] = 10,
    categories: Annotated[Optional[str], typer.Option("--categories", help="Comma-separated categories (default: the paper's six).")] = None,
    seed: SeedOpt = 0,
    jobs: Annotated[int, typer.Option("--jobs", min=1, help="Worker processes.")] = 1,
) -> None:
    """Run the table's episodes (resuming earlier ones in --out); print the Markdown tables."""
    from mage_cli.eval.bench import load_bench
    from mage_cli.executor.base import make_executor
    from mage_cli.robot.noise import noise_level
    from mage_cli.robot.table import TABLE_CATEGORIES, run_table, summarize, table_items, write_summary

    check_output_dir(out)
    check_input_dir(bench, "mage-bench", "run `mage bench build --out DIR`, or pass --bench DIR")
    levels = [n.strip() for n in noise.split(",") if n.strip()]
    for level in levels:
        noise_level(level)
    names = planner or (["oracle", "hf"] if model is not None else ["oracle"])
    planners = [(name, _planner_options(name, model, None, None)) for name in names]
    cats = tuple(c.strip() for c in categories.split(",")) if categories else TABLE_CATEGORIES
    with requires_extra("mage robot"):
        import pybullet  # noqa: F401  (the workers need it: say so before any work)
    data = load_bench(bench)
    items = table_items(data, planners, levels, tasks, seed, cats)
    log(f"{len(items)} episodes ({len(cats)} appliances x {tasks} tasks x {len(planners)} planners x {len(levels)} noise levels)")
    with make_executor("local", jobs=jobs) as executor:
        records = run_table(items, out, executor.map, lambda done, total: log(f"episodes: {done}/{total}"))
    typer.echo(write_summary(out, summarize(records)), nl=False)


def register(app: typer.Typer) -> None:
    """Add the command group to the app."""
    app.add_typer(robot_app, name="robot")
