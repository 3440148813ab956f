"""What a dataset build is: `DatasetConfig`, which holds the library it builds as a `BuildConfig`
instead of restating its fields. Kept apart from `synth/dataset.py` so the command line can read it
when it starts."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Optional

from mage_cli.config import setting
from mage_cli.library.config import BuildConfig


def _library_default() -> BuildConfig:
    # a dataset renders boxes by default (its grounding and alignment samples need them); `out` is
    # replaced by DATASET/library in __post_init__
    return BuildConfig(out=Path("library"), boxes=True)


@dataclass(frozen=True)
class DatasetConfig:
    """What to build (the defaults are the paper's scale). The library part is `library`, a
    `BuildConfig` whose folder is always `out/library`."""

    out: Path = setting(names=("--out", "-o"), help="Dataset folder (the library part resumes).")
    library: BuildConfig = setting(default_factory=_library_default, exclude=("out",))
    tasks_per_appliance: int = setting(26, names=("--tasks",), min=1, help="Tasks per appliance.")
    none_share: float = setting(0.3, cli=False)
    # observation images of task and closed-loop states (needs pybullet)
    observations: bool = setting(
        True, names=("--observations/--no-observations",), cli_type=Optional[bool], cli_default=None,
        help="Render the observation image of every task's initial state and closed-loop state into "
             "DIR/observations (default: on when pybullet is installed and page images are on).")
    observation_view: str = setting("front", cli=False)
    observation_size: int = setting(224, cli=False)

    def __post_init__(self) -> None:
        # the library lives inside the dataset folder, whatever folder the given BuildConfig named
        folder = Path(self.out) / "library"
        if self.library.out != folder:
            object.__setattr__(self, "library", replace(self.library, out=folder))

    @classmethod
    def from_cli(cls, values: dict[str, Any]) -> "DatasetConfig":
        """The config from command-line values; `--observations` left out means on when pybullet is
        installed and page images are rendered."""
        if values.get("observations") is None:
            from mage_cli.synth.dataset import pybullet_available

            values = {**values, "observations": values["library"].images and pybullet_available()}
        return cls(**values)

    def identity(self) -> dict[str, Any]:
        """The settings dataset.json records (all but the folder and the worker count), in the order
        the manifest has always had them."""
        lib = self.library
        return {"count": lib.count, "tasks_per_appliance": self.tasks_per_appliance, "seed": lib.seed,
                "categories": list(lib.categories), "manuals": lib.manuals, "images": lib.images,
                "none_share": self.none_share, "boxes": lib.boxes, "observations": self.observations,
                "observation_view": self.observation_view, "observation_size": self.observation_size,
                "split": lib.split}
