"""Generic manual text shared by every category, and the lookup of a category's own text.

A category's own warnings, installation notes, care, faults and tips live in its module
(`mage_cli/library/categories/<name>.py`, `MANUAL_TEXT`); unknown categories and plug-ins without
`MANUAL_TEXT` fall back to `GENERIC`. The text is plain ASCII/latin-1 so that it survives the PDF
core fonts unchanged.
"""

from __future__ import annotations

from mage_cli.errors import ResolveError
from mage_cli.library.knowledge import CategoryText
from mage_cli.library.registry import categories, category_module

__all__ = ["CategoryText", "GENERIC", "category_text", "suits"]

GENERIC_SAFETY = (
    "Read all instructions before using the appliance and keep this manual for future reference.",
    "Check that the mains voltage matches the rating plate before connecting the appliance.",
    "Do not operate the appliance with a damaged cord or plug, after it has malfunctioned or if it has been "
    "dropped or damaged in any way. Have it checked by an authorised service centre.",
    "If the supply cord is damaged, it must be replaced by the manufacturer, its service agent or a similarly "
    "qualified person in order to avoid a hazard.",
    "This appliance can be used by children aged 8 years and above and by persons with reduced physical, "
    "sensory or mental capabilities only if they are supervised or have been instructed in its safe use.",
    "Children shall not play with the appliance. Cleaning and user maintenance shall not be made by children "
    "without supervision.",
    "Do not use the appliance outdoors or for any purpose other than its intended household use.",
    "Unplug the appliance from the socket when it is not in use and before cleaning it.",
    "Never pull the plug out of the socket by the cord; always grip the plug itself.",
    "Do not let the cord hang over the edge of a table or counter or touch hot surfaces.",
    "Do not immerse the cord, plug or main body in water or any other liquid.",
    "Do not attempt to repair the appliance yourself. Repairs must only be carried out by qualified personnel.",
    "Use only accessories recommended by the manufacturer; others may cause fire, electric shock or injury.",
    "Do not operate the appliance by means of an external timer or a separate remote-control system.",
)

UNPACKING = (
    "Remove all packaging materials, stickers and protective film from the appliance.",
    "Check the appliance for transport damage. Do not use it if it is damaged; contact your dealer.",
    "Keep plastic bags and packaging away from children: there is a risk of suffocation.",
    "Check that all accessories listed in this manual are present.",
    "Keep the packaging if you may need to transport the appliance later.",
    "Dispose of the packaging in accordance with local recycling regulations.",
)

COUNTERTOP_ONLY = (
    "Place the appliance on a flat, stable and heat-resistant surface.",
    "Keep the appliance away from the edge of the work surface and out of the reach of children.",
    "Do not let the cord hang over the edge of a table or counter or touch hot surfaces.",
    "Never immerse the main body in water or hold it under running water.",
    "Do not immerse the cord, plug or main body in water or any other liquid.",
)
HEAT_ONLY = ("Let the appliance cool down completely before cleaning it.",)

GENERIC_PLACEMENT = (
    "Place the appliance on a flat, stable and heat-resistant surface.",
    "Keep the appliance away from the edge of the work surface and out of the reach of children.",
    "Do not place the appliance near a gas or electric hob, an open flame or another source of heat.",
    "Make sure the plug remains accessible after installation.",
)

ELECTRICAL = (
    "Connect the appliance only to a correctly installed, earthed socket.",
    "Do not use extension cords or multiple socket adapters.",
    "Make sure the cord is not trapped, kinked or in contact with sharp edges.",
    "The appliance must be protected by a suitable fuse or circuit breaker.",
)

GENERIC_FIRST_USE = (
    "Wipe the appliance with a damp cloth and dry it before first use.",
    "Read the operating instructions in this manual before switching the appliance on for the first time.",
    "A slight odour may occur during the first uses; this is normal and will disappear.",
)

GENERIC_CLEANING = (
    "Always switch the appliance off and unplug it before cleaning.",
    "Let the appliance cool down completely before cleaning it.",
    "Wipe the outside with a soft, damp cloth and a little mild detergent, then dry it.",
    "Do not use abrasive cleaners, scouring pads, solvents or sharp objects; they damage the surface.",
    "Never immerse the main body in water or hold it under running water.",
    "Do not use a steam cleaner.",
)

GENERIC_MAINTENANCE = (
    "Store the appliance in a dry place, out of the reach of children, when it is not in use for a long time.",
    "Check the cord and plug regularly for damage.",
    "Have any repair carried out by an authorised service centre only.",
    "At the end of its life, do not dispose of the appliance with household waste; take it to a collection "
    "point for electrical and electronic equipment.",
)

GENERIC_TROUBLE = (
    ("The appliance does not work at all", "The plug is not inserted or there is no power at the socket",
     "Insert the plug firmly; check the socket with another appliance and check the fuse or circuit breaker"),
    ("The appliance switches off during use", "A safety device has tripped because of overheating",
     "Unplug the appliance, let it cool down for at least 30 minutes and try again"),
    ("Unusual smell during the first uses", "Manufacturing residues are burning off",
     "This is normal and stops after a few uses; ventilate the room"),
)

GENERIC_TIPS = (
    "Select the setting before you start; the table shows every position of each control.",
    "If you are unsure, start with a lower setting and increase it as needed.",
    "The default settings are restored when the appliance is switched off or unplugged.",
)

GENERIC = CategoryText()


def suits(text: str, cat: CategoryText) -> bool:
    """False for generic advice that does not fit the category (countertop advice for a fixed one...)."""
    return not ((cat.fixed and text in COUNTERTOP_ONLY) or (not cat.heat and text in HEAT_ONLY))


def category_text(category: object) -> CategoryText:
    """The category's manual text (its module's `MANUAL_TEXT`), or `GENERIC` for an unknown category."""
    if not isinstance(category, str) or not category:
        return GENERIC
    try:
        module = category_module(category)
    except ResolveError:
        return GENERIC
    # Only the exact registered name counts: the registry would also resolve 'Microwave', which the
    # manual has always treated as an unknown category.
    if category not in categories:
        return GENERIC
    text = getattr(module, "MANUAL_TEXT", GENERIC)
    return text if isinstance(text, CategoryText) else GENERIC
