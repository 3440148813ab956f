"""Shortest plans over the lazily expanded product state space.

A* with an admissible heuristic: parts that only their own actions change (and objects) need at
least their own graph distance each, summed; the other components (variables, parts moved by
effects) need at least one action each, taken as a max. Each macro action (press N, rotate to a
detent, ...) costs 1, so a plan's length is its number of lines.

That is the measure of v1 HAGs, and it is unchanged. A schema_version 2 HAG is planned in presses by
`numeric_search.shortest_plan_in_presses` (numeric variables reached by computed jumps and keypad
entries); `shortest_plan` dispatches on the HAG's version.
"""

from __future__ import annotations

import heapq
import itertools
import time
from functools import lru_cache
from typing import Any, Callable, Hashable, Iterator, Mapping, Sequence

import networkx as nx

from mage_cli.errors import GoalUnreachableError, PlanBudgetError, SearchLimitError
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import HELD, Simulator, State

DEFAULT_MAX_EXPANSIONS = 200_000
FIRST_TRY_S = 0.5  # v2: seconds of search before the full unreachability proof is tried


class _Heuristic:
    """Admissible lower bound on the number of actions from a state to a goal."""

    def __init__(self, sim: Simulator) -> None:
        self.sim = sim
        touched = self._touched_by_effects(sim)
        self.additive = [c for c in sim.components if (c in sim.parts or c in sim.objects) and c not in touched]
        self.distances = {c: self._distances(c) for c in self.additive}
        self._press_tables: dict[str, dict[Any, dict[Any, int]]] | None = None  # v2, built on first use

    @staticmethod
    def _touched_by_effects(sim: Simulator) -> set[str]:
        touched: set[str] = set()
        for part in sim.parts.values():  # with v2 chords (pseudo-parts of the simulator)
            for edge in part.edges:
                touched |= edge.effects.touched()
        for rule in sim.hag.rules:
            touched |= rule.effects.touched()
        touched |= sim.wait_touches()  # the program's end (v1); v2: also keep-warm, timers, the clock
        return touched

    def _distances(self, comp: str) -> dict[Any, dict[Any, int]]:
        graph = nx.DiGraph()
        sim = self.sim
        if comp in sim.parts:
            part = sim.parts[comp]
            graph.add_nodes_from(n.id for n in part.nodes)
            for node in part.nodes:
                # One macro action reaches every node reachable by repeating one action kind.
                for action in dict.fromkeys(e.action for e in part.edges):
                    for target in nx.descendants(self._action_graph(part, action), node.id):
                        graph.add_edge(node.id, target)
        else:
            locs = sim.objects[comp].locations
            for loc in locs:
                graph.add_edge(loc, HELD + loc)
                graph.add_edge(HELD + loc, loc)
                for other in locs:
                    if other != loc:
                        graph.add_edge(HELD + loc, HELD + other)
        return {k: dict(v) for k, v in nx.all_pairs_shortest_path_length(graph)}

    @staticmethod
    def _action_graph(part, action: str) -> nx.DiGraph:
        graph = nx.DiGraph()
        graph.add_nodes_from(n.id for n in part.nodes)
        for edge in part.edges:
            if edge.action == action and edge.source is not None and edge.target is not None:
                if action == "rotate":
                    graph.add_edge(edge.source, edge.target, direction=edge.direction)
                else:
                    graph.add_edge(edge.source, edge.target)
        if action != "rotate":
            return graph
        # A rotation goes one way; reachable = same-direction walks only.
        directed = nx.DiGraph()
        directed.add_nodes_from(graph.nodes)
        for direction in ("clockwise", "counterclockwise"):
            sub = nx.DiGraph([(u, v) for u, v, d in graph.edges(data=True) if d["direction"] == direction])
            for u in sub.nodes:
                for v in nx.descendants(sub, u):
                    directed.add_edge(u, v)
        return directed

    def __call__(self, state: State, goal: Mapping[str, Any]) -> int:
        index = self.sim.index
        additive = 0
        other = 0
        for comp, want in goal.items():
            have = state[index[comp]]
            if have == want:
                continue
            if comp in self.distances:
                additive += self.distances[comp].get(have, {}).get(want, 1)
            else:
                other = max(other, self._bound_other(comp, have, want))
        return max(additive, other)

    def presses(self, state: State, goal: Mapping[str, Any]) -> int:
        """schema_version 2: admissible bound on the presses (each other action one) from `state` to `goal`'s
        clauses on parts, objects and non-numeric variables, from each component's own transition graph
        (`_press_distances`); parts no effect touches add up, the others take the max."""
        tables = self._press_tables
        if tables is None:
            tables = self._press_tables = self._press_distances()
        index = self.sim.index
        additive = other = 0
        for comp, want in goal.items():
            have = state[index[comp]]
            if have == want:
                continue
            table = tables.get(comp)
            if table is not None:
                need = table.get(have, {}).get(want, 1)
            elif comp in self.distances:
                need = self.distances[comp].get(have, {}).get(want, 1)
            else:
                need = self._bound_other(comp, have, want)
            if comp in self.distances:
                additive += need
            else:
                other = max(other, need)
        return max(additive, other)

    def _press_distances(self) -> dict[str, dict[Any, dict[Any, int]]]:
        """Per stateful part and non-numeric variable: value -> value -> fewest presses over the moves of
        `Landmarks.moves` (every other component's conditions ignored)."""
        from mage_cli.sim.symbolic.landmarks import landmarks_for

        landmarks = landmarks_for(self.sim)
        out: dict[str, dict[Any, dict[Any, int]]] = {}
        for comp, moves in landmarks.moves().items():
            graph = nx.DiGraph()
            graph.add_nodes_from(landmarks.domains[comp])
            for src, dst, _, cost in moves:
                if not graph.has_edge(src, dst) or graph[src][dst]["weight"] > cost:
                    graph.add_edge(src, dst, weight=cost)
            out[comp] = {k: dict(v) for k, v in nx.all_pairs_dijkstra_path_length(graph)}
        return out

    def _bound_other(self, comp: str, have: Any, want: Any) -> int:
        var = self.sim.variables.get(comp)
        if var is not None and var.type == "digits":
            if want.startswith(have):
                return len(want) - len(have)
            return max(1, len(want))
        return 1


