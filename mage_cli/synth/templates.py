"""Task and plan templates: `templates/<category>.yaml`, schema-validated, with typed placeholders."""

from __future__ import annotations

import string
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from mage_cli.errors import MageError
from mage_cli.fileio import line_of, read_yaml, read_yaml_with_lines
from mage_cli.schemas import check_version, iter_errors, require_shipped, shipped_folder

# The shipped templates: inside an installed wheel, else the checkout's top-level `templates/`.
TEMPLATE_DIR = shipped_folder("templates")

# Placeholders a task text may use, and what fills them.
PLACEHOLDERS = {
    "appliance": "the appliance's display name (microwave oven)",
    "object": "the object moved by load/unload",
    "location": "where load puts the object",
    "source": "where the object starts / returns to",
    "settings": "the settings changed, e.g. 'the power knob at 80%'",
    "with_settings": "' with the power knob at 80%' or '' when no setting changes",
    "duration": "the program duration set by the duration op (10min)",
    "part": "the part of a set_part, toggle or adjust op",
    "value": "the target state label of a set_part/toggle op",
    "steps": "how many positions an adjust op moves",
    "lock": "the name of the lock variable (child lock)",
}


class TemplateError(MageError):
    """A template file is malformed, or a template produced a plan that fails in the simulator."""


@dataclass(frozen=True)
class Template:
    """One paired task/plan template."""

    id: str
    skeleton: tuple[str, ...]
    task: tuple[str, ...]
    settings: tuple[int, int] = (1, 2)
    parts: tuple[str, ...] = ()
    adjust: dict[str, Any] = field(default_factory=dict)
    weight: float = 1.0
    source: str = ""


@dataclass(frozen=True)
class TemplateSet:
    """All templates of a category."""

    category: str
    templates: tuple[Template, ...]
    words: dict[str, tuple[str, ...]]
    source: str
    generic: bool = False  # the category has no templates: these are the generic ones


def _placeholders(text: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(text) if name}


def _read(path: Path) -> tuple[Any, dict[tuple, int]]:
    """Fast C parse when the file is valid; the line-tracking parse only when a message needs lines."""
    try:
        data = read_yaml(path)
    except MageError:  # the line-tracking reader gives the message its line
        return read_yaml_with_lines(path)
    if isinstance(data, dict) and data.get("schema_version") == 1 and not list(iter_errors("templates", data)):
        return data, {}
    return read_yaml_with_lines(path)


def load_templates(path: Path) -> TemplateSet:
    """Read and validate one template file; errors name the file and line."""
    data, lines = _read(Path(path))
    if lines:
        return _load(path, data, lines)
    try:
        return _load(path, data, lines)
    except TemplateError:
        return _load(path, *read_yaml_with_lines(Path(path)))  # again, to name the line


def _load(path: Path, data: Any, lines: dict[tuple, int]) -> TemplateSet:
    try:
        check_version("templates", data, str(path))
    except MageError as err:
        raise TemplateError(err.message, where=f"{path}:1", fix=err.fix) from None
    for where, message in iter_errors("templates", data):
        raise TemplateError(message, where=f"{path}:{line_of(lines, where)}",
                            fix="see schemas/templates.schema.json")
    words = {k: tuple(v) for k, v in data.get("words", {}).items()}
    templates = []
    seen: set[str] = set()
    for k, item in enumerate(data["templates"]):
        where = f"{path}:{line_of(lines, ('templates', k))}"
        if item["id"] in seen:
            raise TemplateError(f"duplicate template id {item['id']!r}", where=where, fix="give each template its own id")
        seen.add(item["id"])
        if not item["id"].startswith(data["category"] + "."):
            raise TemplateError(f"template id {item['id']!r} must start with {data['category']}.", where=where,
                                fix=f"rename it {data['category']}.{item['id'].split('.')[-1]}")
        for text in item["task"]:
            unknown = _placeholders(text) - set(PLACEHOLDERS) - set(words)
            if unknown:
                raise TemplateError(f"unknown placeholder {{{sorted(unknown)[0]}}} in {text!r}", where=where,
                                    fix=f"use one of: {', '.join(sorted(set(PLACEHOLDERS) | set(words)))}")
        if "adjust" in item["skeleton"] and "adjust" not in item:
            raise TemplateError("an adjust op needs an `adjust: {direction: up|down}` entry", where=where,
                                fix="add adjust: {direction: up, steps: [1, 2]}")
        templates.append(Template(id=item["id"], skeleton=tuple(item["skeleton"]), task=tuple(item["task"]),
                                  settings=tuple(item.get("settings", (1, 2))), parts=tuple(item.get("parts", ())),
                                  adjust=dict(item.get("adjust", {})), weight=float(item.get("weight", 1.0)),
                                  source=where))
    return TemplateSet(category=data["category"], templates=tuple(templates), words=words, source=str(path))


GENERIC = "_generic.yaml"  # templates for any appliance, drawn from its HAG alone (no category words)


@lru_cache(maxsize=None)
def templates_for(category: str, folder: Path = TEMPLATE_DIR, *, generic: bool = False) -> TemplateSet:
    """The templates of `category`: `<folder>/<category>.yaml` plus the shared `_common.yaml`. With
    `generic` (what `mage synth-plans` asks for), a category without a file of its own gets the generic templates,
    `_generic.yaml` plus `_common.yaml` (the folder's copies, else the shipped ones): every task they make
    is filled from the appliance's own parts, states, variables, objects and program."""
    own = Path(folder) / f"{category}.yaml"
    common = Path(folder) / "_common.yaml"
    if not own.exists():
        if Path(folder) == TEMPLATE_DIR:
            require_shipped(TEMPLATE_DIR)  # a broken installation, not a missing category file
        if generic:
            if Path(folder) != TEMPLATE_DIR and not any(Path(folder).glob("*.yaml")):
                # an empty or wrong --templates folder is a mistake, not a request for the generic templates
                raise TemplateError("no task templates in this folder", where=str(folder),
                                    fix="point --templates at a folder of <category>.yaml files (see templates/)")
            return _generic_set(category, Path(folder))
        raise TemplateError(f"no templates for category {category!r}", where=str(folder),
                            fix=f"add {own.name} to the template folder (see templates/microwave.yaml); "
                                f"or ask for the generic templates (generic=True)")
    return _merged(category, [p for p in (common, own) if p.exists()], own)


def _generic_set(category: str, folder: Path) -> TemplateSet:
    """`_generic.yaml` and `_common.yaml` for a category that has no templates of its own."""
    paths = [folder / name if (folder / name).exists() else TEMPLATE_DIR / name
             for name in ("_common.yaml", GENERIC)]
    tset = _merged(category, paths, paths[1])
    return TemplateSet(category=category, templates=tset.templates, words=tset.words, source=tset.source,
                       generic=True)


def _merged(category: str, paths: list[Path], source: Path) -> TemplateSet:
    sets = [load_templates(p) for p in paths]
    words: dict[str, tuple[str, ...]] = {}
    templates: list[Template] = []
    for item in sets:
        words.update(item.words)
        templates.extend(item.templates)
    return TemplateSet(category=category, templates=tuple(templates), words=words, source=str(source))
