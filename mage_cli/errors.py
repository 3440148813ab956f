"""Typed errors raised by the library; the CLI turns them into one-line messages."""

from __future__ import annotations


class MageError(Exception):
    """Base class: a problem with user input that has a location and a fix."""

    def __init__(self, message: str, *, where: str | None = None, fix: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.where = where
        self.fix = fix

    def one_line(self) -> str:
        """Render as `where: message (fix: ...)` on one line."""
        text = f"{self.where}: {self.message}" if self.where else self.message
        if self.fix:
            text += f" (fix: {self.fix})"
        return text.replace("\n", " ")


class HagError(MageError):
    """A HAG file cannot be read or is not valid."""


class DatasetError(MageError):
    """A dataset folder or one of its data files cannot be read."""


class RecordError(DatasetError):
    """A line of a JSONL record file is not UTF-8, not JSON, not an object or not a valid record."""


class SchemaVersionError(MageError):
    """A file declares a schema_version this release cannot read."""


class PlanSyntaxError(MageError):
    """A line of plan text is not a well-formed action."""


class ResolveError(MageError):
    """A name (part, state, object, location, category, ...) is unknown."""


class SearchLimitError(MageError):
    """A plan search gave up before finding the goal (the base of the two verdicts below)."""


class GoalUnreachableError(SearchLimitError):
    """Verdict `unreachable`: no plan exists from this start; `condition` names the goal clauses that cannot
    hold (together), `why` says in words what blocks them; `proved`: the unreachability abstraction's
    verdict (not an exhausted search)."""

    def __init__(self, message: str, *, condition: str, why: str, where: str | None = None,
                 fix: str | None = None, proved: bool = False) -> None:
        super().__init__(message, where=where, fix=fix)
        self.condition = condition
        self.why = why
        self.proved = proved


class PlanBudgetError(SearchLimitError):
    """Verdict `unknown`: the search spent its budget (`budget`: "states" or "time") after `states` expanded
    states and `seconds` seconds, with neither a plan nor a proof that none exists."""

    def __init__(self, message: str, *, budget: str, states: int, seconds: float, where: str | None = None,
                 fix: str | None = None) -> None:
        super().__init__(message, where=where, fix=fix)
        self.budget = budget
        self.states = states
        self.seconds = seconds


class NotLandedError(MageError):
    """A subcommand whose implementation has not landed yet."""


class MissingExtraError(MageError):
    """A command needs an optional dependency group (`pip install "mage-cli[EXTRA]"`) that is not installed."""

    def __init__(self, message: str, *, extra: str, module: str, where: str | None = None) -> None:
        super().__init__(message, where=where)
        self.extra = extra
        self.module = module


class InstallError(MageError):
    """A file that mage ships (schemas, templates, the bench lock) is missing: the installation is incomplete."""


class CollectError(MageError):
    """A manual (file, URL or page) cannot be collected: unreadable, unsafe, over a limit or filtered out.
    `reason` is a short machine-readable code for the manifest (`encrypted`, `too_large`, `off_allowlist`, ...)."""

    def __init__(self, message: str, *, reason: str, where: str | None = None, fix: str | None = None) -> None:
        super().__init__(message, where=where, fix=fix)
        self.reason = reason


class AnnotateError(MageError):
    """`mage annotate --llm` could not get a usable draft: the endpoint failed or timed out, or the model's
    answer still failed its checks after the last repair round. The manual folder itself is fine (that is a
    HagError), so a caller can fall back to the offline draft."""


class ReviewError(MageError):
    """A change asked of a draft under review cannot be made (unknown item, bad field, a save that fails
    validation), or its review history cannot be resumed."""
