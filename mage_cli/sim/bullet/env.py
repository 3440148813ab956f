"""A Gymnasium environment over HAG appliances: plan-text actions, symbolic semantics, pybullet images.

The symbolic `Simulator` decides whether an action applies and what the next state is; the pybullet
`ApplianceScene` is then set to that state and rendered. Actions are plan text such as
``open(door)`` (or an `Action`); anything that does not parse is an invalid action, never a crash.
"""

from __future__ import annotations

import string
from collections import OrderedDict
from typing import Any, Mapping, Sequence

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from mage_cli.errors import MageError
from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.plan.action import Action
from mage_cli.sim.gym_plugin import ENV_ID, register_envs  # noqa: F401 - ENV_ID re-exported beside the env
from mage_cli.sim.bullet.render import render
from mage_cli.sim.bullet.scene import ApplianceScene
from mage_cli.sim.symbolic.engine import Simulator

DEFAULT_INSTANCES = (("microwave", 3), ("kettle", 0), ("washing_machine", 0))
GOAL_REWARD = 1.0
INVALID_REWARD = -0.01
SYNTAX_ERROR = "syntax_error"
ACTION_CHARSET = frozenset(string.ascii_letters + string.digits + string.punctuation + " °")
IMAGE_MEMO = 512  # rendered observations kept per environment (states repeat a lot)


def default_hags() -> list[dict[str, Any]]:
    """A few library instances (raw HAG dicts)."""
    from mage_cli.library.variants import build_instance

    return [build_instance(category, index) for category, index in DEFAULT_INSTANCES]


def _hag(item: Hag | Mapping[str, Any]) -> Hag:
    return item if isinstance(item, Hag) else load_hag_dict(dict(item), str(item.get("id", "<memory>")))


