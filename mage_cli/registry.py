"""One small registry type for every pluggable kind (categories, planners, tracks, metrics).

Names resolve case-insensitively with a "did you mean" hint; third-party entries come from the
entry-point group `mage.<kind>` of installed packages.
"""

from __future__ import annotations

import difflib
from importlib.metadata import entry_points
from typing import Callable, Generic, Iterator, TypeVar

from mage_cli.errors import ResolveError

T = TypeVar("T")


class Registry(Generic[T]):
    """Named entries of one kind, built-ins plus entry-point plug-ins."""

    def __init__(self, kind: str, singular: str | None = None) -> None:
        self.kind = kind
        self.singular = singular or kind.removesuffix("s")
        self._entries: dict[str, T] = {}
        self._loaded_plugins = False

    def register(self, name: str, entry: T) -> T:
        """Add an entry under `name`."""
        self._entries[name] = entry
        return entry

    def decorator(self, name: str) -> Callable[[T], T]:
        """`@registry.decorator("name")` registers the decorated object."""
        return lambda entry: self.register(name, entry)

    def _load_plugins(self) -> None:
        if self._loaded_plugins:
            return
        self._loaded_plugins = True
        for point in entry_points(group=f"mage.{self.kind}"):
            self._entries.setdefault(point.name, point.load())

    def names(self) -> list[str]:
        """All registered names, in registration order."""
        self._load_plugins()
        return list(self._entries)

    def get(self, name: str) -> T:
        """The entry called `name`; unknown names raise ResolveError with a suggestion."""
        self._load_plugins()
        key = name.strip().lower().replace("-", "_").replace(" ", "_")
        if key in self._entries:
            return self._entries[key]
        close = difflib.get_close_matches(key, list(self._entries), n=1)
        hint = f"did you mean {close[0]!r}?" if close else f"choose one of: {', '.join(self._entries)}"
        raise ResolveError(f"unknown {self.singular} {name!r}", fix=hint)

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and name in self.names()