@lru_cache(maxsize=64)
def _heuristic_for(sim: Simulator) -> _Heuristic:
    return _Heuristic(sim)


def _key(goal: Mapping[str, Any]) -> tuple:
    return tuple(sorted(goal.items()))


def shortest_plan(sim: Simulator, start: State, goal: Mapping[str, Any], *,
                  max_expansions: int = DEFAULT_MAX_EXPANSIONS, time_limit: float | None = None) -> list[Action]:
    """A shortest action sequence from `start` to any state meeting `goal` (deterministic).

    The verdict is typed: a plan (the list), `GoalUnreachableError` (no plan exists: the blocking condition
    and why), or `PlanBudgetError` (`max_expansions` states or `time_limit` seconds spent first); both are
    `SearchLimitError`s. A schema_version 2 goal is first tried on the unreachability abstraction
    (`reachability.prove_unreachable`), so an impossible request is answered without a search.
    """
    for comp in goal:
        if comp not in sim.index:
            raise SearchLimitError(f"goal names unknown component {comp!r}", where=sim.hag.id,
                                   fix=f"use one of: {', '.join(sim.components)}")
    deadline = None if time_limit is None else time.monotonic() + time_limit
    heuristic = _heuristic_for(sim)
    if sim.hag.counts_presses and not sim.satisfies(start, goal):
        _raise_if_blocked(sim, start, goal, quick=True)  # outside the try: its verdict needs no second proof
    try:
        if sim.hag.counts_presses:  # schema_version 2: fewest presses, numeric variables by arithmetic
            return _plan_in_presses(sim, start, goal, max_expansions, heuristic, deadline)
        if sim.satisfies(start, goal):
            return []
        relevant = sim.relevance(goal)
        steps = best_first(sim, start, lambda state: sim.satisfies(state, goal), lambda state: heuristic(state, goal),
                           lambda state: (((action,), nxt, 1) for action, nxt in sim.successors(state, relevant)),
                           _abstraction(sim, goal), max_expansions, deadline=deadline)
    except PlanBudgetError:
        # v1 goals meet the abstraction only when the search gave up, and only its quick form: synthesis
        # asks for many plans and must not pay for long proofs
        _raise_if_blocked(sim, start, goal, quick=not sim.hag.counts_presses)
        raise
    except GoalUnreachableError as err:
        if err.proved:  # the abstraction's verdict, from the search's checkpoint: said once is enough
            raise
        _raise_if_blocked(sim, start, goal, quick=not sim.hag.counts_presses)  # its words, where it finds them
        condition = " and ".join(_clause_text(sim, c, s) for c, s in goal.items())
        raise GoalUnreachableError(f"no plan reaches {condition}: {err.why}", condition=condition, why=err.why,
                                   where=sim.hag.id, fix=err.fix) from None
    return [action for step in steps for action in step]


