"""Elapsed time as state (schema_version 2): the program's clock, its stages, delayed start, keep-warm,
and timers, advanced by `wait(D)` event by event in time order.

The clock lives in components the simulator appends to a v2 HAG's state (their names cannot clash with
ids, which are `[a-z0-9_]+`):

- `program:elapsed`: seconds spent in the program's current phase (the delay, the current stage, the
  keep-warm). The time left is the phase's duration *now* less this, so a setting changed while running
  (+30 s) changes the time left, and a partial wait leaves the program running with less left.
- `program:stage`: the current stage's id, for a program with stages and no `stage` variable.
- `timer:<id>`: seconds a timer has counted, or None while it is not counting.

The status variable says which phase runs: `running`, the delay's status (`delayed`), the keep-warm's
status (`keep_warm`) count; `paused` freezes the clock and keeps it for the resume; any other value
(idle, finished) stops the program and resets its clock.
"""

from __future__ import annotations

from math import ceil
from typing import Any, Callable

from mage_cli.hag.conditions import holds
from mage_cli.hag.model import Effects, Hag, duration_seconds
from mage_cli.hag.program import PAUSED, Expr, seconds

ELAPSED = "program:elapsed"
STAGE = "program:stage"
TIMER = "timer:"
MAX_EVENTS = 1000  # events one wait may process; more means timers that re-arm each other without end
MAX_CANDIDATE_EVENTS = 24  # events ahead for which the planner is offered a wait


class EventLoopError(Exception):
    """A wait met more than MAX_EVENTS events: the HAG's timers or rules restart each other for ever."""


def clock_components(hag: Hag) -> tuple[str, ...]:
    """The components a v2 HAG's clock adds to its state (none for v1, or without program and timers)."""
    if hag.schema_version < 2:
        return ()
    out: list[str] = []
    program = hag.program
    if program is not None:
        out.append(ELAPSED)
        if program.stages and program.stage is None:
            out.append(STAGE)
    out += [TIMER + timer.id for timer in hag.timers]
    return tuple(out)


