"""Seeded execution noise: where the gripper lands, how deep it pushes, how far it turns, whether it slips.

Noise acts on the motion the controller commands, never on the outcome: a press aimed a few
millimetres off lands on whatever is there (the neighbouring key, the panel), a turn 15 % short stops
between detents and the knob settles into the nearest one, a slipped grasp lets go of the part where
it is. What happened is then read back from the joints like any other motion.
"""

from __future__ import annotations

import random
from dataclasses import asdict, dataclass

from mage_cli.errors import MageError


class NoiseError(MageError):
    """An unknown noise level."""


@dataclass(frozen=True)
class Noise:
    """Standard deviations of the controller's errors, and the chance a grasp slips."""

    offset: float = 0.0  # metres, per axis in the face plane, of every touch point
    depth: float = 0.0  # share of a key's travel added to or taken from the push
    turn: float = 0.0  # share of a commanded turn (knobs) or joint move added or taken
    slip: float = 0.0  # chance that a grasp lets go part-way through its motion

    def to_json(self) -> dict[str, float]:
        """The levels as a record."""
        return asdict(self)


LEVELS = {
    "off": Noise(),
    "low": Noise(offset=0.002, depth=0.1, turn=0.05, slip=0.02),
    "high": Noise(offset=0.006, depth=0.35, turn=0.2, slip=0.1),
}


def noise_level(name: str) -> Noise:
    """The noise of a named level."""
    if name not in LEVELS:
        raise NoiseError(f"unknown noise level {name!r}", fix=f"use one of: {', '.join(LEVELS)}")
    return LEVELS[name]


class NoiseSource:
    """Draws of one episode's noise, from its own seeded generator (so runs replay exactly)."""

    def __init__(self, noise: Noise, seed: int) -> None:
        self.noise = noise
        self.rng = random.Random(f"robot-noise:{seed}")

    def offset(self) -> tuple[float, float]:
        """An in-plane offset (u, v) in metres."""
        s = self.noise.offset
        return (self.rng.gauss(0.0, s), self.rng.gauss(0.0, s)) if s else (0.0, 0.0)

    def factor(self, which: str) -> float:
        """1 plus a relative error for `depth` or `turn`."""
        s = getattr(self.noise, which)
        return 1.0 + self.rng.gauss(0.0, s) if s else 1.0

    def slips(self) -> float | None:
        """Where in a grasped motion (0..1) the grasp lets go, or None."""
        if self.noise.slip and self.rng.random() < self.noise.slip:
            return self.rng.uniform(0.2, 0.8)
        return None
