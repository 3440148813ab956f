"""`mage sim HAG [PLAN]`: execute plan text in the symbolic simulator, printing each state as JSON."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Optional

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
    event: Annotated[Optional[list[str]], typer.Option(
        "--event", "-e", help="v2: an exogenous event happens, e.g. water_low (before step 1) or 2:water_low "
                              "(after step 2).")] = None,
) -> int:
    """Run a plan step by step; print {step, action, state} per line; exit 1 on a refusal or a missed goal."""
    from mage_cli.hag.io import load_hag
    from mage_cli.plan.goal import parse_goal, step_states
    from mage_cli.plan.text import parse_plan
    from mage_cli.sim.symbolic.engine import Simulator

    simulator = Simulator(load_hag(hag))
    text, source = read_text_input(plan_file, "plan")
    actions = parse_plan(text, source=source)
    if not actions:  # nothing executed is not a pass: an empty file is a mistake upstream
        raise NoInputError("the plan is empty", where=source, fix="give one action per line, e.g. open(door)")
    state = simulator.from_dict(dict(simulator.resolve_assignment(s) for s in start or []))
    target = parse_goal(simulator, goal) if goal else None  # read before running: a bad goal fails first
    events = _events_by_step(simulator, event or [], len(actions))
    typer.echo(json_line({"step": 0, "action": None, "state": simulator.to_dict(state)}, ensure_ascii=True))
    state = _happen(simulator, state, events.get(0, []), 0)
    visited = [state]  # every state the run passes through (presses one by one, events included), for orderings
    for step, action in enumerate(actions, start=1):
        result = simulator.apply(state, action)
        if not result.ok:
            raise PlanRefusedError(f"{action} refused ({result.refusal.kind}): {result.refusal.message}",
                                   where=f"{source}:{step}", fix="correct this step of the plan")
        visited.extend(step_states(simulator, state, action, result.state))
        state = result.state
        typer.echo(json_line({"step": step, "action": str(action), "state": simulator.to_dict(state)}))
        state = _happen(simulator, state, events.get(step, []), step)
        if state != visited[-1]:  # an event changed the state after the step
            visited.append(state)
    if target is not None:
        if not target.met_by(simulator, visited):
            log(f"goal not reached: {target.explain(simulator, visited)}")
            return 1
        log("goal reached")
    return 0


def _events_by_step(simulator: Any, specs: list[str], steps: int) -> dict[int, list[str]]:
    """`--event` values as step -> event ids: `water_low` happens before step 1, `2:water_low` after step 2."""
    out: dict[int, list[str]] = {}
    for spec in specs:
        when, sep, name = spec.partition(":")
        if not sep:
            when, name = "0", spec
        if not when.strip().isdigit() or int(when) > steps:
            raise NoInputError(f"bad --event {spec!r}", fix=f"write EVENT or STEP:EVENT with STEP from 0 to {steps}")
        out.setdefault(int(when), []).append(simulator.resolve_event(name.strip()))
    return out


def _happen(simulator: Any, state: Any, event_ids: list[str], step: int) -> Any:
    """Apply the events due after `step`, printing {step, event, state} for each."""
    for event_id in event_ids:
        result = simulator.happen(state, event_id)
        if not result.ok:
            raise PlanRefusedError(f"event {event_id} refused ({result.refusal.kind}): {result.refusal.message}",
                                   where=f"--event {step}:{event_id}", fix="let it happen where its condition holds")
        state = result.state
        typer.echo(json_line({"step": step, "event": event_id, "state": simulator.to_dict(state)}))
    return state


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("sim")(sim)
