"""`mage/Appliance-v0` is found by Gymnasium without calling mage's `register_envs()` first.

Gymnasium < 1.0 loads the `gymnasium.envs` entry points on `import gymnasium`; Gymnasium >= 1.0
removed that loader and instead imports the module named in `gym.make("module:id")`. Both are
checked, each in a fresh interpreter so that nothing this test session imported helps.
"""

from __future__ import annotations

import os
import subprocess
import sys
from importlib.metadata import entry_points
from pathlib import Path

import gymnasium
import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    tomllib = pytest.importorskip("tomli")

REPO = Path(__file__).resolve().parents[3]
ENTRY = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["project"]["entry-points"]["gymnasium.envs"]
HAS_PLUGIN_LOADER = hasattr(gymnasium.envs.registration, "load_plugin_envs")


def _python(code: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, (str(REPO), os.environ.get("PYTHONPATH")))))
    return subprocess.run([sys.executable, "-c", code], cwd=REPO, env=env, capture_output=True, text=True, timeout=180)


MAKE_AND_STEP = """
env = gym.make({id!r}, size=32)
obs, info = env.reset(seed=0)
assert obs["image"].shape == (32, 32, 3), obs["image"].shape
print("ok", env.spec.id)
env.close()
"""


def test_entry_point_is_declared_and_light():
    assert ENTRY == {"mage": "mage_cli.sim.gym_plugin:register_envs"}
    # Gymnasium < 1.0 imports it on every `import gymnasium`: no pybullet, no env module (numpy comes with gymnasium).
    result = _python("import sys, mage_cli.sim.gym_plugin as p; p.register_envs(); "
                     "print(sorted(m for m in ('pybullet', 'mage_cli.sim.bullet', 'mage_cli.sim.bullet.env') if m in sys.modules))")
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip().endswith("[]"), result.stdout


def test_entry_point_as_gymnasium_plugin_loader_calls_it():
    # What Gymnasium < 1.0's `load_plugin_envs` does with the entry point: load it and call it
    # inside `namespace(<entry-point name>)`; then a plain id makes the env.
    module, attr = ENTRY["mage"].split(":")
    code = ("import importlib, gymnasium as gym\n"
            "from gymnasium.envs.registration import namespace\n"
            f"with namespace('mage'):\n    getattr(importlib.import_module({module!r}), {attr!r})()\n"
            + MAKE_AND_STEP.format(id="mage/Appliance-v0"))
    result = _python(code)
    assert result.returncode == 0, result.stderr
    assert "ok mage/Appliance-v0" in result.stdout


@pytest.mark.skipif(not HAS_PLUGIN_LOADER, reason=f"gymnasium {gymnasium.__version__} has no entry-point plugin loader")
def test_plain_import_gymnasium_then_make():
    if not any(ep.name == "mage" for ep in entry_points(group="gymnasium.envs")):
        pytest.skip("mage-cli is not installed with this checkout's metadata (pip install -e . or the wheel)")
    result = _python("import gymnasium as gym\n" + MAKE_AND_STEP.format(id="mage/Appliance-v0"))
    assert result.returncode == 0, result.stderr


def test_plain_import_gymnasium_then_make_with_module_prefix():
    # Gymnasium >= 1.0's own way: `gym.make("module:id")` imports the module, which registers.
    result = _python("import gymnasium as gym\n" + MAKE_AND_STEP.format(id="mage_cli.sim.gym_plugin:mage/Appliance-v0"))
    assert result.returncode == 0, result.stderr
    assert "ok mage/Appliance-v0" in result.stdout


def test_importing_the_env_module_registers():
    result = _python("import gymnasium as gym, mage_cli.sim.bullet.env\n" + MAKE_AND_STEP.format(id="mage/Appliance-v0"))
    assert result.returncode == 0, result.stderr
