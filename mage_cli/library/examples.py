"""The shipped example HAGs: one library instance per category in `examples/hag/`."""

from __future__ import annotations

from pathlib import Path

from mage_cli.hag.io import save_hag
from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.library.variants import build_instance

EXAMPLE_INDEX = 12  # a train instance in every category
EXAMPLE_SEED = 0


def example_instance(category: str) -> dict:
    """The HAG shipped as `examples/hag/<category>.yaml`: the first instance from EXAMPLE_INDEX on that is a
    `schema_version: 1` file. examples/hag is the v1 reference set every later mage reads unchanged; the
    library's v2 panels (numeric keypads and steppers) are built by `mage library`, and hand-written v2
    files live in examples/hag_v2/."""
    index = EXAMPLE_INDEX
    while True:
        hag = build_instance(category, index, EXAMPLE_SEED)
        if hag["schema_version"] == 1:
            return hag
        index += 1


def write_examples(folder: Path) -> list[Path]:
    """(Re)write every category's example HAG into `folder`."""
    paths = []
    for category in ALL_CATEGORIES:
        path = Path(folder) / f"{category}.yaml"
        save_hag(example_instance(category), path)
        paths.append(path)
    return paths