class ApplianceEnv(gym.Env):
    """One task on one appliance per episode; observations are rendered images of the symbolic state.

    reset(seed, options={"appliance": id, "task": task record}) -- both optional; otherwise the
    appliance and a synthesized task are drawn with the seeded `np_random`.
    step(text_or_action) -> (obs, reward, terminated, truncated, info); info carries `state`,
    `valid`, `refusal` (message or None), `refusal_kind`, `instruction`, `appliance`, `task_id`,
    `steps` and `goal_progress`.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, hags: Sequence[Hag | Mapping[str, Any]] | None = None, size: int = 96,
                 view: str = "front", max_steps: int = 40, tasks_per_appliance: int = 5,
                 render_mode: str | None = None) -> None:
        super().__init__()
        loaded = [_hag(h) for h in (hags if hags is not None else default_hags())]
        if not loaded:
            raise ValueError("ApplianceEnv needs at least one HAG")
        self.hags: dict[str, Hag] = {h.id: h for h in loaded}
        self.ids = sorted(self.hags)
        self.size, self.view, self.max_steps = int(size), view, int(max_steps)
        self.tasks_per_appliance = int(tasks_per_appliance)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"unsupported render_mode {render_mode!r}")
        self.render_mode = render_mode
        self.observation_space = spaces.Dict(
            {"image": spaces.Box(0, 255, (self.size, self.size, 3), np.uint8)})
        self.action_space = spaces.Text(max_length=200, charset=ACTION_CHARSET)
        self._sims: dict[str, Simulator] = {}
        self._scenes: dict[str, ApplianceScene] = {}
        self._tasks: dict[str, list[dict[str, Any]]] = {}
        self._images: OrderedDict[tuple[str, tuple], np.ndarray] = OrderedDict()
        self.appliance: str | None = None
        self.task: dict[str, Any] | None = None
        self.state: tuple | None = None
        self.goal: dict[str, Any] = {}
        self.steps = 0

    # ----- helpers
    def sim(self, appliance: str) -> Simulator:
        """The (cached) symbolic simulator of an appliance."""
        if appliance not in self._sims:
            self._sims[appliance] = Simulator(self.hags[appliance])
        return self._sims[appliance]

    def scene(self, appliance: str) -> ApplianceScene:
        """The (cached) pybullet scene of an appliance, rebuilt after close()."""
        if appliance not in self._scenes:
            self._scenes[appliance] = ApplianceScene(self.hags[appliance])
        return self._scenes[appliance]

    def tasks(self, appliance: str) -> list[dict[str, Any]]:
        """Synthesized task records of an appliance (deterministic, cached)."""
        if appliance not in self._tasks:
            from mage_cli.synth.plans import SynthConfig, tasks_for_hag

            self._tasks[appliance] = tasks_for_hag(
                self.hags[appliance], SynthConfig(tasks_per_appliance=self.tasks_per_appliance))
        return self._tasks[appliance]

    def _image(self) -> np.ndarray:
        assert self.appliance is not None and self.state is not None
        key = (self.appliance, self.state)
        image = self._images.get(key)
        if image is None:
            scene = self.scene(self.appliance)
            scene.set_state(scene.initial_state() | self.sim(self.appliance).to_dict(self.state))
            image = render(scene, self.view, self.size).rgb
            self._images[key] = image
            if len(self._images) > IMAGE_MEMO:
                self._images.popitem(last=False)
        else:
            self._images.move_to_end(key)
        return image.copy()  # never hand out the memo's own array

    def _obs(self) -> dict[str, np.ndarray]:
        return {"image": self._image()}

    def _info(self, valid: bool = True, refusal: str | None = None, kind: str | None = None) -> dict[str, Any]:
        sim = self.sim(self.appliance)  # type: ignore[arg-type]
        task = self.task or {}
        return {"state": sim.to_dict(self.state), "valid": valid, "refusal": refusal, "refusal_kind": kind,
                "instruction": task.get("instruction", ""), "appliance": self.appliance,
                "task_id": task.get("id"), "steps": self.steps,
                "goal_progress": float(sim.goal_progress(self.state, self.goal))}

    # ----- gymnasium API
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = options or {}
        task = options.get("task")
        appliance = options.get("appliance") or (task.get("appliance") if task else None)
        if appliance is None:
            appliance = self.ids[int(self.np_random.integers(len(self.ids)))]
        if appliance not in self.hags:
            raise ValueError(f"unknown appliance {appliance!r}; use one of: {', '.join(self.ids)}")
        if task is None:
            tasks = self.tasks(appliance)
            if not tasks:
                raise ValueError(f"no task could be synthesized for {appliance!r}")
            task = tasks[int(self.np_random.integers(len(tasks)))]
        sim = self.sim(appliance)
        self.appliance, self.task = appliance, dict(task)
        self.state = sim.from_dict(task.get("initial") or {})
        self.goal = dict(task.get("goal_conditions") or task.get("goal") or {})
        self.steps = 0
        return self._obs(), self._info()

    def step(self, action: str | Action):
        if self.state is None:
            raise RuntimeError("call reset() before step()")
        sim = self.sim(self.appliance)  # type: ignore[arg-type]
        refusal = kind = None
        try:
            result = sim.apply(self.state, action if isinstance(action, Action) else str(action))
        except MageError as err:  # unparseable text: a syntax refusal, state unchanged
            refusal, kind = str(err), SYNTAX_ERROR
        else:
            if result.refusal is not None:
                refusal, kind = result.refusal.message, result.refusal.kind
            self.state = result.state
        self.steps += 1
        valid = refusal is None
        terminated = bool(sim.satisfies(self.state, self.goal))
        truncated = bool(not terminated and self.steps >= self.max_steps)
        reward = GOAL_REWARD if terminated else (0.0 if valid else INVALID_REWARD)
        return self._obs(), float(reward), terminated, truncated, self._info(valid, refusal, kind)

    def render(self):
        if self.render_mode == "rgb_array" and self.state is not None:
            return self._image()
        return None

    def close(self) -> None:
        for scene in self._scenes.values():
            scene.close()
        self._scenes.clear()
        self._images.clear()


# Importing the environment registers it as well (the Gymnasium >= 1.0 idiom, like `import ale_py`);
# `register_envs` itself lives in the light `mage_cli.sim.gym_plugin`, the `gymnasium.envs` entry point.
register_envs()
