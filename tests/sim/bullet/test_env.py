"""The Gymnasium appliance environment: the env checker, seeded determinism, plans and invalid actions."""

from __future__ import annotations

import numpy as np
import pytest

import gymnasium as gym
from gymnasium.utils.env_checker import check_env  # noqa: E402

from mage_cli.hag.io import load_hag_dict  # noqa: E402
from mage_cli.library.variants import build_instance
from mage_cli.plan.text import parse_action
from mage_cli.sim.bullet.env import ENV_ID, ApplianceEnv, register_envs

HAGS = [build_instance("microwave", 3), build_instance("kettle", 0)]


@pytest.fixture
def env():
    made = ApplianceEnv(hags=HAGS, size=64)
    yield made
    made.close()


def test_check_env_passes(env):
    check_env(env.unwrapped, skip_render_check=True)
    env.close()
    env.close()  # closing twice is allowed


def test_seeded_episodes_are_deterministic():
    actions = ["open(door)", "press(start button, 1)", "zzz", "close(door)", "pick(nothing)", "wait(10s)"]
    runs = []
    for _ in range(2):
        env = ApplianceEnv(hags=HAGS, size=64)
        obs, info = env.reset(seed=42)
        trace = [(obs["image"], info)]
        for action in actions:
            obs, reward, term, trunc, info = env.step(action)
            trace.append((obs["image"], (reward, term, trunc, info)))
        env.close()
        runs.append(trace)
    for (img_a, info_a), (img_b, info_b) in zip(*runs):
        assert img_a.dtype == np.uint8 and np.array_equal(img_a, img_b)
        assert info_a == info_b


def test_reference_plan_reaches_the_goal(env):
    env.reset(seed=0)
    task = env.task
    lines = [line for line in task["plan_text"].splitlines() if line.strip()]
    assert len(lines) <= env.max_steps
    for k, line in enumerate(lines):
        obs, reward, terminated, truncated, info = env.step(parse_action(line) if k % 2 else line)
        assert info["valid"], info["refusal"]
        assert obs["image"].shape == (64, 64, 3)
        if terminated:
            break
    assert terminated and reward == 1.0 and not truncated
    assert info["goal_progress"] == 1.0


def test_options_pick_appliance_and_task(env):
    hag = load_hag_dict(HAGS[1])
    task = env.tasks(hag.id)[0]
    _, info = env.reset(seed=3, options={"task": task})
    assert info["appliance"] == hag.id and info["instruction"] == task["instruction"]
    _, info = env.reset(seed=3, options={"appliance": "microwave_00003"})
    assert info["appliance"] == "microwave_00003"


def test_invalid_actions_do_not_crash(env):
    _, info0 = env.reset(seed=1)
    for action in ["", "not an action", "open(no such part)", "\x00(((", "x" * 200]:
        obs, reward, terminated, truncated, info = env.step(action)
        assert info["valid"] is False and isinstance(info["refusal"], str)
        assert reward == pytest.approx(-0.01) and not terminated
        assert info["state"] == info0["state"]
        assert env.observation_space.contains(obs)


def test_truncated_at_max_steps():
    env = ApplianceEnv(hags=HAGS[:1], size=32, max_steps=3)
    env.reset(seed=0)
    flags = [env.step("nonsense")[3] for _ in range(3)]
    env.close()
    assert flags == [False, False, True]


def test_register_envs_is_idempotent():
    register_envs()
    register_envs()
    assert ENV_ID in gym.registry
    env = gym.make(ENV_ID, hags=HAGS[:1], size=32)
    obs, _ = env.reset(seed=0)
    assert obs["image"].shape == (32, 32, 3)
    env.close()
