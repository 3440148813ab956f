"""`mage plan HAG --goal part=state ...`: the simulator's shortest plan, in the paper's plan text."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.fileio import json_line


def plan(
    hag: Annotated[Path, typer.Argument(help="HAG YAML file.")],
    goal: Annotated[list[str], typer.Option("--goal", "-g", help="Target, e.g. --goal door=open --goal 'timer knob=10min'; numeric variables also take >=, <=, >, < and a..b; "
                                                                  "clauses join with ';', alternatives with '||'; name=a|b is one of, name=* any; "
                                                                  "'A before B' orders (see docs/hag-format.md, Goals).")],
    start: Annotated[Optional[list[str]], typer.Option("--start", "-s", help="Start state changes from the initial state.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print structured actions as JSON lines.")] = False,
    max_expansions: Annotated[Optional[int], typer.Option(min=1, help="Search budget in expanded states (default: the search's own budget).")] = None,
) -> None:
    """Print a shortest plan from the start state to the goal, one action per line."""
    from mage_cli.hag.io import load_hag
    from mage_cli.plan.text import format_plan
    from mage_cli.sim.symbolic.engine import Simulator
    from mage_cli.plan.goal import parse_goal
    from mage_cli.sim.symbolic.goal_search import plan_for_goal
    from mage_cli.sim.symbolic.search import DEFAULT_MAX_EXPANSIONS

    sim = Simulator(load_hag(hag))
    begin = sim.from_dict(dict(sim.resolve_assignment(s) for s in start or []))
    target = parse_goal(sim, goal)  # a plain goal plans through shortest_plan as before
    actions = plan_for_goal(sim, begin, target, max_expansions=max_expansions or DEFAULT_MAX_EXPANSIONS)
    if as_json:
        for action in actions:
            typer.echo(json_line(action.to_json()))
    elif actions:
        typer.echo(format_plan(actions))


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("plan")(plan)
