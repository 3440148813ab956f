"""Grammar-constrained decoding: the model may only write well-formed actions over the appliance's parts,
states, objects and locations, so no plan fails on syntax or on a part that does not exist.

Three levels (`constrain=`):

- `none`: free generation;
- `grammar`: each line is one of the actions the manual's appliance allows in *some* state (gathered by
  walking the appliance's state space), so names, labels and parameters are always well-formed;
- `state`: each line is one of the actions allowed in the *current* state, tracked by applying the
  lines already written to the state the observation shows; rotation angles and press counts then
  always land on a position the manual defines.

On a schema_version 2 HAG (numeric variables, plans counted in presses) a press count is a number, not a
position: `press(timer +, 51)`. There `state` allows every press count the simulator accepts that leads
somewhere new, found by pressing once more until a press is refused or brings nothing new (an end of a
clamped range, once round a wrapping one, a full keypad field), so the counts of a stepper run up to the
distance to its end (or the size of its ring); keypad digits are those the field still takes; hold
durations are those the manual names. Every such line is allowed, not only the first one found per next
state. `grammar` adds to the walked actions the press counts a stepper can take in some state (the
length of its range in its steps, a keypad field's digits).

Each line is tokenized on its own (as in training, see `encode_lines`) and the allowed lines form a
token trie; after a complete line the model may write a newline (another action) or end the answer.
"""

from __future__ import annotations

import math
import re
from collections import deque
from typing import Any, Callable, Sequence

from transformers import PreTrainedTokenizerFast

from mage_cli.errors import MageError
from mage_cli.hag.model import Hag, Part
from mage_cli.hag.numeric import Numeric
from mage_cli.plan.action import Action
from mage_cli.plan.text import parse_action
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.train.tokenizer import newline_id

CONSTRAINTS = ("none", "grammar", "state")
BOX = re.compile(r"\[\d{1,3}, \d{1,3}, \d{1,3}, \d{1,3}\]")
MAX_PRESSES = 10_000  # the longest press walk: a safety cap, above any one range a panel steps through


class TokenTrie:
    """Token sequences of allowed lines."""

    def __init__(self) -> None:
        self.root: dict[int, Any] = {}

    def add(self, ids: Sequence[int]) -> None:
        """Add one line's tokens."""
        node = self.root
        for token in ids:
            node = node.setdefault(token, {})
        node[-1] = {}  # end-of-line marker

    def step(self, prefix: Sequence[int]) -> tuple[list[int], bool] | None:
        """(next allowed tokens, whether `prefix` is a whole line), or None when `prefix` is off the trie."""
        node = self.root
        for token in prefix:
            if token not in node:
                return None
            node = node[token]
        return [t for t in node if t != -1], -1 in node


def reachable_actions(sim: Simulator, start: State, limit: int = 4000) -> list[str]:
    """Every action allowed in some state reachable from `start` (breadth first, at most `limit` states);
    on a v2 HAG also every press count its steppers and keypads can take (see `press_counts`)."""
    seen, queue, actions = {start}, deque([start]), set()
    while queue and len(seen) <= limit:
        state = queue.popleft()
        for action, after in sim.successors(state):
            actions.add(str(action))
            if after not in seen:
                seen.add(after)
                queue.append(after)
    if sim.hag.counts_presses:
        for part in sim.hag.parts:
            actions.update(str(Action("press", (part.name, n))) for n in range(1, press_counts(sim.hag, part) + 1))
    return sorted(actions)


def press_counts(hag: Hag, part: Part) -> int:
    """An upper bound on the presses of momentary `part` that can each change something, over all states
    (0 for a part without press edges): the steps across its variable's range (less one, once round a
    wrapping ring) or a keypad field's digits, plus one for each other press edge (Start, then +30 s)."""
    if part.stateful:
        return 0
    longest, others = 0, 0
    for edge in part.edges:
        if edge.action != "press":
            continue
        effects = edge.effects
        runs = [_run_length(hag.numerics[comp], hag.numerics[comp].step * n) for comp, n in effects.shift.items()]
        runs += [_run_length(hag.numerics[comp], amount) for comp, amount in effects.add.items()]
        runs += [hag.numerics[comp].max_digits for comp in effects.append if comp in hag.numerics]
        if runs:
            longest = max(longest, *runs)
        else:
            others += 1
    return min(longest + others, MAX_PRESSES)


