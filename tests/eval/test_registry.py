"""The registry: lazy `"module:attr"` entries and entry points, resolved only when asked for; the planner
registry holds the built-in planners without importing them."""

from __future__ import annotations

import subprocess
import sys
from importlib.metadata import EntryPoint

import pytest

import mage_cli.registry as registry_module
from mage_cli.errors import ResolveError
from mage_cli.registry import Registry, load_reference


def test_lazy_reference_is_imported_on_first_get() -> None:
    reg: Registry[object] = Registry("things", "thing")
    reg.register("dumps", "json:dumps")
    reg.register("path", "pathlib:Path.home")
    reg.register("module", "textwrap")
    assert reg.names() == ["dumps", "path", "module"] and "dumps" in reg
    import json
    import pathlib
    import textwrap

    assert reg.get("dumps") is json.dumps and reg.get("Path") == pathlib.Path.home
    assert reg.get("module") is textwrap
    assert load_reference("json:dumps") is json.dumps


def test_unknown_names_suggest_the_closest() -> None:
    reg: Registry[object] = Registry("things", "thing")
    reg.register("oracle", object())
    with pytest.raises(ResolveError, match="unknown thing 'oracel'") as err:
        reg.get("oracel")
    assert err.value.fix == "did you mean 'oracle'?"


def test_entry_points_are_listed_at_once_and_loaded_when_asked_for(monkeypatch: pytest.MonkeyPatch) -> None:
    groups: list[str] = []

    def fake_entry_points(*, group: str) -> list[EntryPoint]:
        groups.append(group)
        return [EntryPoint("plugin", "json:loads", group), EntryPoint("builtin", "json:dumps", group),
                EntryPoint("broken", "no_such_module_for_mage:thing", group)]

    monkeypatch.setattr(registry_module, "entry_points", fake_entry_points)
    reg: Registry[object] = Registry("gadgets")
    builtin = object()
    reg.register("builtin", builtin)
    assert reg.names() == ["builtin", "plugin", "broken"] and groups == ["mage.gadgets"]
    import json

    assert reg.get("plugin") is json.loads
    assert reg.get("builtin") is builtin  # a plug-in never replaces a built-in
    with pytest.raises(ModuleNotFoundError):
        reg.get("broken")  # a broken plug-in fails only when used


def test_planner_registry_imports_no_planner_module_until_asked() -> None:
    code = ("import sys; from mage_cli.eval.planners import planners, get_planner; "
            "assert planners.names() == ['random', 'oracle', 'openai', 'hf'], planners.names(); "
            "assert 'mage_cli.eval.openai_planner' not in sys.modules and 'mage_cli.train.planner' not in sys.modules; "
            "get_planner('random'); assert 'torch' not in sys.modules; "
            "assert type(get_planner('openai', endpoint='http://127.0.0.1:9/v1')).__name__ == 'OpenAIPlanner'; "
            "from mage_cli.train.planner import HFPlanner; assert planners.get('hf') is HFPlanner")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_categories_resolve_lazily() -> None:
    from mage_cli.library.registry import ALL_CATEGORIES, categories, category_module

    assert categories.names()[:len(ALL_CATEGORIES)] == list(ALL_CATEGORIES)
    assert category_module("rice-cooker").__name__ == "mage_cli.library.categories.rice_cooker"
    with pytest.raises(ResolveError) as err:
        category_module("toastr")
    assert err.value.fix == "did you mean 'toaster'?"
