"""schema_version 2 HAGs in the model's inputs and outputs: the manual digest states numeric settings
compactly, the state text writes numeric values as plans do, and state-constrained decoding allows
exactly the legal v2 actions (press counts as numbers, keypad digits, hold durations)."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.plan.action import Action
from mage_cli.plan.text import parse_action, parse_plan
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.train.decode import LineConstraint, legal_actions, press_counts, press_walk, reachable_actions
from mage_cli.train.model import PRESETS, build_model
from mage_cli.train.prompts import manual_digest, observation_block, plan_prompt
from mage_cli.train.tokenizer import newline_id, train_tokenizer

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "tests" / "fixtures" / "tiny_v2.yaml"
MICROWAVE = ROOT / "examples" / "hag_v2" / "keypad_microwave.yaml"
BREAD = ROOT / "examples" / "hag_v2" / "bread_maker.yaml"


def test_digest_states_numeric_settings_in_one_line_each() -> None:
    digest = manual_digest(load_hag(TINY))
    settings = digest.split("Settings:\n", 1)[1].splitlines()
    assert settings == [
        "- cook time: 0s to 10min, step 10s; keypad m:ss (digit 1); plus +10s; minus -10s; add a minute +1min; "
        "clear clears to 0s",
        "- temperature: 100 to 200 °C, step 10, wraps; temperature up +20 °C; clear sets 150 °C",
        "- clock: 1:00 to 12:59, step 1min, wraps; hour +1h"]
    assert "10s, 20s" not in digest and "- plus (button): press" in digest
    bread = manual_digest(load_hag(BREAD))
    assert "- delay: 0s to 13h, step 10min; timer + +10min; timer - -10min" in bread  # not 79 values
    microwave = manual_digest(load_hag(MICROWAVE))
    assert "keypad m:ss (digit 0 .. digit 9) when entry field is cook time" in microwave
    assert "start/+30 sec +30s when status is running" in microwave
    assert "- power: 1 to 10 level, step 1, wraps; power level -1 level; stop/clear sets 10 level" in microwave


def test_v1_digest_and_state_text_are_unchanged() -> None:
    data = next(d for d in (build_instance("microwave", i) for i in range(40)) if d["schema_version"] == 1)
    hag = load_hag_dict(data)  # a v1 library microwave (the keypad ones are v2 files now)
    digest = manual_digest(hag)
    assert "Settings:" not in digest and digest.startswith("Appliance: ")
    sim = Simulator(hag)
    state = sim.to_dict(sim.initial_state())
    from mage_cli.synth.export import describe_state

    assert observation_block(hag, state, False) == f"Observation: {describe_state(state, hag)}"


def test_state_text_writes_numeric_values_as_plans_do() -> None:
    hag = load_hag(TINY)
    sim = Simulator(hag)
    state = sim.trajectory(sim.initial_state(), ["press(plus, 9)", "press(hour, 1)"]).end
    text = observation_block(hag, sim.to_dict(state), False)
    assert "cook time: 1min30s" in text and "temperature: 150 °C" in text and "clock: 1:00" in text
    microwave = load_hag(MICROWAVE)
    sim = Simulator(microwave)
    state = sim.trajectory(sim.initial_state(), ["press(clock, 1)", "press(digit 8, 1)", "press(digit 0, 1)"]).end
    assert "clock: typed 80" in observation_block(microwave, sim.to_dict(state), False)  # on the way to 8:00


def _states(path: Path, plans: list[list[str]]):
    hag = load_hag(path)
    sim = Simulator(hag)
    out = [sim.initial_state()]
    for plan in plans:
        path_ = sim.trajectory(sim.initial_state(), plan)
        assert path_.ok, plan
        out += list(path_.states[1:])
    return sim, out


@pytest.mark.parametrize("path, plans", [
    (TINY, [["press(plus, 3)", "press(temperature up, 4)", "press(key_1, 1)"], ["press(plus, 60)"]]),
    (MICROWAVE, [["press(time cook, 1)", "press(digit 1, 1)", "press(power level, 2)"],
                 ["press(clock, 1)", "press(digit 9, 1)"]]),
    (BREAD, [["press(menu key, 3)", "press(timer +, 70)"], ["press(start/stop, 1)"]]),
])
def test_press_walks_are_exactly_the_legal_press_counts(path: Path, plans: list[list[str]]) -> None:
    """Against brute force: press(part, N) is in the walk iff the simulator accepts it and it leads to a
    state no smaller count reached; one press past the walk is refused or repeats a state."""
    sim, states = _states(path, plans)
    for state in states:
        for part in sim.hag.parts:
            if part.stateful or "press" not in part.actions():
                continue
            walk = press_walk(sim, state, part)
            assert len(walk) <= press_counts(sim.hag, part)
            reached = {state}
            for count, (action, after) in enumerate(walk, 1):
                result = sim.apply(state, Action("press", (part.name, count)))
                assert action.args == (part.name, count) and result.ok and result.state == after
                assert after not in reached
                reached.add(after)
            past = sim.apply(state, Action("press", (part.name, len(walk) + 1)))
            assert not past.ok or past.state in reached, (part.name, len(walk))


def test_legal_actions_have_numbers_digits_and_holds() -> None:
    sim, states = _states(MICROWAVE, [["press(time cook, 1)"]])
    lines = {str(a) for a, _ in legal_actions(sim, states[1])}
    assert {f"press(power level, {n})" for n in range(1, 10)} <= lines  # a ring of 10 levels
    assert "press(power level, 10)" not in lines  # once round: back where it was
    assert {f"press(digit {d}, 1)" for d in range(10)} - {"press(digit 0, 1)"} <= lines
    assert "hold(stop/clear, 3s)" in lines
    for line in lines:  # every line is accepted and changes the state
        result = sim.apply(states[1], parse_action(line))
        assert result.ok and result.state != states[1], line
    _, bread = _states(BREAD, [])
    bread_sim = Simulator(load_hag(BREAD))
    counts = sorted(int(a.args[1]) for a, _ in legal_actions(bread_sim, bread[0]) if a.args[0] == "timer +")
    assert counts == list(range(1, 79))  # 0 to 13 h in 10-minute steps: 78 presses to the end
    grammar = set(reachable_actions(bread_sim, bread[0], limit=50))
    assert "press(timer -, 78)" in grammar and "press(timer -, 79)" not in grammar


def _complete_lines(trie_root: dict, tok) -> set[str]:
    out, stack = set(), [((), trie_root)]
    while stack:
        prefix, node = stack.pop()
        for token, child in node.items():
            if token == -1:
                out.add(tok.decode(list(prefix)))
            else:
                stack.append((prefix + (token,), child))
    return out


@pytest.fixture(scope="module")
def tok():
    hag = load_hag(TINY)
    sim = Simulator(hag)
    texts = [manual_digest(hag)] + sorted(reachable_actions(sim, sim.initial_state(), limit=200)) * 3
    return train_tokenizer(texts, 400)


def test_state_constraint_allows_exactly_the_legal_lines_and_follows_the_plan(tok) -> None:
    sim, states = _states(TINY, [])
    constraint = LineConstraint(tok, sim, states[0], 0, mode="state", max_lines=5)
    first = constraint._states_after([])
    allowed = _complete_lines(constraint._trie(first).root, tok)
    assert allowed == {str(a) for a, _ in legal_actions(sim, states[0])}
    assert "press(plus, 60)" in allowed and "press(plus, 61)" not in allowed
    line = tuple(tok.encode("press(plus, 5)", add_special_tokens=False))
    visited = constraint._states_after([line])
    assert sim.to_dict(visited[-1])["cook_time"] == 50
    after = _complete_lines(constraint._trie(visited).root, tok)
    assert "press(plus, 55)" in after and "press(plus, 56)" not in after  # 50 s + 55 x 10 s is 10 min
    assert "press(minus, 5)" not in after  # back to where the plan began
    assert "press(minus, 4)" in after
    # the token function: after `press(plus, 5` a newline, a further digit or the end may follow
    ids = list(line[:-1])
    step = constraint(0, torch.tensor(ids))
    digits = {tok.decode([t]) for t in step if tok.decode([t]).isdigit()}
    assert digits == {str(d) for d in range(10)} and tok.encode(")", add_special_tokens=False)[0] in step


def test_a_tiny_model_under_the_state_constraint_writes_an_executable_v2_plan(tok) -> None:
    hag = load_hag(TINY)
    sim = Simulator(hag)
    model = build_model(PRESETS["micro"], tok, seed=0).eval()
    prompt = plan_prompt(manual_digest(hag), observation_block(hag, sim.to_dict(sim.initial_state()), False),
                         "Cook for 50 seconds at 170 °C.")
    ids = tok.encode(prompt, add_special_tokens=False)
    constraint = LineConstraint(tok, sim, sim.initial_state(), len(ids), mode="state", max_lines=6)
    torch.manual_seed(0)
    with torch.no_grad():
        out = model.generate(input_ids=torch.tensor([ids]), attention_mask=torch.ones((1, len(ids)), dtype=torch.long),
                             max_new_tokens=60, do_sample=True, temperature=1.0, top_k=0,
                             prefix_allowed_tokens_fn=constraint, eos_token_id=tok.eos_token_id,
                             pad_token_id=tok.pad_token_id)
    new = out[0, len(ids):].tolist()
    text = tok.decode(new, skip_special_tokens=True).strip()
    if new[-1] != tok.eos_token_id and "\n" in text:
        text = text.rsplit("\n", 1)[0]  # cut by the token limit, as the planner does
    actions = parse_plan(text)
    assert actions
    _, done, refusal = sim.run(sim.initial_state(), actions)
    assert refusal is None and done == len(actions)
    assert newline_id(tok) in new or len(actions) == 1