def _run_length(numeric: Numeric, amount: int | float) -> int:
    """How many presses moving `numeric` by `amount` each can change it in a row: to the far end of a
    clamped range (from an empty keypad field when it has one), or once round a wrapping one."""
    steps = max(1, int(round(abs(amount) / numeric.step)))
    if numeric.at_end == "wrap":
        ring = int(round((numeric.max - numeric.min) / numeric.step)) + 1
        return ring // math.gcd(ring, steps) - 1 + (1 if numeric.lowest < numeric.min else 0)
    return math.ceil((numeric.max - numeric.lowest) / abs(amount))


def press_walk(sim: Simulator, state: State, part: Part) -> list[tuple[Action, State]]:
    """(`press(part, N)`, the state after it) for N = 1, 2, ... while each further press is accepted and
    leads to a state the walk has not been in (so it stops at a clamped end, once round a wrapping range,
    at a full keypad field, or at a guard). Pressing N times is pressing once N times over."""
    out: list[tuple[Action, State]] = []
    seen, current = {state}, state
    one = Action("press", (part.name, 1))
    for count in range(1, MAX_PRESSES + 1):
        result = sim.apply(current, one)
        if not result.ok or result.state in seen:
            break
        current = result.state
        seen.add(current)
        out.append((Action("press", (part.name, count)), current))
    return out


def legal_actions(sim: Simulator, state: State) -> list[tuple[Action, State]]:
    """Every action the simulator accepts in `state` that changes it, with the state it leads to, for a
    v2 HAG: the simulator's candidates (knobs, doors, holds of the durations the manual names, objects,
    waiting) with the presses of momentary parts replaced by their press walks."""
    out: list[tuple[Action, State]] = []
    walked = set()
    for action in sim.candidate_actions(state):
        part = sim.resolve_part(str(action.args[0])) if action.name == "press" else None
        if part is not None and not part.stateful:
            if part.id not in walked:
                walked.add(part.id)
                out += press_walk(sim, state, part)
            continue
        result = sim.apply(state, action)
        if result.ok and result.state != state:
            out.append((action, result.state))
    return out


class LineConstraint:
    """`prefix_allowed_tokens_fn` for plan answers (one action per line)."""

    def __init__(self, tok: PreTrainedTokenizerFast, sim: Simulator, state: State, prompt_length: int, *,
                 mode: str, max_lines: int, grammar: list[str] | None = None) -> None:
        if mode not in ("grammar", "state"):
            raise MageError(f"unknown constraint {mode!r}", fix=f"choose from {', '.join(CONSTRAINTS)}")
        self.tok, self.sim, self.mode = tok, sim, mode
        self.prompt_length = prompt_length
        self.max_lines = max_lines
        self.newline, self.eos = newline_id(tok), tok.eos_token_id
        self._tries: dict[Any, TokenTrie] = {}
        self._line_ids: dict[str, list[int]] = {}
        self._states: dict[tuple[int, ...], State] = {(): state}
        self.grammar = grammar

    def _trie(self, visited: tuple[State, ...]) -> TokenTrie:
        """Allowed lines after the states `visited` so far (the last is the current one).

        In `state` mode a line must also lead to a state the plan has not been in: a plan never needs
        to come back to where it was, and this stops a small model's oscillations (a knob turned back
        and forth, a toggle pressed again and again).
        """
        key: Any = visited if self.mode == "state" else "grammar"
        if key not in self._tries:
            if self.mode == "grammar" and self.grammar is not None:
                lines = self.grammar
            else:
                seen = set(visited)
                moves = legal_actions(self.sim, visited[-1]) if self.sim.hag.counts_presses else \
                    self.sim.successors(visited[-1])
                lines = sorted({str(a) for a, after in moves if after not in seen})
            trie = TokenTrie()
            for line in lines:
                ids = self._line_ids.get(line)
                if ids is None:  # v2 steppers offer hundreds of counts per state; tokenize each line once
                    ids = self._line_ids[line] = self.tok.encode(line, add_special_tokens=False)
                trie.add(ids)
            self._tries[key] = trie
        return self._tries[key]

    def _states_after(self, lines: list[tuple[int, ...]]) -> tuple[State, ...]:
        key: tuple[int, ...] = ()
        visited = [self._states[()]]
        for line in lines:
            key = key + line + (self.newline,)
            if key not in self._states:
                state = visited[-1]
                if self.mode == "state":
                    result = self.sim.apply(state, parse_action(self.tok.decode(list(line))))
                    self._states[key] = result.state if result.ok else state
                else:
                    self._states[key] = state
            visited.append(self._states[key])
        return tuple(visited)

    def __call__(self, batch_id: int, input_ids: Any) -> list[int]:
        generated = [int(t) for t in input_ids[self.prompt_length:]]
        lines: list[tuple[int, ...]] = []
        current: list[int] = []
        for token in generated:
            if token == self.newline:
                lines.append(tuple(current))
                current = []
            else:
                current.append(token)
        step = self._trie(self._states_after(lines)).step(current)
        if step is None:  # cannot happen under the constraint; end rather than loop
            return [self.eos]
        allowed, whole = step
        if whole:
            allowed = allowed + ([self.newline] if len(lines) + 1 < self.max_lines else []) + [self.eos]
        if not allowed:
            return [self.eos]
        return allowed