class Clock:
    """Time-driven semantics of one v2 HAG, bound to its simulator's component index."""

    def __init__(self, sim: Any, refused: type[Exception]) -> None:
        self.sim = sim
        self.refused = refused  # the simulator's refusal: an effect the panel refuses (a digit too many)
        hag = sim.hag
        index = sim.index
        program = hag.program
        self.program = program
        self.timers = tuple((timer, index[TIMER + timer.id]) for timer in hag.timers)
        if program is None:
            return
        self.status = index[program.status]
        self.elapsed = index[ELAPSED]
        stage_comp = program.stage or (STAGE if program.stages else None)
        self.stage = index[stage_comp] if stage_comp else None
        self.stage_ids = tuple(stage.id for stage in program.stages)
        self.stage_idle = sim.variables[program.stage].initial if program.stage else None
        self.remaining = index[program.remaining] if program.remaining else None
        self.delay_status = program.delay.status if program.delay else None
        self.warm_status = program.keep_warm.status if program.keep_warm else None
        self.counting = frozenset(s for s in ("running", self.delay_status, self.warm_status) if s)

    # ----- reading durations
    def _reader(self, work: list[Any] | tuple) -> Callable[[str], Any]:
        index = self.sim.index
        return lambda comp: work[index[comp]]

    def _seconds_of(self, comp: str, value: Any, fmt: str | None) -> int:
        sim = self.sim
        if comp in sim.parts:
            part = sim.parts[comp]
            return duration_seconds(part.node(value).value or 0, part.unit)
        if comp in sim.numerics:  # a duration variable counts seconds; a partial keypad entry none yet
            return int(value) if not isinstance(value, str) else 0
        digits = value or "0"  # a v1 digits variable
        if fmt == "minutes":
            return int(digits) * 60
        if fmt == "seconds":
            return int(digits)
        return int(digits[:-2] or "0") * 60 + int(digits[-2:])

    def seconds(self, expr: Expr, work: list[Any] | tuple) -> int | None:
        """How long `expr` lasts in `work` (None: infinite)."""
        return seconds(expr, self._reader(work), self._seconds_of)

    def total(self, work: list[Any] | tuple) -> int | None:
        """The running program's whole length: its stages added up (None: infinite, or no program)."""
        if self.program is None:
            return None
        total = 0
        for expr in self.program.phases():
            part = self.seconds(expr, work)
            if part is None:
                return None
            total += part
        return total

    def _stage_index(self, work: list[Any] | tuple) -> int:
        value = work[self.stage]
        return self.stage_ids.index(value) if value in self.stage_ids else 0

    def phase_seconds(self, work: list[Any] | tuple) -> int | None:
        """The current phase's length, or None when no phase counts (idle, paused, infinite)."""
        program = self.program
        if program is None:
            return None
        status = work[self.status]
        if status == "running":
            if program.stages:
                return self.seconds(program.stages[self._stage_index(work)].duration, work)
            return self.seconds(program.expr, work) if program.expr is not None else None
        if status == self.delay_status:
            delay = self.seconds(program.delay.duration, work)
            if delay is not None and program.delay.until == "end":
                delay = max(0, delay - (self.total(work) or 0))
            return delay
        if status == self.warm_status:
            return self.seconds(program.keep_warm.duration, work)
        return None

    def time_left(self, work: list[Any] | tuple) -> int | None:
        """Seconds left in the current phase (None when nothing counts down)."""
        phase = self.phase_seconds(work)
        return None if phase is None else max(0, phase - work[self.elapsed])

    # ----- events
    def next_event(self, work: list[Any] | tuple) -> tuple[int, int] | None:
        """(seconds until the next event, which): -1 the program's phase ends, i the i-th timer fires.
        At one instant the program comes first, then timers in the order written."""
        best: tuple[int, int] | None = None
        if self.program is not None:
            left = self.time_left(work)
            if left is not None:
                best = (left, -1)
        for i, (timer, ix) in enumerate(self.timers):
            counted = work[ix]
            if counted is None:
                continue
            after = self.seconds(timer.after, work)
            if after is None:
                continue
            due = max(0, after - counted)
            if best is None or due < best[0]:
                best = (due, i)
        return best

    def _advance(self, work: list[Any], dt: int) -> None:
        if dt <= 0:
            return
        if self.program is not None and self.phase_seconds(work) is not None:
            work[self.elapsed] += dt
        for _, ix in self.timers:
            if work[ix] is not None:
                work[ix] += dt

    def _fire(self, work: list[Any], which: int) -> None:
        sim = self.sim
        if which >= 0:
            timer, ix = self.timers[which]
            work[ix] = None  # once per start: it counts again when restarted
            sim._apply_effects(work, timer.effects)
            return
        program = self.program
        status = work[self.status]
        if status == "running":
            k = self._stage_index(work) if program.stages else 0
            if k + 1 < len(program.stages):
                work[self.stage] = self.stage_ids[k + 1]
                work[self.elapsed] = 0
                return
            sim._apply_effects(work, program.on_finish)
            if program.status not in program.on_finish.set:
                work[self.status] = "finished"
            if self.warm_status is not None and work[self.status] == "finished":
                work[self.status] = self.warm_status
        elif status == self.delay_status:
            work[self.status] = "running"
        elif status == self.warm_status:
            sim._apply_effects(work, program.keep_warm.on_end)
            if work[self.status] == self.warm_status:
                work[self.status] = "idle"

    def _process(self, work: list[Any], which: int) -> None:
        before = tuple(work)
        self._fire(work, which)
        self.sim._apply_rules(work)
        self.sync(before, work, None)

    def wait(self, work: list[Any], duration: int) -> None:
        """Advance everything by `duration` seconds, processing the events inside it in time order (an
        event due exactly at the end is processed)."""
        left = duration
        for _ in range(MAX_EVENTS):
            event = self.next_event(work)
            if event is None or event[0] > left:
                self._advance(work, left)
                self._sync_remaining(work)
                return
            self._advance(work, event[0])
            left -= event[0]
            self._process(work, event[1])
        raise EventLoopError(f"more than {MAX_EVENTS} timed events in one wait")

    def event_times(self, state: tuple) -> list[int]:
        """Seconds from `state` to each of the next instants at which something happens by itself (a
        phase ends, a timer fires), if nothing is pressed meanwhile: the waits worth planning."""
        work = list(state)
        out: list[int] = []
        elapsed = 0
        for _ in range(MAX_CANDIDATE_EVENTS):
            event = self.next_event(work)
            if event is None:
                break
            self._advance(work, event[0])
            elapsed += event[0]
            try:
                self._process(work, event[1])
            except self.refused:
                break  # the wait to this instant is refused; nothing beyond it is worth offering
            if not out or out[-1] != elapsed:
                out.append(elapsed)
        return out

    # ----- keeping the clock consistent after a change
    def sync(self, before: tuple, work: list[Any], part_id: str | None) -> None:
        """After an action (on `part_id`; None for an object action or an event): start, stop or keep the
        program's clock as its status changed, restart timers, and write the time left."""
        if self.program is not None and before[self.status] != work[self.status]:
            self._status_changed(work, before[self.status], work[self.status])
        if self.timers:
            now, then = self._reader(work), self._reader(before)
            for timer, ix in self.timers:
                if not holds(timer.when, now):
                    work[ix] = None
                elif timer.restarts_on(part_id) or (work[ix] is None and not holds(timer.when, then)):
                    work[ix] = 0
        self._sync_remaining(work)

    def _status_changed(self, work: list[Any], old: Any, new: Any) -> None:
        if new == PAUSED or (old == PAUSED and new in self.counting):
            return  # pausing keeps the clock; resuming goes on from where it stopped
        work[self.elapsed] = 0
        if new == "running" or new == self.delay_status:
            if self.stage is not None:
                work[self.stage] = self.stage_ids[0]
            if new == "running" and self.delay_status is not None and old != self.delay_status:
                delay = self.seconds(self.program.delay.duration, work)
                if self.program.delay.until == "end":
                    delay = max(0, (delay or 0) - (self.total(work) or 0))
                if delay:  # a fresh start with a delay set: count the delay down first
                    work[self.status] = self.delay_status
                    self.sim._apply_rules(work)
        elif self.stage is not None:
            work[self.stage] = self.stage_idle

    def _sync_remaining(self, work: list[Any]) -> None:
        if self.program is None or self.remaining is None:
            return
        numeric = self.sim.numerics[self.program.remaining]
        left = self.time_left(work)
        if left is None:
            work[self.remaining] = self.sim.variables[self.program.remaining].initial
            return
        steps = ceil((left - numeric.min) / numeric.step) if left > numeric.min else 0  # 59 s left: "1 min"
        work[self.remaining] = min(numeric.max, numeric.min + steps * numeric.step)

    def settle_initial(self, state: tuple) -> tuple:
        """The power-up state with the timers whose condition holds already counting."""
        work = list(state)
        now = self._reader(work)
        for timer, ix in self.timers:
            work[ix] = 0 if holds(timer.when, now) else None
        self._sync_remaining(work)
        return tuple(work)

    # ----- what waiting can do (for the planners' pre-analysis)
    def effects(self) -> tuple[Effects, ...]:
        """Every effect waiting may apply, with the clock's own writes (the status, the stage, the time
        left) as set/add entries, so the planners' relaxations see them."""
        out: list[Effects] = []
        program = self.program
        if program is not None:
            out.append(program.on_finish)
            if program.keep_warm is not None:
                out.append(program.keep_warm.on_end)
            statuses = ["running", "finished", "idle"] + [s for s in (self.delay_status, self.warm_status) if s]
            out += [Effects(set={program.status: s}) for s in statuses]
            stage_comp = program.stage or (STAGE if program.stages else None)
            if stage_comp is not None and program.stage is not None:
                out += [Effects(set={stage_comp: s}) for s in self.stage_ids]
            if program.remaining is not None:
                out.append(Effects(add={program.remaining: 0}))  # counted down by the clock: no fixed value
        out += [timer.effects for timer, _ in self.timers]
        return tuple(out)
