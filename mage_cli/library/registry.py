"""The 22 appliance categories of the library: 14 benchmark categories (RealAppliance-Bench's, in
its table order) plus 8 more household appliances."""

from __future__ import annotations

from types import ModuleType

from mage_cli.registry import Registry

BENCHMARK_CATEGORIES = ("oven", "toaster", "air_fryer", "mixer", "washing_machine", "ice_maker", "microwave",
                        "rice_cooker", "hot_pot", "blender", "coffee_machine", "kettle", "bread_machine", "deep_fryer")
EXTRA_CATEGORIES = ("dishwasher", "clothes_dryer", "refrigerator", "induction_cooktop", "slow_cooker",
                    "air_purifier", "electric_fan", "waffle_maker")
ALL_CATEGORIES = BENCHMARK_CATEGORIES + EXTRA_CATEGORIES

categories: Registry[ModuleType] = Registry("categories", "category")
for _name in ALL_CATEGORIES:  # lazy: a category's module is imported when it is first asked for
    categories.register(_name, f"mage_cli.library.categories.{_name}")


def category_module(name: str) -> ModuleType:
    """The module that builds instances of category `name` (built-in or plug-in)."""
    return categories.get(name)
