"""The symbolic appliance simulator: the reference that decides what is true."""

from mage_cli.sim.symbolic.engine import Refusal, Simulator, StepResult
from mage_cli.sim.symbolic.search import shortest_plan

__all__ = ["Refusal", "Simulator", "StepResult", "shortest_plan"]