def _completable(digits: str, low: int, high: int) -> bool:
    """Whether a number begun with `digits` (at most 3 in all) can still end inside [low, high]."""
    start = int(digits)
    for more in range(0, 4 - len(digits)):
        first, last = start * 10 ** more, start * 10 ** more + 10 ** more - 1
        if first <= high and last >= low:
            return True
    return False


class BoxConstraint:
    """`prefix_allowed_tokens_fn` for box answers `[x1, y1, x2, y2]`: the form, every value within the
    image (0..`limit`), and x2 > x1, y2 > y1, so every answer is a box with an area."""

    def __init__(self, tok: PreTrainedTokenizerFast, prompt_length: int, limit: int = 224) -> None:
        self.tok, self.prompt_length, self.eos = tok, prompt_length, tok.eos_token_id
        self.limit = int(limit)
        self.pieces = {i: tok.decode([i]) for i in range(len(tok))}

    def _bounds(self, k: int, values: list[int]) -> tuple[int, int]:
        return (values[k - 2] + 1, self.limit) if k >= 2 else (0, self.limit - 1)

    def _prefix_ok(self, text: str) -> bool:
        """Whether `text` can still be completed to a valid `[x1, y1, x2, y2]` (1-3 digits each)."""
        if not text:
            return True
        if text[0] != "[":
            return False
        i, n = 1, len(text)
        values: list[int] = []
        for k in range(4):
            j = i
            while j < n and text[j].isdigit() and j - i < 3:
                j += 1
            low, high = self._bounds(k, values)
            if j == n:
                return j == i or _completable(text[i:j], low, high)
            if j == i or text[j].isdigit():
                return False
            value = int(text[i:j])
            if not low <= value <= high:
                return False
            values.append(value)
            separator = ", " if k < 3 else "]"
            m = min(len(separator), n - j)
            if text[j:j + m] != separator[:m]:
                return False
            i = j + m
            if i == n:
                return True
        return False

    def __call__(self, batch_id: int, input_ids: Any) -> list[int]:
        text = self.tok.decode([int(t) for t in input_ids[self.prompt_length:]])
        if BOX.fullmatch(text):
            return [self.eos]
        allowed = [i for i, piece in self.pieces.items() if piece and self._prefix_ok(text + piece)]
        return allowed or [self.eos]


def constraint_for(kind: str, tok: PreTrainedTokenizerFast, prompt_length: int, *, mode: str,
                   sim: Simulator | None = None, state: State | None = None,
                   grammar: list[str] | None = None, box_limit: int = 224) -> Callable[[int, Any], list[int]] | None:
    """The constraint for an answer kind (`plan`, `action`, `box` within 0..`box_limit` pixels), or None
    when `mode` is `none`."""
    if mode == "none":
        return None
    if mode not in CONSTRAINTS:
        raise MageError(f"unknown constraint {mode!r}", fix=f"choose from {', '.join(CONSTRAINTS)}")
    if kind == "box":
        return BoxConstraint(tok, prompt_length, box_limit)
    assert sim is not None and state is not None
    return LineConstraint(tok, sim, state, prompt_length, mode=mode, max_lines=1 if kind == "action" else 30,
                          grammar=grammar)