def _plan_in_presses(sim: Simulator, start: State, goal: Mapping[str, Any], max_expansions: int,
                     heuristic: _Heuristic, deadline: float | None) -> list[Action]:
    """The v2 search, with the full unreachability proof run once the search has taken `FIRST_TRY_S`: an
    impossible request is answered in the proof's time, not the budget's, and a plan found sooner pays
    nothing for it. The proof ends the search or changes nothing in it, so the plan is deterministic."""
    from mage_cli.sim.symbolic.numeric_search import shortest_plan_in_presses

    return shortest_plan_in_presses(sim, start, goal, max_expansions=max_expansions, lines_bound=heuristic,
                                    abstract=_abstraction(sim, goal), deadline=deadline,
                                    checkpoint=(time.monotonic() + FIRST_TRY_S, lambda: _raise_if_blocked(sim, start, goal)))


def _clause_text(sim: Simulator, comp: str, spec: Any) -> str:
    from mage_cli.sim.symbolic.reachability import prover

    return prover(sim).clause_text(comp, spec)


def _raise_if_blocked(sim: Simulator, start: State, goal: Mapping[str, Any], *, quick: bool = False) -> None:
    """Raise GoalUnreachableError when the abstraction proves `goal` unreachable from `start` (`quick`: the
    cheap proof tried before a search; the full one when the search gave up)."""
    from mage_cli.sim.symbolic.reachability import prove_unreachable

    blocked = prove_unreachable(sim, start, goal, quick=quick)
    if blocked is not None:
        raise GoalUnreachableError(f"no plan reaches {blocked.condition}: {blocked.why}", condition=blocked.condition,
                                   why=blocked.why, where=sim.hag.id,
                                   fix="drop or change one of those goal clauses", proved=True) from None


Step = tuple[Action, ...]


def best_first(sim: Simulator, start: State, is_goal: Callable[[State], bool], h: Callable[[State], float],
               successors: Callable[[State], Iterator[tuple[Step, State, int]]], abstract: Callable[[State], Hashable],
               max_expansions: int, *, deadline: float | None = None,
               checkpoint: tuple[float, Callable[[], None]] | None = None,
               refine: Sequence[tuple[int, bool, Callable[[], Callable[[State], float] | None]]] = ()) -> list[Step]:
    """A* from `start` to a state where `is_goal` holds: the steps (each a tuple of actions) of a cheapest path.

    `successors(state)` gives (step, next state, cost); states equal under `abstract` are one search
    node. Ties go to the deeper node, then to the order pushed, so the result is deterministic; both
    planners (lines for v1, presses for v2) share this loop. Search states are opaque here: a caller may
    search a product of simulator states and its own bookkeeping (a goal monitor, say).

    Raises PlanBudgetError after `max_expansions` expanded states or past `deadline` (a `time.monotonic()`
    instant), and GoalUnreachableError when every state reachable through `successors` was expanded.
    `checkpoint` (instant, call): once past the instant, the call runs once, between two expansions (it may
    raise to end the search with its verdict). `refine`: stages (expansions, checkpoint first, call), in
    order; after that many expansions the call may return a stronger admissible heuristic (a costly one a
    short search need not pay for); the frontier is re-ranked by it and the search goes on (a count, not a
    time: the plan is deterministic). A stage marked so runs a pending checkpoint first (its verdict may
    cost less than the bound).
    """
    counter = itertools.count()
    began = time.monotonic()
    best_g = {abstract(start): 0}
    parent: dict[State, tuple[State, Step]] = {}
    frontier = [(h(start), 0, next(counter), start)]
    stale = 0  # entries pushed before this counter were ranked by an earlier, weaker heuristic
    expansions = 0
    while frontier:
        rank, neg_g, order, state = heapq.heappop(frontier)
        g = -neg_g
        if g > best_g.get(abstract(state), g):
            continue
        if is_goal(state):
            return _path(parent, state)
        if order < stale:  # ranked by a weaker bound: rank it again by the current one before expanding it
            f = g + h(state)
            if f > rank:
                heapq.heappush(frontier, (f, neg_g, next(counter), state))
                continue
        expansions += 1
        if refine and expansions > refine[0][0]:
            if refine[0][1] and checkpoint is not None:
                call, checkpoint = checkpoint[1], None
                call()
            stronger, refine = refine[0][2](), refine[1:]
            if stronger is not None:
                # the frontier keeps its ranks, lower bounds of the new ones: each is ranked again when popped
                h, stale = stronger, next(counter)
                heapq.heappush(frontier, (g + h(state), neg_g, stale, state))
                continue
        if expansions > max_expansions:
            raise PlanBudgetError(f"no plan found within {max_expansions} expanded states (verdict unknown)",
                                  budget="states", states=max_expansions, seconds=time.monotonic() - began,
                                  where=sim.hag.id, fix="raise the states budget (--max-states, max_expansions), or check that the goal is reachable")
        now = time.monotonic() if expansions & 63 == 1 and (deadline or checkpoint) else None  # every 64th
        if checkpoint is not None and now is not None and now > checkpoint[0]:
            call, checkpoint = checkpoint[1], None
            call()
        if deadline is not None and now is not None and now > deadline:
            seconds = time.monotonic() - began
            raise PlanBudgetError(f"no plan found within the time limit ({seconds:.2f} s, {expansions} expanded "
                                  f"states; verdict unknown)", budget="time", states=expansions, seconds=seconds,
                                  where=sim.hag.id, fix="raise the time limit (--time-limit, time_limit), or check that the goal is reachable")
        for step, nxt, cost in successors(state):
            total = g + cost
            key = abstract(nxt)
            if total < best_g.get(key, total + 1):
                best_g[key] = total
                parent[nxt] = (state, step)
                heapq.heappush(frontier, (total + h(nxt), -total, next(counter), nxt))
    why = f"all {expansions} states reachable from the start through the actions that matter were searched; none meets it"
    raise GoalUnreachableError(f"the goal is unreachable from this state: {why}", condition="the goal", why=why,
                               where=sim.hag.id, fix="check irreversible edges and guards, or pick another goal")


