"""Registers `mage/Appliance-v0` with Gymnasium, without importing pybullet or the environment.

Two ways in, because Gymnasium changed how third-party environments are found:

- Gymnasium < 1.0 loads the `gymnasium.envs` entry points of installed packages on `import gymnasium`
  and calls each one inside `namespace(<entry-point name>)`; pyproject.toml declares
  `mage = "mage_cli.sim.gym_plugin:register_envs"`, so `gym.make("mage/Appliance-v0")` just works.
- Gymnasium >= 1.0 removed that plugin loader. Its own idiom is an import that registers:
  `gym.make("mage_cli.sim.gym_plugin:mage/Appliance-v0")`, or `import mage_cli.sim.gym_plugin`
  (importing `mage_cli.sim.bullet.env` registers too).

This module stays light (no pybullet, no numpy) because Gymnasium < 1.0 imports it on every
`import gymnasium`; the environment class is named by a string and imported only by `gym.make`.
"""

from __future__ import annotations

ENV_ID = "mage/Appliance-v0"
ENTRY_POINT = "mage_cli.sim.bullet.env:ApplianceEnv"


def register_envs() -> None:
    """Register `mage/Appliance-v0` with Gymnasium (safe to call more than once).

    Inside Gymnasium's plugin loader the namespace comes from the entry point's name (`mage`), and
    the id registered is the same `mage/Appliance-v0`.
    """
    # From the registration module, not the `gymnasium` package: Gymnasium < 1.0 runs its plugin
    # loader (and so this) while `gymnasium/__init__.py` is still half-imported.
    from gymnasium.envs.registration import register, registry

    if ENV_ID not in registry:
        register(id=ENV_ID, entry_point=ENTRY_POINT)


def _register_on_import() -> None:
    # For Gymnasium >= 1.0, whose `gym.make("module:id")` imports the module and expects it to
    # register; without gymnasium installed there is nothing to register with.
    try:
        import gymnasium.envs.registration  # noqa: F401
    except ModuleNotFoundError:
        return
    register_envs()


_register_on_import()
