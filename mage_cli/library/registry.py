"""The 22 appliance categories of the library: 14 benchmark categories (RealAppliance-Bench's, in
its table order) plus 8 more household appliances."""

from __future__ import annotations

import importlib
from types import ModuleType

from mage_cli.registry import Registry

BENCHMARK_CATEGORIES = ("oven", "toaster", "air_fryer", "mixer", "washing_machine", "ice_maker", "microwave",
                        "rice_cooker", "hot_pot", "blender", "coffee_machine", "kettle", "bread_machine", "deep_fryer")
EXTRA_CATEGORIES = ("dishwasher", "clothes_dryer", "refrigerator", "induction_cooktop", "slow_cooker",
                    "air_purifier", "electric_fan", "waffle_maker")
ALL_CATEGORIES = BENCHMARK_CATEGORIES + EXTRA_CATEGORIES

categories: Registry[ModuleType] = Registry("categories", "category")


def _builtin(name: str) -> ModuleType:
    return importlib.import_module(f"mage_cli.library.categories.{name}")


def category_module(name: str) -> ModuleType:
    """The module that builds instances of category `name` (built-in or plug-in)."""
    for cat in ALL_CATEGORIES:
        if cat not in categories._entries:
            try:
                categories.register(cat, _builtin(cat))
            except ModuleNotFoundError as err:
                if err.name != f"mage_cli.library.categories.{cat}":
                    raise
    return categories.get(name)
