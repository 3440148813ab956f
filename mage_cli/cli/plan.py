"""`mage plan HAG --goal part=state ...`: the simulator's shortest plan, in the paper's plan text."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.fileio import json_line

EXIT_UNREACHABLE = 3  # verdict `unreachable`: no plan exists (the README's exit-code table)
EXIT_UNKNOWN = 4  # verdict `unknown`: the search budget ran out first


def plan(
    hag: Annotated[Path, typer.Argument(help="HAG YAML file.")],
    goal: Annotated[list[str], typer.Option("--goal", "-g", help="Target, e.g. --goal door=open --goal 'timer knob=10min'; numeric variables also take >=, <=, >, < and a..b; "
                                                                  "clauses join with ';', alternatives with '||'; name=a|b is one of, name=* any; "
                                                                  "'A before B' orders (see docs/hag-format.md, Goals).")],
    start: Annotated[Optional[list[str]], typer.Option("--start", "-s", help="Start state changes from the initial state.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print structured actions as JSON lines.")] = False,
    max_expansions: Annotated[Optional[int], typer.Option("--max-states", "--max-expansions", min=1, help="Search budget in expanded states (default: the search's own budget).")] = None,
    time_limit: Annotated[Optional[float], typer.Option("--time-limit", min=0.001, help="Search budget in seconds (default: none).")] = None,
) -> None:
    """Print a shortest plan from the start state to the goal, one action per line.

    The verdict goes to stderr on one line, with its own exit code: `plan` (0), `unreachable` (3: the
    blocking condition and why) or `unknown` (4: the budget, states or time, ran out first)."""
    from mage_cli.hag.io import load_hag
    from mage_cli.plan.text import format_plan
    from mage_cli.sim.symbolic.engine import Simulator
    from mage_cli.errors import GoalUnreachableError, PlanBudgetError
    from mage_cli.plan.goal import parse_goal
    from mage_cli.sim.symbolic.goal_search import plan_for_goal
    from mage_cli.sim.symbolic.numeric_search import presses
    from mage_cli.sim.symbolic.search import DEFAULT_MAX_EXPANSIONS

    sim = Simulator(load_hag(hag))
    begin = sim.from_dict(dict(sim.resolve_assignment(s) for s in start or []))
    target = parse_goal(sim, goal)  # a plain goal plans through shortest_plan as before
    try:
        actions = plan_for_goal(sim, begin, target, max_expansions=max_expansions or DEFAULT_MAX_EXPANSIONS,
                                time_limit=time_limit)
    except GoalUnreachableError as err:
        typer.echo(f"verdict: unreachable: {err.condition}: {err.why}", err=True)
        raise typer.Exit(EXIT_UNREACHABLE) from None
    except PlanBudgetError as err:
        typer.echo(f"verdict: unknown: the {err.budget} budget ran out after {err.states} expanded states "
                   f"and {err.seconds:.2f} s (fix: {err.fix})", err=True)
        raise typer.Exit(EXIT_UNKNOWN) from None
    count = sum(presses(a) for a in actions) if sim.hag.counts_presses else len(actions)
    unit = "press" if sim.hag.counts_presses else "step"
    typer.echo(f"verdict: plan: {count} {unit}{'' if count == 1 else 'es' if unit == 'press' else 's'} "
               f"in {len(actions)} line{'' if len(actions) == 1 else 's'}", err=True)
    if as_json:
        for action in actions:
            typer.echo(json_line(action.to_json()))
    elif actions:
        typer.echo(format_plan(actions))


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("plan")(plan)
