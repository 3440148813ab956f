"""What a category tells the manual writer beyond its HAG: warnings, installation, care, faults, tips.

Each category module defines `MANUAL_TEXT = CategoryText(...)` next to the code that builds its
instances, so one appliance's knowledge lives in one place. This module holds only the record type,
so that building a HAG never imports the manual renderer.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class CategoryText:
    """What the manual says about one appliance category beyond its controls.

    The text is plain ASCII/latin-1 so that it survives the PDF core fonts unchanged.
    """

    activity: str = "the program"  # subject of "... starts", "... is in progress"
    safety: tuple[str, ...] = ()
    placement: tuple[str, ...] = ()
    first_use: tuple[str, ...] = ()
    cleaning: tuple[str, ...] = ()
    maintenance: tuple[str, ...] = ()
    trouble: tuple[tuple[str, str, str], ...] = ()
    tips: tuple[str, ...] = ()
    heat: bool = True  # the appliance gets hot (cool-down advice)
    fixed: bool = False  # large, installed appliance (no countertop placement advice)
