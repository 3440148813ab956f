"""The pybullet appliance simulator: procedural scenes from HAGs, rendering, boxes, a Gymnasium env."""

import os as _os
import sys as _sys


def _import_pybullet_quietly() -> None:
    # pybullet prints its build time to the C-level stdout on import; stdout carries our data (JSONL),
    # so that line goes to stderr instead.
    _sys.stdout.flush()
    saved = _os.dup(1)
    try:
        _os.dup2(2, 1)
        import pybullet  # noqa: F401
    finally:
        _os.dup2(saved, 1)
        _os.close(saved)


_import_pybullet_quietly()
