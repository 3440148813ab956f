"""`mage view HAG`: a contact sheet of the canonical views with part boxes, or the pybullet GUI."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import check_output_file, log
from mage_cli.extras import requires_extra


def view(
    hag: Annotated[Path, typer.Argument(help="HAG YAML file.")],
    sheet: Annotated[Path, typer.Option(help="Contact sheet PNG to write (headless).")] = Path("view.png"),
    size: Annotated[int, typer.Option(min=16, max=4096, help="Pixels per view.")] = 224,
    state: Annotated[Optional[list[str]], typer.Option("--state", "-s", help="Show this state, e.g. door=open.")] = None,
    gui: Annotated[bool, typer.Option(help="Open the pybullet GUI window instead (needs a display).")] = False,
) -> None:
    """Draw the front, oblique and top views with every visible part boxed and named."""
    from mage_cli.hag.io import load_hag

    with requires_extra("mage view"):
        from mage_cli.sim.bullet.scene import ApplianceScene
        from mage_cli.sim.bullet.sheet import contact_sheet
    from mage_cli.sim.symbolic.engine import Simulator

    if not gui:
        check_output_file(sheet, "--sheet")
    loaded = load_hag(hag)
    sim = Simulator(loaded)
    values = sim.to_dict(sim.from_dict(dict(sim.resolve_assignment(s) for s in state or [])))
    if gui:
        scene = ApplianceScene(loaded, gui=True)
        scene.set_state(values)
        log("pybullet GUI open; press Ctrl+C to close")
        try:
            while True:
                time.sleep(0.1)
        except KeyboardInterrupt:
            scene.close()
        return
    contact_sheet(loaded, sheet, size=size, state=values)
    log(f"wrote {sheet}")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("view")(view)