def _only_emptiness_tested(sim: Simulator, var: str) -> bool:
    for cond in sim.hag.conditions():
        spec = cond.get(var)
        if spec is not None and spec not in ("", {"not": ""}):
            return False
    return True


def _abstraction(sim: Simulator, goal: Mapping[str, Any]) -> Callable[[State], Hashable]:
    """A bisimulation key for search (states with one key have the same plans, at the same costs):
    - components nothing relevant to the goal reads (`Relevance.reads`: no guard, selector, interlock, rule,
      duration or refusal of an action that matters) are dropped: the clock's hours while the goal is a
      cooking time, say, whatever the same key sets them to;
    - digits typed on a keypad that the goal does not name and that the appliance only tests for emptiness
      differ only by their length (any digits start the program)."""
    reads = sim.relevance(goal).reads
    kept = [i for i, comp in enumerate(sim.components) if comp in reads or comp in goal]
    lengths = {sim.index[v.id] for v in sim.hag.variables
               if v.type == "digits" and v.id not in goal and _only_emptiness_tested(sim, v.id)}
    if len(kept) == len(sim.components) and not lengths:
        return lambda state: state
    if not lengths:
        return lambda state: tuple([state[i] for i in kept])

    def key(state: State) -> Hashable:
        return tuple([len(state[i]) if i in lengths else state[i] for i in kept])

    return key


def _path(parent: dict[State, tuple[State, Step]], state: State) -> list[Step]:
    steps: list[Step] = []
    while state in parent:
        state, step = parent[state]
        steps.append(step)
    return steps[::-1]


def distance(sim: Simulator, start: State, goal: Mapping[str, Any], **kwargs: Any) -> int:
    """Length of a shortest plan from `start` to `goal`."""
    return len(shortest_plan(sim, start, goal, **kwargs))


def reachable_graph(sim: Simulator, start: State | None = None, limit: int = 10_000) -> nx.DiGraph:
    """The reachable product space from `start` as a networkx graph, expanded breadth-first up to `limit` states."""
    start = start if start is not None else sim.initial_state()
    graph = nx.DiGraph()
    graph.add_node(start)
    queue = [start]
    for state in queue:
        if graph.number_of_nodes() >= limit:
            break
        for action, nxt in sim.successors(state):
            if nxt not in graph:
                queue.append(nxt)
            graph.add_edge(state, nxt, action=str(action))
    return graph
