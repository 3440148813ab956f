"""`mage sim HAG [PLAN]`: execute plan text in the symbolic simulator, printing each state as JSON."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import NoInputError, log, read_text_input
from mage_cli.errors import MageError
from mage_cli.fileio import json_line


class PlanRefusedError(MageError):
    """An action of the plan was refused by the simulator."""


def sim(
    hag: Annotated[Path, typer.Argument(help="HAG YAML file.")],
    plan_file: Annotated[Optional[Path], typer.Argument(help="Plan text file, one action per line (default: stdin).")] = None,
    start: Annotated[Optional[list[str]], typer.Option("--start", "-s", help="Start state changes, e.g. door=open.")] = None,
    goal: Annotated[Optional[list[str]], typer.Option("--goal", "-g", help="Check the run against a goal (the language of mage plan --goal; orderings are judged on every state visited).")] = None,
) -> int:
    """Run a plan step by step; print {step, action, state} per line; exit 1 on a refusal or a missed goal."""
    from mage_cli.hag.io import load_hag
    from mage_cli.plan.goal import parse_goal
    from mage_cli.plan.text import parse_plan
    from mage_cli.sim.symbolic.engine import Simulator

    simulator = Simulator(load_hag(hag))
    text, source = read_text_input(plan_file, "plan")
    actions = parse_plan(text, source=source)
    if not actions:  # nothing executed is not a pass: an empty file is a mistake upstream
        raise NoInputError("the plan is empty", where=source, fix="give one action per line, e.g. open(door)")
    state = simulator.from_dict(dict(simulator.resolve_assignment(s) for s in start or []))
    target = parse_goal(simulator, goal) if goal else None  # read before running: a bad goal fails first
    begin = state
    typer.echo(json_line({"step": 0, "action": None, "state": simulator.to_dict(state)}, ensure_ascii=True))
    for step, action in enumerate(actions, start=1):
        result = simulator.apply(state, action)
        if not result.ok:
            raise PlanRefusedError(f"{action} refused ({result.refusal.kind}): {result.refusal.message}",
                                   where=f"{source}:{step}", fix="correct this step of the plan")
        state = result.state
        typer.echo(json_line({"step": step, "action": str(action), "state": simulator.to_dict(state)}))
    if target is not None:
        trajectory = simulator.trajectory(begin, actions)
        if not target.met_by(simulator, trajectory):
            log(f"goal not reached: {target.explain(simulator, trajectory)}")
            return 1
        log("goal reached")
    return 0


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("sim")(sim)
