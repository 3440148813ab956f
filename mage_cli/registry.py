"""One small registry type for every pluggable kind (categories, planners, tracks, metrics).

Names resolve case-insensitively with a "did you mean" hint. An entry is an object, or, as in
Gymnasium's registry, a lazy reference `"package.module:attr"` (or `"package.module"` for a module)
that is imported only when the entry is first asked for, so registering never imports heavy
dependencies and a registry never has to import the modules that register into it. Third-party
entries come from the entry-point group `mage.<kind>` of installed packages, loaded on first use too.
"""

from __future__ import annotations

import difflib
import importlib
from importlib.metadata import EntryPoint, entry_points
from typing import Callable, Generic, Iterator, TypeVar, Union, cast

from mage_cli.errors import ResolveError

T = TypeVar("T")


def load_reference(reference: str) -> object:
    """The object a `"module:attr"` reference names (the module itself without `:attr`)."""
    module_name, _, attr = reference.partition(":")
    module = importlib.import_module(module_name)
    if not attr:
        return module
    target: object = module
    for part in attr.split("."):
        target = getattr(target, part)
    return target


class Registry(Generic[T]):
    """Named entries of one kind, built-ins plus entry-point plug-ins."""

    def __init__(self, kind: str, singular: str | None = None) -> None:
        self.kind = kind
        self.singular = singular or kind.removesuffix("s")
        # an entry not used yet may still be a "module:attr" string or an entry point
        self._entries: dict[str, Union[T, str, EntryPoint]] = {}
        self._loaded_plugins = False

    def register(self, name: str, entry: T | str) -> T | str:
        """Add an entry under `name`: the object, or a lazy `"module:attr"` reference to it."""
        self._entries[name] = entry
        return entry

    def decorator(self, name: str) -> Callable[[T], T]:
        """`@registry.decorator("name")` registers the decorated object."""
        def register(entry: T) -> T:
            self._entries[name] = entry
            return entry

        return register

    def _load_plugins(self) -> None:
        if self._loaded_plugins:
            return
        self._loaded_plugins = True
        for point in entry_points(group=f"mage.{self.kind}"):
            self._entries.setdefault(point.name, point)  # built-ins win; loaded when first asked for

    def names(self) -> list[str]:
        """All registered names, in registration order."""
        self._load_plugins()
        return list(self._entries)

    def get(self, name: str) -> T:
        """The entry called `name` (imported now if it was registered lazily); unknown names raise
        ResolveError with a suggestion."""
        self._load_plugins()
        key = name.strip().lower().replace("-", "_").replace(" ", "_")
        if key in self._entries:
            return self._resolve(key)
        close = difflib.get_close_matches(key, list(self._entries), n=1)
        hint = f"did you mean {close[0]!r}?" if close else f"choose one of: {', '.join(self._entries)}"
        raise ResolveError(f"unknown {self.singular} {name!r}", fix=hint)

    def _resolve(self, key: str) -> T:
        entry = self._entries[key]
        if isinstance(entry, EntryPoint):
            entry = self._entries[key] = cast(T, entry.load())
        elif isinstance(entry, str):
            entry = self._entries[key] = cast(T, load_reference(entry))
        return cast(T, entry)

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and name in self.names()
