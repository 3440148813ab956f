"""Observation images for the planning tracks: each state a planner is shown, rendered once.

The tracks ask an `Observations` for the image of an appliance in a given state; it draws through
`mage_cli.sim.bullet.cache.RenderCache` (pybullet, CPU), so each distinct (appliance, physical state,
view, size) becomes one PNG under `root`, reused across tracks, runs and resumed runs.
"""

from __future__ import annotations

import importlib.util
import threading
from pathlib import Path
from typing import Any, Mapping

from mage_cli.errors import MageError
from mage_cli.hag.model import Hag


class ObservationError(MageError):
    """Observation images were asked for but cannot be drawn."""


def rendering_available() -> bool:
    """Whether pybullet (the renderer) is installed."""
    return importlib.util.find_spec("pybullet") is not None


class Observations:
    """Rendered observation images under `root`, one render cache per appliance at a time.

    The tracks visit queries appliance by appliance, so only the current appliance's pybullet scene is
    kept open; coming back to an earlier appliance builds its scene again (images on disk are reused).
    """

    def __init__(self, root: Path | str, view: str = "front", size: int = 224) -> None:
        if not rendering_available():
            raise ObservationError("observation images need pybullet, which is not installed",
                                   fix="pip install 'mage-cli[sim]', or pass --no-images")
        self.root = Path(root)
        self.view = view
        self.size = int(size)
        self.renders = 0  # images drawn (not found on disk)
        self.hits = 0
        self._cache: Any = None
        self._appliance: str | None = None
        self._lock = threading.Lock()  # one pybullet scene at a time, whichever thread asks (--concurrency)

    def image(self, hag: Hag, state: Mapping[str, Any]) -> str:
        """The PNG path of `hag` in `state` (partial states are filled with the initial values)."""
        from mage_cli.sim.bullet.cache import RenderCache

        with self._lock:
            if self._appliance != hag.id:
                self._close_cache()
                self._cache, self._appliance = RenderCache(self.root), hag.id
            return str(self._cache.image(hag, state, self.view, self.size))

    def relative(self, path: str) -> str:
        """A path under `root`, written relative to it (as records store it)."""
        return str(Path(path).relative_to(self.root))

    def _close_cache(self) -> None:
        if self._cache is not None:
            self.renders += self._cache.renders
            self.hits += self._cache.hits
            self._cache.close()
        self._cache, self._appliance = None, None

    def close(self) -> None:
        """Close the open pybullet scene (the images stay)."""
        self._close_cache()

    def __enter__(self) -> "Observations":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def detach(self) -> None:
        """Forget the open scene without closing it (a forked worker opens its own)."""
        self._cache, self._appliance = None, None
