"""Compiling subgoals into atomic actions with the simulator (fast means-ends, A* as a fallback).

A template's plan skeleton is a list of subgoals ("the popcorn on the turntable", "the power knob
at 80%", "cooking running"). Each is compiled against the current state: the action that moves
the component there is found among the part's own macro actions, and when the simulator refuses
it with a guard or access condition (`Refusal.needs`), that condition is achieved first. This
fills every operation parameter (rotation direction and angle, press count, hold time, wait
duration) from the state difference, in about a millisecond, where a full search would take far
longer. Anything the means-ends step cannot do falls back to `shortest_plan` on that subgoal.
"""

from __future__ import annotations

from typing import Any

from mage_cli.errors import MageError, SearchLimitError
from mage_cli.hag.conditions import holds, value_matches
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import HELD, Simulator, State, StepResult
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.search import shortest_plan
from mage_cli.synth.roles import round_values

MAX_DEPTH = 4
FALLBACK_EXPANSIONS = 300
NUMERIC_EXPANSIONS = 2_000  # a numeric setting with its guards met on the way (press counts are computed)  # a subgoal the means-ends step misses is near; do not search far


class CompileError(MageError):
    """A subgoal could not be compiled into actions."""


class Compiler:
    """Turns subgoals into actions for one simulator, keeping counts of fallbacks."""

    def __init__(self, sim: Simulator) -> None:
        self.sim = sim
        self.fallbacks = 0

    # ----- public
    def achieve(self, state: State, comp: str, value: Any) -> tuple[list[Action], State]:
        """Actions that bring `comp` to `value` from `state`, and the state they lead to."""
        try:
            return self._achieve(state, comp, value, 0)
        except CompileError:
            self.fallbacks += 1
            try:
                actions = shortest_plan(self.sim, state, {comp: value}, max_expansions=FALLBACK_EXPANSIONS)
            except SearchLimitError as err:
                raise CompileError(f"cannot bring {comp} to {value!r}: {err.message}", where=self.sim.hag.id) from None
            end, _, refusal = self.sim.run(state, actions)
            assert refusal is None
            return actions, end

    def achieve_all(self, state: State, goal: dict[str, Any]) -> tuple[list[Action], State]:
        """Achieve each clause in order, then repair any clause a later one undid (search)."""
        actions: list[Action] = []
        for comp, value in goal.items():
            more, state = self.achieve(state, comp, value)
            actions += more
        if not self.sim.satisfies(state, goal):
            self.fallbacks += 1
            more = shortest_plan(self.sim, state, goal, max_expansions=FALLBACK_EXPANSIONS)
            state = self.sim.run(state, more)[0]
            actions += more
        return actions, state

    # ----- means-ends
    def _achieve(self, state: State, comp: str, value: Any, depth: int) -> tuple[list[Action], State]:
        sim = self.sim
        if state[sim.index[comp]] == value:
            return [], state
        if depth > MAX_DEPTH:
            raise CompileError(f"too deep achieving {comp}={value}")
        if comp in sim.parts:
            moves = [(a, {}) for a in self._part_moves(state, comp, value)] + self._effect_moves(state, comp, value)
            return self._first_that_works(state, moves, comp, value, depth)
        if comp in sim.objects:
            return self._object(state, comp, value, depth)
        if comp in sim.numerics:
            return self._numeric(state, comp, value, depth)
        var = sim.variables[comp]
        if var.type == "digits":
            return self._digits(state, comp, value, depth)
        return self._first_that_works(state, self._variable_moves(state, comp, value), comp, value, depth)

    def _first_that_works(self, state: State, candidates: list[tuple[Action, dict[str, Any]]], comp: str, value: Any,
                          depth: int) -> tuple[list[Action], State]:
        """The first candidate that, after its selecting conditions are achieved, brings `comp` to `value`.

        Candidates whose selecting conditions already hold go first: otherwise an edge listed earlier (Start
        from paused) is reached by a detour through the state it needs (start, stop, start)."""
        sim = self.sim
        ready = [c for c in candidates if holds(c[1], lambda comp: state[sim.index[comp]])]
        for action, when in ready + [c for c in candidates if c not in ready]:
            try:
                prefix, here = self._meet(state, when, depth)
                more, result = self._apply(here, action, depth)
            except CompileError:
                continue
            if result.state[self.sim.index[comp]] == value:
                return prefix + more + [action], result.state
        raise CompileError(f"no action brings {comp} to {value!r}")

    def _meet(self, state: State, condition: dict[str, Any], depth: int) -> tuple[list[Action], State]:
        """Achieve every clause of an edge's `when` that does not hold yet."""
        actions: list[Action] = []
        for comp, spec in condition.items():
            if not value_matches(state[self.sim.index[comp]], spec):
                more, state = self._achieve(state, comp, self._value_for(state, comp, spec), depth + 1)
                actions += more
        return actions, state

    def _effect_moves(self, state: State, comp: str, value: str) -> list[tuple[Action, dict[str, Any]]]:
        """Actions of other parts whose edges set `comp` to `value`, with the conditions that select them."""
        moves: list[tuple[Action, dict[str, Any]]] = []
        for part in self.sim.hag.parts:
            for edge in part.edges:
                if edge.effects.set.get(comp) != value:
                    continue
                if edge.action == "hold":
                    moves.append((Action("hold", (part.name, edge.duration or 0)), dict(edge.when)))
                elif edge.action == "press" and not part.stateful:
                    moves.append((Action("press", (part.name, 1)), dict(edge.when)))
                elif part.stateful and edge.target is not None and part.id != comp:
                    moves.extend((a, dict(edge.when)) for a in self._part_moves(state, part.id, edge.target))
                elif not part.stateful:
                    moves.append((Action(edge.action, (part.name,)), dict(edge.when)))
        return moves

    def _apply(self, state: State, action: Action, depth: int) -> tuple[list[Action], StepResult]:
        """Apply `action`, first achieving whatever guard or access condition refuses it."""
        prefix: list[Action] = []
        for _ in range(3):
            result = self.sim.apply(state, action)
            if result.ok:
                return prefix, result
            if result.refusal.needs is None:
                raise CompileError(result.refusal.message)
            comp, spec = result.refusal.needs
            target = self._value_for(state, comp, spec)
            more, state = self._achieve(state, comp, target, depth + 1)
            prefix += more
        raise CompileError(f"{action} stays refused")

    def _value_for(self, state: State, comp: str, spec: Any) -> Any:
        """A value of `comp` meeting `spec`: the initial value when it does, else the first that does."""
        sim = self.sim
        numeric = sim.numerics.get(comp)
        if numeric is not None:  # v2: the initial value when it will do, else the lowest round value that does
            initial = sim.initial_state()[sim.index[comp]]
            found = next((v for v in (initial, *round_values(numeric), *numeric.grid()) if value_matches(v, spec)), None)
            if found is None:
                raise CompileError(f"no value of {comp} meets {spec!r}")
            return found
        domain = sim.domain(comp)
        if domain is None:  # digits: only emptiness is tested in practice
            return "" if value_matches("", spec) else "1"
        initial = sim.initial_state()[sim.index[comp]]
        if value_matches(initial, spec):
            return initial
        for value in domain:
            if value_matches(value, spec):
                return value
        raise CompileError(f"no value of {comp} meets {spec!r}")

    def _part_moves(self, state: State, part_id: str, target: str) -> list[Action]:
        """The part's macro actions from its current state that land on `target` (smallest turn first)."""
        sim = self.sim
        part = sim.parts[part_id]
        label = part.node(target).label
        moves = []
        for action in sim._part_candidates(state, part):
            if action.name in ("rotate", "set") and str(action.args[1]) != label:
                continue
            moves.append(action)
        return sorted(moves, key=lambda a: (a.args[2].degrees if a.name == "rotate" else 0,
                                            a.args[1] if a.name == "press" else 0))

    def _variable_moves(self, state: State, var: str, value: str) -> list[tuple[Action, dict[str, Any]]]:
        """Actions whose edges set `var` to `value`, and waiting when the program's end does."""
        sim = self.sim
        moves = self._effect_moves(state, var, value)
        program = sim.hag.program
        if program is not None and var == program.status and value == "finished":
            moves.append((Action("wait", (sim.program_duration(state) or 0,)), {}))
        if program is not None and var == program.status and value == "running":
            for part in sim.hag.parts:  # rule-started programs: turning the duration part starts them
                if part.id == program.duration.get("part") and part.stateful:
                    moves.extend((a, {}) for a in self._part_moves(state, part.id, part.nodes[-1].id)[:1])
        return moves

    def _digits(self, state: State, var: str, value: str, depth: int) -> tuple[list[Action], State]:
        sim = self.sim
        actions: list[Action] = []
        current = state[sim.index[var]]
        if not value.startswith(current):
            clear = [(Action("press", (p.name, 1)), dict(e.when)) for p in sim.hag.parts for e in p.edges
                     if var in e.effects.clear]
            more, state = self._first_that_works(state, clear, var, "", depth + 1)
            actions += more
            current = ""
        rest = value[len(current):]
        keys = {e.effects.append[var]: p for p in sim.hag.parts for e in p.edges if var in e.effects.append}
        k = 0
        while k < len(rest):
            digit = rest[k]
            run = 1
            while k + run < len(rest) and rest[k + run] == digit:
                run += 1
            if digit not in keys:
                raise CompileError(f"no key types {digit!r} into {var}")
            action = Action("press", (keys[digit].name, run))
            prefix, result = self._apply(state, action, depth)
            actions += prefix + [action]
            state = result.state
            k += run
        return actions, state

    def _numeric(self, state: State, var: str, value: Any, depth: int = 0) -> tuple[list[Action], State]:
        """A v2 numeric variable: the fewest presses among a +/- key pressed N times (N from the numeric
        distance, wrap or clamp) and the digits typed on its keypad; the press-counting search otherwise."""
        found: list[tuple[int, int, list[Action], State]] = []
        for order, attempt in enumerate((self._stepped, self._typed)):
            try:
                actions, end = attempt(state, var, value, depth)
            except CompileError:
                continue
            if end[self.sim.index[var]] == value:
                found.append((sum(presses(a) for a in actions), order, actions, end))
        if found:
            return min(found, key=lambda f: f[:2])[2:]
        try:
            actions = shortest_plan(self.sim, state, {var: value}, max_expansions=NUMERIC_EXPANSIONS)
        except SearchLimitError as err:
            raise CompileError(f"cannot bring {var} to {value!r}: {err.message}", where=self.sim.hag.id) from None
        end, _, refusal = self.sim.run(state, actions)
        if refusal is not None:
            raise CompileError(refusal.message)
        return actions, end

    def _stepped(self, state: State, var: str, value: Any, depth: int) -> tuple[list[Action], State]:
        """press(key, N) on the key whose steps reach `value` in the fewest presses."""
        numeric = self.sim.numerics[var]
        current = state[self.sim.index[var]]
        limit = int(round((numeric.max - numeric.min) / numeric.step)) + 1  # once round the range, and no more
        options: list[tuple[int, Action, dict[str, Any]]] = []
        for part in self.sim.hag.parts:
            for edge in part.edges:
                if edge.action != "press" or part.stateful or not (var in edge.effects.shift or var in edge.effects.add):
                    continue
                here = current
                for count in range(1, limit + 1):
                    here = numeric.shift(here, edge.effects.shift[var]) if var in edge.effects.shift else \
                        numeric.add(here, edge.effects.add[var])
                    if here == value:
                        options.append((count, Action("press", (part.name, count)), dict(edge.when)))
                        break
        options.sort(key=lambda o: o[0])
        if not options:
            raise CompileError(f"no key steps {var} to {value!r}")
        return self._first_that_works(state, [(a, w) for _, a, w in options], var, value, depth)

    def _typed(self, state: State, var: str, value: Any, depth: int) -> tuple[list[Action], State]:
        """The digits of `value` on the variable's keypad, after clearing what is typed unless it is a prefix."""
        numeric = self.sim.numerics[var]
        if numeric.entry is None:
            raise CompileError(f"{var} has no keypad")
        want = numeric.digits_of(value)
        current = state[self.sim.index[var]]
        actions: list[Action] = []
        typed = numeric.digits_of(current)
        if typed and not want.startswith(typed):
            clear = [(Action("press", (p.name, 1)), dict(e.when)) for p in self.sim.hag.parts for e in p.edges
                     if var in e.effects.clear and not p.stateful]
            initial = self.sim.initial_state()[self.sim.index[var]]
            actions, state = self._first_that_works(state, clear, var, initial, depth + 1)
            typed = numeric.digits_of(state[self.sim.index[var]])
        keys = {e.effects.append[var]: p for p in self.sim.hag.parts for e in p.edges if var in e.effects.append}
        rest = want[len(typed):]
        k = 0
        while k < len(rest):
            run = 1
            while k + run < len(rest) and rest[k + run] == rest[k]:
                run += 1
            if rest[k] not in keys:
                raise CompileError(f"no key types {rest[k]!r} into {var}")
            action = Action("press", (keys[rest[k]].name, run))
            prefix, result = self._apply(state, action, depth)
            actions += prefix + [action]
            state = result.state
            k += run
        return actions, state

    def _object(self, state: State, obj: str, value: str, depth: int) -> tuple[list[Action], State]:
        sim = self.sim
        spec = sim.objects[obj]
        actions: list[Action] = []
        held = value.startswith(HELD)
        destination = value[len(HELD):] if held else value
        current = state[sim.index[obj]]
        if not current.startswith(HELD):
            other = sim.held_object(state)
            if other is not None:  # free the gripper where the other object is
                more, state = self._achieve(state, other, state[sim.index[other]][len(HELD):], depth + 1)
                actions += more
            step = Action("pick", (spec.name,))
            prefix, result = self._apply(state, step, depth)
            actions += prefix + [step]
            state = result.state
            current = state[sim.index[obj]]
        where = current[len(HELD):]
        if where != destination:
            step = Action("move", (spec.name, sim.locations[where].name, sim.locations[destination].name))
            prefix, result = self._apply(state, step, depth)
            actions += prefix + [step]
            state = result.state
        if not held:
            step = Action("place", (spec.name, sim.locations[destination].name))
            prefix, result = self._apply(state, step, depth)
            actions += prefix + [step]
            state = result.state
        return actions, state
