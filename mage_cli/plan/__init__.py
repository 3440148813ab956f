"""Actions and plans: the vocabulary, the structured Action, and the paper's plan text."""

from mage_cli.plan.action import Action
from mage_cli.plan.text import format_action, format_plan, parse_action, parse_plan

__all__ = ["Action", "format_action", "format_plan", "parse_action", "parse_plan"]
