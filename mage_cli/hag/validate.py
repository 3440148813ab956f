"""Schema and semantic checks of HAG documents; each problem carries a JSON path for its line."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import Any, Iterator, Mapping

from mage_cli.errors import MageError, PlanSyntaxError
from mage_cli.hag.program import table_leaves
from mage_cli.hag.numeric import (COMPARISONS, ENTRY_TYPES, FORMAT_TYPES, NUMERIC_TYPES, Numeric, NumericValueError,
                                  numeric_from_dict)
from mage_cli.hag.model import FOCUS, FOCUS_REF, NO_FOCUS, chord_edges, chord_names, parse_millis
from mage_cli.plan.values import parse_duration
from mage_cli.plan.vocabulary import APPLIANCE_ACTIONS
from mage_cli.schemas import SUPPORTED_VERSIONS, check_version, iter_errors

COMPLEMENTS = {"open": "close", "close": "open", "lift": "lower", "lower": "lift", "push": "pull",
               "pull": "push", "toggle": "toggle", "press": "press", "set": "set", "rotate": "rotate", "hold": "hold"}


@dataclass(frozen=True)
class Problem:
    """One problem found in a HAG document."""

    path: tuple
    message: str


def check_hag(data: Any) -> list[Problem]:
    """All problems of a parsed HAG document: version, schema, then semantics."""
    try:
        check_version("hag", data, "")
    except MageError as err:
        return [Problem(("schema_version",), f"{err.message} (fix: {err.fix})")]
    schema_problems = [Problem(path, message) for path, message in iter_errors("hag", data)]
    if schema_problems:
        return schema_problems
    return list(_semantic(data))


def draft_lacks(data: Mapping[str, Any], layer: str) -> bool:
    """Whether `data` is a draft whose `draft.lacks` names `layer` (docs/hag-format.md, "Drafts")."""
    draft = data.get("draft")
    return isinstance(draft, Mapping) and layer in (draft.get("lacks") or ())


def _components(data: Mapping[str, Any]) -> dict[str, tuple[str, Any]]:
    """Component id -> (kind, definition) for parts with state, variables and objects."""
    out: dict[str, tuple[str, Any]] = {}
    for part in data["parts"]:
        if part["states"]["type"] not in ("momentary", "display"):
            out[part["id"]] = ("part", part)
    for var in data.get("variables", ()):
        out[var["id"]] = ("variable", var)
    for obj in data.get("objects", ()):
        out[obj["id"]] = ("object", obj)
    return out


def _is_numeric(comps: Mapping[str, tuple[str, Any]], comp: str) -> bool:
    return comp in comps and comps[comp][0] == "variable" and comps[comp][1]["type"] in NUMERIC_TYPES


def _allowed_values(kind: str, item: Mapping[str, Any]) -> set[str] | None:
    if kind == "part":
        return {n["id"] for n in item["states"].get("nodes", ())}
    if kind == "variable":
        if item["type"] == FOCUS:
            return set(item.get("fields", ())) | {NO_FOCUS}
        return set(item.get("values", ())) if item["type"] == "enum" else None
    return set(item["locations"]) | {f"held:{loc}" for loc in item["locations"]}


def _check_condition(cond: Mapping[str, Any], comps: Mapping[str, tuple[str, Any]], path: tuple) -> Iterator[Problem]:
    for comp, spec in cond.items():
        if comp not in comps:
            yield Problem(path + (comp,), f"condition names unknown component {comp!r}")
            continue
        if _is_numeric(comps, comp):
            yield from _check_numeric_spec(spec, comps[comp][1], path + (comp,))
            continue
        if _has_comparison(spec):
            yield Problem(path + (comp,), f"{comp!r} is not a numeric variable; ge/gt/le/lt compare numbers only")
            continue
        kind, item = comps[comp]
        allowed = _allowed_values(kind, item)
        values = spec["not"] if isinstance(spec, dict) else spec
        values = values if isinstance(values, list) else [values]
        for value in values:
            if allowed is not None and str(value) not in allowed:
                yield Problem(path + (comp,), f"{comp!r} has no value {value!r} (values: {', '.join(sorted(allowed))})")


def _has_comparison(spec: Any) -> bool:
    if isinstance(spec, dict):
        return _has_comparison(spec["not"]) if "not" in spec else True
    return False


def _numeric_of(var: Mapping[str, Any]) -> Numeric | None:
    return numeric_from_dict(var) if not list(_check_numeric(var, ())) else None


def _check_numeric_spec(spec: Any, var: Mapping[str, Any], path: tuple) -> Iterator[Problem]:
    """Every literal of a condition on a numeric variable reads as one of its values."""
    numeric = _numeric_of(var)
    if numeric is None:
        return  # the declaration itself is reported
    if isinstance(spec, dict) and "not" in spec:
        yield from _check_numeric_spec(spec["not"], var, path + ("not",))
        return
    if isinstance(spec, dict):
        items = [(op, bound) for op, bound in spec.items() if op in COMPARISONS]
    elif isinstance(spec, list):
        items = list(enumerate(spec))
    else:
        items = [(None, spec)]
    for key, literal in items:
        where = path if key is None else path + (key,)
        try:
            numeric.parse(literal)
        except NumericValueError as err:
            yield Problem(where, f"{var['id']!r}: {err}")


def _check_effects(effects: Mapping[str, Any], comps: Mapping[str, tuple[str, Any]], path: tuple,
                   when: Mapping[str, Any] | None = None) -> Iterator[Problem]:
    yield from _check_focus_effects(effects, comps, path, when or {})
    effects = _without_focus_refs(effects)
    plain_set = {c: v for c, v in effects.get("set", {}).items() if not _is_numeric(comps, c)}
    yield from _check_condition(plain_set, comps, path + ("set",))
    for comp, value in effects.get("set", {}).items():
        if _is_numeric(comps, comp):
            yield from _check_numeric_value(comps[comp][1], value, path + ("set", comp), "set")
    for i, comp in enumerate(effects.get("clear", ())):
        if comp not in comps or comps[comp][0] != "variable" or comps[comp][1]["type"] not in ("digits", *NUMERIC_TYPES):
            yield Problem(path + ("clear", i), f"clear needs a digits or numeric variable, {comp!r} is not one")
    for comp, digits in effects.get("append", {}).items():
        where = path + ("append", comp)
        if _is_numeric(comps, comp):
            if "entry" not in comps[comp][1]:
                yield Problem(where, f"append types keypad digits, but numeric variable {comp!r} has no `entry` "
                                     f"(add entry: number, mmss, hhmm, minutes or seconds)")
            elif not str(digits).isdigit():
                yield Problem(where, f"a keypad types digits, not {digits!r}")
        elif comp not in comps or comps[comp][0] != "variable" or comps[comp][1]["type"] != "digits":
            yield Problem(where, f"append needs a digits variable or a numeric variable with a keypad entry, "
                                 f"{comp!r} is not one")
    for key in ("inc", "dec"):
        named = effects.get(key)
        if named is None:
            continue
        for comp in ([named] if isinstance(named, str) else list(named)):
            where = path + (key,) if isinstance(named, str) else path + (key, comp)
            if not _is_numeric(comps, comp):
                what = "an unknown component" if comp not in comps else "not a numeric variable"
                yield Problem(where, f"{key} needs a numeric variable (schema_version 2); {comp!r} is {what}")
    for comp, amount in effects.get("add", {}).items():
        where = path + ("add", comp)
        if not _is_numeric(comps, comp):
            what = "an unknown component" if comp not in comps else "not a numeric variable"
            yield Problem(where, f"add needs a numeric variable (schema_version 2); {comp!r} is {what}")
            continue
        numeric = _numeric_of(comps[comp][1])
        if numeric is None:
            continue
        try:
            value = numeric.parse(amount, amount=True)
        except NumericValueError as err:
            yield Problem(where, f"add to {comp!r}: {err}")
            continue
        if value == 0:
            yield Problem(where, f"add to {comp!r} changes nothing")
        elif not numeric.on_grid(numeric.min + abs(value)):
            yield Problem(where, f"add to {comp!r}: {amount} is not a whole number of steps "
                                 f"of {numeric.amount_text(numeric.step)}")
    for comp in effects.get("set", {}):
        if comp in comps and comps[comp][0] == "variable" and comps[comp][1]["type"] == "digits":
            yield Problem(path + ("set", comp), f"set cannot write digits variable {comp!r}; use append/clear")


def _check_numeric_value(var: Mapping[str, Any], literal: Any, path: tuple, what: str) -> Iterator[Problem]:
    """A literal written into a numeric variable (set, initial) reads as a value it can hold."""
    numeric = _numeric_of(var)
    if numeric is None:
        return
    try:
        value = numeric.parse(literal)
    except NumericValueError as err:
        yield Problem(path, f"{what} {var['id']!r}: {err}")
        return
    if not numeric.min <= value <= numeric.max and not (numeric.entry and value == numeric.lowest):
        yield Problem(path, f"{what} {var['id']!r} to {numeric.text(value)}, outside its range "
                            f"{numeric.text(numeric.min)}..{numeric.text(numeric.max)}")
    elif not numeric.entry and not numeric.on_grid(value):
        yield Problem(path, f"{what} {var['id']!r} to {numeric.text(value)}, which is not min plus whole steps "
                            f"of {numeric.amount_text(numeric.step)}")


def _without_focus_refs(effects: Mapping[str, Any]) -> Mapping[str, Any]:
    """The effects with every `@focus` entry (and `next`) left out: `_check_focus_effects` checks those."""
    refs = [k for k in ("inc", "dec", "append", "clear") if k in effects]
    if "next" not in effects and not any(_refs_focus(effects[k]) for k in refs):
        return effects
    out = {k: v for k, v in effects.items() if k != "next"}
    for key in refs:
        value = effects[key]
        if isinstance(value, str):
            if value.startswith(FOCUS_REF):
                del out[key]
        elif isinstance(value, list):
            out[key] = [c for c in value if not str(c).startswith(FOCUS_REF)]
        else:
            out[key] = {c: v for c, v in value.items() if not c.startswith(FOCUS_REF)}
    return out


def _refs_focus(value: Any) -> bool:
    names = [value] if isinstance(value, str) else list(value)
    return any(str(n).startswith(FOCUS_REF) for n in names)


def _focus_refs(effects: Mapping[str, Any]) -> Iterator[tuple[str, str, tuple]]:
    """(effect key, focus variable id, path suffix) for every `@focus` entry of `effects`."""
    for key in ("inc", "dec", "append", "clear"):
        value = effects.get(key)
        if value is None:
            continue
        if isinstance(value, str):
            if value.startswith(FOCUS_REF):
                yield key, value[1:], (key,)
            continue
        for i, name in enumerate(value):
            if str(name).startswith(FOCUS_REF):
                yield key, str(name)[1:], (key, i) if isinstance(value, list) else (key, name)


def _is_focus(comps: Mapping[str, tuple[str, Any]], comp: str) -> bool:
    return comp in comps and comps[comp][0] == "variable" and comps[comp][1]["type"] == FOCUS


def _check_focus_effects(effects: Mapping[str, Any], comps: Mapping[str, tuple[str, Any]], path: tuple,
                         when: Mapping[str, Any]) -> Iterator[Problem]:
    """`inc: "@f"`, `append: {"@f": "7"}`, `clear: ["@f"]` and `next: f` (v2): `f` is a focus variable, and
    each field it may point at here (its fields, or those the edge's `when` allows) takes the effect."""
    for key, focus, suffix in _focus_refs(effects):
        where = path + suffix
        if not _is_focus(comps, focus):
            what = "an unknown component" if focus not in comps else "not a focus variable"
            yield Problem(where, f"{key} @{focus}: {focus!r} is {what}; @ names a focus variable "
                                 f"(type: focus, schema_version 2)")
            continue
        for fld in _fields_here(comps[focus][1], when.get(focus)):
            if fld not in comps or comps[fld][0] != "variable":
                continue  # the focus declaration reports it
            var = comps[fld][1]
            if key in ("inc", "dec", "clear") and var["type"] not in NUMERIC_TYPES:
                yield Problem(where, f"{key} @{focus} would {key} field {fld!r}, which is not a numeric variable")
            elif key == "append" and (var["type"] not in NUMERIC_TYPES or "entry" not in var):
                yield Problem(where, f"append @{focus} types digits into field {fld!r}, which has no keypad `entry`;"
                                     f" guard the edge with when: {{{focus}: ...}} or add an entry")
            elif key == "append" and not str(effects["append"]["@" + focus]).isdigit():
                yield Problem(where, f"a keypad types digits, not {effects['append']['@' + focus]!r}")
    named = effects.get("next")
    if named is not None:
        for i, focus in enumerate([named] if isinstance(named, str) else named):
            if not _is_focus(comps, focus):
                what = "an unknown component" if focus not in comps else "not a focus variable"
                yield Problem(path + (("next",) if isinstance(named, str) else ("next", i)),
                              f"next moves a focus; {focus!r} is {what}")


def _fields_here(focus: Mapping[str, Any], pinned: Any) -> list[str]:
    """The fields a focus may name where a condition pins it (a value, a list, or nothing)."""
    fields = list(focus.get("fields", ()))
    if isinstance(pinned, str):
        return [f for f in fields if f == pinned]
    if isinstance(pinned, list):
        return [f for f in fields if f in pinned]
    return fields


def _semantic(data: Mapping[str, Any]) -> Iterator[Problem]:
    yield from _check_ids(data)
    comps = _components(data)
    pages = {p["number"] for p in data["pages"]}
    yield from (_check_draft_pages(data) if "draft" in data else _check_pages(data))
    yield from _check_names(data)
    for i, part in enumerate(data["parts"]):
        yield from _check_part(part, ("parts", i), comps, pages, data)
    yield from _check_variables(data)
    yield from _check_logic(data, comps)
    yield from _check_objects(data, comps)
    yield from _check_v2_actions(data, comps)


def _check_pages(data: Mapping[str, Any]) -> Iterator[Problem]:
    """A reviewed HAG lists every page of its manual, numbered 1..page_count."""
    if data["document"]["page_count"] != len(data["pages"]):
        yield Problem(("document", "page_count"),
                      f"page_count is {data['document']['page_count']} but {len(data['pages'])} pages are listed")
    for i, page in enumerate(data["pages"]):
        if page["number"] != i + 1:
            yield Problem(("pages", i, "number"), f"page {page['number']} is listed as page {i + 1}; number pages 1..N")


def _check_draft_pages(data: Mapping[str, Any]) -> Iterator[Problem]:
    """A draft may list a subset of the manual's pages (those of one language), in order, within page_count."""
    count, previous = data["document"]["page_count"], 0
    for i, page in enumerate(data["pages"]):
        if page["number"] > count:
            yield Problem(("pages", i, "number"), f"page {page['number']} is past the manual's page_count {count}")
        elif page["number"] <= previous:
            yield Problem(("pages", i, "number"), f"page {page['number']} follows page {previous}; list pages in order, once each")
        previous = page["number"]
    for language, numbers in data["document"].get("languages", {}).items():
        for number in numbers:
            if number > count:
                yield Problem(("document", "languages", language),
                              f"page {number} is past the manual's page_count {count}")
                break


def _check_ids(data: Mapping[str, Any]) -> Iterator[Problem]:
    seen: dict[str, tuple] = {}
    groups = [("parts", data["parts"]), ("variables", data.get("variables", ())), ("objects", data.get("objects", ()))]
    for group, items in groups:
        for i, item in enumerate(items):
            if item["id"] in seen:
                yield Problem((group, i, "id"), f"duplicate id {item['id']!r} (also at {'.'.join(map(str, seen[item['id']]))})")
            else:
                seen[item["id"]] = (group, i)
    counts = Counter(loc["id"] for loc in data.get("locations", ()))
    for i, loc in enumerate(data.get("locations", ())):
        if counts[loc["id"]] > 1:
            yield Problem(("locations", i, "id"), f"duplicate location id {loc['id']!r}")


def _check_names(data: Mapping[str, Any]) -> Iterator[Problem]:
    for group in ("parts", "objects", "locations"):
        owner: dict[str, str] = {}
        for i, item in enumerate(data.get(group, ())):
            for j, name in enumerate([item["name"], *item.get("aliases", ())]):
                key = name.strip().lower()
                if key in owner and owner[key] != item["id"]:
                    where = (group, i, "name") if j == 0 else (group, i, "aliases", j - 1)
                    yield Problem(where, f"name {name!r} is used by both {owner[key]!r} and {item['id']!r}")
                owner.setdefault(key, item["id"])


def _check_part(part: Mapping[str, Any], path: tuple, comps: Mapping[str, Any], pages: set[int],
                data: Mapping[str, Any]) -> Iterator[Problem]:
    graph = part["states"]
    gpath = path + ("states",)
    nodes = [n["id"] for n in graph.get("nodes", ())]
    for j, page in enumerate(part.get("pages", ())):
        if page not in pages:
            yield Problem(path + ("pages", j), f"part {part['id']!r} cites page {page}, which the manual does not have")
    prov_page = part["provenance"].get("page")
    if prov_page is not None and prov_page not in pages:
        yield Problem(path + ("provenance", "page"), f"provenance cites page {prov_page}, which does not exist")
    behind = part.get("layout", {}).get("behind")
    if behind is not None and behind not in {p["id"] for p in data["parts"]}:
        yield Problem(path + ("layout", "behind"), f"layout.behind names unknown part {behind!r}")
    if graph["type"] == "display":
        yield from _check_display(part, path, comps, data)
        return
    if graph["type"] == "momentary":
        if nodes:
            yield Problem(gpath + ("nodes",), "a momentary part has no nodes; use type discrete for a part with states")
    else:
        if not nodes:
            if not draft_lacks(data, "states"):  # a draft whose state layer is still to write may stop here
                yield Problem(gpath, f"a {graph['type']} part needs nodes")
            return
        dup = [n for n, c in Counter(nodes).items() if c > 1]
        if dup:
            yield Problem(gpath + ("nodes",), f"duplicate node id(s) {', '.join(dup)}")
        labels = Counter(n["label"].lower() for n in graph["nodes"])
        for k, node in enumerate(graph["nodes"]):
            if labels[node["label"].lower()] > 1:
                yield Problem(gpath + ("nodes", k, "label"), f"label {node['label']!r} is used by two states")
        if "initial" not in graph:
            yield Problem(gpath, "missing initial state")
        elif graph["initial"] not in nodes:
            yield Problem(gpath + ("initial",), f"initial state {graph['initial']!r} is not a node of {part['id']!r}")
        if graph["type"] == "binary" and len(nodes) != 2:
            yield Problem(gpath + ("nodes",), f"a binary part has exactly 2 nodes, {part['id']!r} has {len(nodes)}")
        if graph["type"] == "continuous":
            for k, node in enumerate(graph["nodes"]):
                if "value" not in node or "angle" not in node:
                    yield Problem(gpath + ("nodes", k), f"continuous state {node['id']!r} needs value and angle")
    if not graph.get("edges"):
        if not draft_lacks(data, "states"):
            yield Problem(gpath, f"part {part['id']!r} has no action edges; nothing can operate it")
        return
    for k, edge in enumerate(graph["edges"]):
        yield from _check_edge(edge, gpath + ("edges", k), graph, nodes, comps)
    if graph["type"] != "momentary" and nodes and graph.get("initial") in nodes:
        yield from _check_reachability(part, gpath, data)


def _check_display(part: Mapping[str, Any], path: tuple, comps: Mapping[str, Any],
                   data: Mapping[str, Any]) -> Iterator[Problem]:
    """A display shows existing stateful parts and variables, has no state graph of its own, and no
    interlock or edge acts on it (nothing operates a display)."""
    graph = part["states"]
    for key in ("nodes", "edges", "initial"):
        if key in graph:
            yield Problem(path + ("states", key), f"a display has no {key}; it shows the components named in `shows`")
    for j, comp in enumerate(part.get("shows", ())):
        if comp == part["id"]:
            yield Problem(path + ("shows", j), "a display cannot show itself")
        elif comp not in comps or comps[comp][0] == "object":
            yield Problem(path + ("shows", j), f"display shows unknown component {comp!r}; name stateful parts or variables")
    if Counter(part.get("shows", ())).most_common(1)[0][1] > 1:
        yield Problem(path + ("shows",), "a display names a component twice")
    yield from _check_condition(part.get("lit", {}), comps, path + ("lit",))
    for i, lock in enumerate(data.get("logic", {}).get("interlocks", ())):
        if part["id"] in lock["blocks"].get("parts", ()):
            yield Problem(("logic", "interlocks", i, "blocks", "parts"),
                          f"interlock blocks display {part['id']!r}; a display accepts no action to block")


def _check_edge(edge: Mapping[str, Any], path: tuple, graph: Mapping[str, Any], nodes: list[str],
                comps: Mapping[str, Any]) -> Iterator[Problem]:
    action = edge["action"]
    if action not in APPLIANCE_ACTIONS:
        yield Problem(path + ("action",), f"unknown action {action!r} (appliance actions: {', '.join(APPLIANCE_ACTIONS)})")
    if graph["type"] == "momentary":
        if "from" in edge or "to" in edge:
            yield Problem(path, "edges of a momentary part have no from/to")
    else:
        for key in ("from", "to"):
            if key not in edge:
                yield Problem(path, f"edge needs `{key}`")
            elif edge[key] not in nodes:
                yield Problem(path + (key,), f"edge {key} {edge[key]!r} is not a state of this part (states: {', '.join(nodes)})")
    if action == "rotate" and ("direction" not in edge or "angle" not in edge):
        yield Problem(path, "a rotate edge needs direction and angle")
    if action == "hold" and "duration" not in edge:
        yield Problem(path, "a hold edge needs a duration, e.g. 3s")
    if "duration" in edge:
        try:
            parse_duration(edge["duration"])
        except PlanSyntaxError as err:
            yield Problem(path + ("duration",), err.message)
    for key in ("when", "requires"):
        yield from _check_condition(edge.get(key, {}), comps, path + (key,))
    yield from _check_effects(edge.get("effects", {}), comps, path + ("effects",), edge.get("when", {}))
    if "repeat" in edge:
        yield from _check_repeat(edge, path, graph["type"], comps)


def _check_repeat(edge: Mapping[str, Any], path: tuple, part_type: str,
                  comps: Mapping[str, Any]) -> Iterator[Problem]:
    """Hold-to-repeat: on a hold edge of a momentary key, with a numeric step to repeat, an interval above
    zero, and a hold duration at least one interval long."""
    where = path + ("repeat",)
    if edge["action"] != "hold":
        yield Problem(where, f"repeat is for hold edges (auto-repeat while held), not {edge['action']!r}")
        return
    if part_type != "momentary":
        yield Problem(where, "repeat needs a momentary key (a part with states changes on each firing)")
        return
    effects = edge.get("effects", {})
    steps = [c for key in ("inc", "dec") if key in effects
             for c in ([effects[key]] if isinstance(effects[key], str) else list(effects[key]))]
    steps += list(effects.get("add", {}))
    numeric = [c for c in steps if _is_numeric(comps, c) or (c.startswith(FOCUS_REF) and _is_focus(comps, c[1:]))]
    if not numeric:
        yield Problem(where, "repeat without a numeric effect: a repeating key steps a number "
                             "(effects: {inc: var}, {dec: var}, {add: {var: amount}} or inc: \"@focus\")")
    every = parse_millis(edge["repeat"]["every"])
    if every <= 0:
        yield Problem(where + ("every",), "repeat every must be longer than 0s")
    elif "duration" in edge and parse_millis(edge["duration"]) < every:
        yield Problem(path + ("duration",), f"hold duration {edge['duration']} is shorter than the repeat interval "
                                            f"{edge['repeat']['every']}; the key counts as held before it repeats")


def _reachable(graph: Mapping[Any, set], start: Any) -> set:
    """START and every node reachable from it (what networkx's descendants gave, plus START)."""
    seen, todo = {start}, [start]
    while todo:
        for nxt in graph.get(todo.pop(), ()):
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def _check_reachability(part: Mapping[str, Any], path: tuple, data: Mapping[str, Any]) -> Iterator[Problem]:
    graph = part["states"]
    # a plain adjacency walk: networkx cost ~0.1 s of import on every `mage` start for this one call
    g: dict[Any, set] = {n["id"]: set() for n in graph["nodes"]}
    for edge in graph["edges"]:
        if "from" in edge and "to" in edge:
            g.setdefault(edge["from"], set()).add(edge["to"])
            g.setdefault(edge["to"], set())
    set_by_effects = _values_set_elsewhere(data, part["id"])
    reachable = _reachable(g, graph["initial"])
    for target in set_by_effects:
        if target in g:
            reachable |= _reachable(g, target)
    for k, node in enumerate(graph["nodes"]):
        if node["id"] not in reachable:
            yield Problem(path + ("nodes", k), f"state {node['id']!r} of {part['id']!r} is unreachable from {graph['initial']!r}")
    irreversible = {(e["from"], e["to"]) for e in graph["edges"] if e.get("irreversible") and "from" in e}
    for edge in graph["edges"]:
        if "from" not in edge or "to" not in edge or edge["from"] == edge["to"]:
            continue
        back = (any(o.get("from") == edge["to"] and o.get("to") == edge["from"] for o in graph["edges"])
                or edge["from"] in set_by_effects)  # e.g. a latched lid opened by its release button
        if graph["type"] == "binary" and not back and (edge["from"], edge["to"]) not in irreversible:
            yield Problem(path + ("edges", graph["edges"].index(edge)),
                          f"binary edge {edge['from']}->{edge['to']} has no complementary edge; add one or mark it irreversible")


def _values_set_elsewhere(data: Mapping[str, Any], comp: str) -> set[str]:
    out: set[str] = set()
    for part in data["parts"]:
        for edge in part["states"].get("edges", ()):
            if comp in edge.get("effects", {}).get("set", {}):
                out.add(str(edge["effects"]["set"][comp]))
    logic = data.get("logic", {})
    for rule in logic.get("rules", ()):
        if comp in rule["set"]:
            out.add(str(rule["set"][comp]))
    finish = logic.get("program", {}).get("on_finish", {}).get("set", {})
    if comp in finish:
        out.add(str(finish[comp]))
    others = [t.get("effects", {}) for t in logic.get("timers", ())]  # v2: what timers and keep-warm set
    others.append(logic.get("program", {}).get("keep_warm", {}).get("on_end", {}))
    others += [e.get("effects", {}) for c in logic.get("chords", ()) for e in chord_edges(c)]
    others += [e.get("effects", {}) for e in logic.get("events", ())]
    for effects in others:  # v2: a timer, a chord or an event may set a part too
        if comp in effects.get("set", {}):
            out.add(str(effects["set"][comp]))
    return out


NUMERIC_KEYS = ("min", "max", "step", "unit", "at_end", "entry", "max_digits", "format")


def _check_numeric(var: Mapping[str, Any], path: tuple) -> Iterator[Problem]:
    """The declaration of a numeric variable: bounds that read, min <= max, a step dividing the range,
    an entry and a display format that fit the type."""
    kind = var["type"]
    for key in ("values", "max_length"):
        if key in var:
            yield Problem(path + (key,), f"a {kind} variable has min/max/step, not {key}")
    for key in ("min", "max"):
        if key not in var:
            yield Problem(path, f"{kind} variable {var['id']!r} needs {key}")
    if "min" not in var or "max" not in var:
        return
    probe = Numeric(kind, 0, 0, 1, var.get("unit"))
    if kind != "number" and "unit" in var:
        yield Problem(path + ("unit",), f"a {kind} counts in h/min/s; drop unit (write values such as 1min30s)")
        return
    if kind == "number":
        for key in ("min", "max", "step"):
            if key in var and (isinstance(var[key], bool) or not isinstance(var[key], (int, float))):
                yield Problem(path + (key,), f"{key} of number variable {var['id']!r} must be a plain number, "
                                             f"not {var[key]!r}")
                return
    else:
        for key in ("min", "max", "step"):
            if key not in var:
                continue
            try:
                probe.parse(var[key], amount=key == "step")
            except NumericValueError as err:
                yield Problem(path + (key,), f"{key} of {var['id']!r}: {err}")
                return
    numeric = numeric_from_dict(var)
    if numeric.min > numeric.max:
        yield Problem(path + ("min",), f"min {numeric.text(numeric.min)} is above max {numeric.text(numeric.max)}")
        return
    if numeric.step <= 0:
        yield Problem(path + ("step",), f"step must be positive, not {numeric.amount_text(numeric.step)}")
        return
    if not numeric.on_grid(numeric.max):
        yield Problem(path + ("step",), f"step {numeric.amount_text(numeric.step)} does not divide the range "
                                        f"{numeric.text(numeric.min)}..{numeric.text(numeric.max)}; "
                                        f"max must be min plus whole steps")
        return
    entry, fmt = var.get("entry"), var.get("format")
    if entry is not None and kind not in ENTRY_TYPES[entry]:
        yield Problem(path + ("entry",), f"entry {entry} reads digits as a {' or '.join(ENTRY_TYPES[entry])}, "
                                         f"not a {kind}")
    if fmt is not None and kind not in FORMAT_TYPES[fmt]:
        yield Problem(path + ("format",), f"format {fmt} shows a {' or '.join(FORMAT_TYPES[fmt])}, not a {kind}")
    if entry is not None and kind == "number" and numeric.decimals:
        yield Problem(path + ("entry",), "a keypad types whole numbers; this variable has decimals")


def _check_variables(data: Mapping[str, Any]) -> Iterator[Problem]:
    for i, var in enumerate(data.get("variables", ())):
        path = ("variables", i)
        if "fields" in var and var["type"] != FOCUS:
            yield Problem(path + ("fields",), f"fields is for focus variables, not {var['type']}")
        if var["type"] == FOCUS:
            yield from _check_focus_variable(var, path, data)
            continue
        if var["type"] in NUMERIC_TYPES:
            declared = list(_check_numeric(var, path))
            yield from declared
            if not declared and "initial" in var:
                yield from _check_numeric_value(var, var["initial"], path + ("initial",), "initial")
            continue
        for key in NUMERIC_KEYS:
            if key in var:
                yield Problem(path + (key,), f"{key} is for number, duration and time variables, not {var['type']}")
        if var["type"] == "enum":
            if "values" not in var:
                yield Problem(path, f"enum variable {var['id']!r} needs values")
            elif "initial" in var and var["initial"] not in var["values"]:
                yield Problem(path + ("initial",), f"initial {var['initial']!r} is not one of {var['values']}")
        elif var.get("initial", "") and not str(var["initial"]).isdigit():
            yield Problem(path + ("initial",), "a digits variable starts empty or with digits")
        for value in var.get("display", {}):
            if var["type"] != "enum" or value not in var.get("values", ()):
                yield Problem(path + ("display", value), f"display text for {value!r}, which is not a value of {var['id']!r}")


def _check_focus_variable(var: Mapping[str, Any], path: tuple, data: Mapping[str, Any]) -> Iterator[Problem]:
    """A focus variable names the numeric variables (its fields) that +/- keys edit in turn."""
    for key in ("values", "max_length", *NUMERIC_KEYS):
        if key in var:
            yield Problem(path + (key,), f"a focus variable has fields, not {key}")
    fields = var.get("fields")
    if not fields:
        yield Problem(path, f"focus variable {var['id']!r} needs fields (the numeric variables it points at)")
        return
    variables = {v["id"]: v for v in data.get("variables", ())}
    for j, fld in enumerate(fields):
        if fld not in variables:
            yield Problem(path + ("fields", j), f"focus field {fld!r} is not a variable of this HAG")
        elif variables[fld]["type"] not in NUMERIC_TYPES:
            yield Problem(path + ("fields", j), f"focus field {fld!r} is a {variables[fld]['type']} variable; "
                                                f"a focus points at numeric variables (number, duration, time)")
        elif fields.index(fld) != j:
            yield Problem(path + ("fields", j), f"focus field {fld!r} is listed twice")
    if "initial" in var and var["initial"] not in (*fields, NO_FOCUS):
        yield Problem(path + ("initial",), f"initial focus {var['initial']!r} is not one of its fields "
                                           f"({', '.join(fields)}) or {NO_FOCUS}")


def _check_v2_actions(data: Mapping[str, Any], comps: Mapping[str, Any]) -> Iterator[Problem]:
    """Chords (keys that exist, are momentary and on the panel, a name no part uses) and events (a
    condition on known components, effects that change something)."""
    logic = data.get("logic", {})
    parts = {p["id"]: p for p in data["parts"]}
    names = {n.strip().lower(): p["id"] for p in data["parts"] for n in [p["name"], *p.get("aliases", ())]}
    taken = set(comps) | set(parts)
    for i, chord in enumerate(logic.get("chords", ())):
        path = ("logic", "chords", i)
        if chord["id"] in taken:
            yield Problem(path + ("id",), f"chord id {chord['id']!r} is already used by a part or variable")
        taken.add(chord["id"])
        for j, key in enumerate(chord["keys"]):
            if key not in parts:
                yield Problem(path + ("keys", j), f"chord names unknown key {key!r} (keys are part ids)")
            elif parts[key]["states"]["type"] != "momentary":
                yield Problem(path + ("keys", j), f"chord key {key!r} is a {parts[key]['states']['type']} part; "
                                                  f"a chord presses momentary keys")
            elif chord["keys"].index(key) != j:
                yield Problem(path + ("keys", j), f"chord names key {key!r} twice")
        key_names = tuple(parts[k]["name"] for k in chord["keys"] if k in parts)
        for name in chord_names(chord["name"], key_names) + tuple(chord.get("aliases", ())):
            owner = names.get(name.strip().lower())
            if owner is not None:
                yield Problem(path + ("name",), f"chord name {name!r} is also the name of part {owner!r}")
            names.setdefault(name.strip().lower(), chord["id"])
        edges_path = path + ("edges",) if "edges" in chord else path
        for k, edge in enumerate(chord_edges(chord)):
            where = edges_path + (k,) if "edges" in chord else path
            if edge.get("action") not in ("press", "hold"):
                yield Problem(where + ("action",), f"a chord is pressed or held, not {edge.get('action')!r}")
            if edge.get("action") == "hold" and "duration" not in edge:
                yield Problem(where, "a held chord needs a duration, e.g. 3s")
            for key in ("when", "requires"):
                yield from _check_condition(edge.get(key, {}), comps, where + (key,))
            yield from _check_effects(edge.get("effects", {}), comps, where + ("effects",), edge.get("when", {}))
            if "repeat" in edge:
                yield from _check_repeat(edge, where, "momentary", comps)
    for i, event in enumerate(logic.get("events", ())):
        path = ("logic", "events", i)
        if event["id"] in taken:
            yield Problem(path + ("id",), f"event id {event['id']!r} is already used")
        taken.add(event["id"])
        yield from _check_condition(event.get("when", {}), comps, path + ("when",))
        if not any(event["effects"].get(k) for k in ("set", "inc", "dec", "add", "append", "clear", "next")):
            yield Problem(path + ("effects",), f"event {event['id']!r} has no effects; say what it changes "
                                               f"(e.g. set: {{water: low}})")
        yield from _check_effects(event["effects"], comps, path + ("effects",), event.get("when", {}))


def _check_logic(data: Mapping[str, Any], comps: Mapping[str, Any]) -> Iterator[Problem]:
    logic = data.get("logic", {})
    part_ids = {p["id"] for p in data["parts"]}
    for i, lock in enumerate(logic.get("interlocks", ())):
        path = ("logic", "interlocks", i)
        yield from _check_condition(lock["when"], comps, path + ("when",))
        if not lock["blocks"]:
            yield Problem(path + ("blocks",), "blocks needs parts or all_except")
        for key in ("parts", "all_except"):
            for j, pid in enumerate(lock["blocks"].get(key, ())):
                if pid not in part_ids:
                    yield Problem(path + ("blocks", key, j), f"interlock names unknown part {pid!r}")
    for i, rule in enumerate(logic.get("rules", ())):
        path = ("logic", "rules", i)
        yield from _check_condition(rule["when"], comps, path + ("when",))
        yield from _check_effects({"set": rule["set"], "clear": rule.get("clear", [])}, comps, path)
    program = logic.get("program")
    if program:
        path = ("logic", "program")
        status = comps.get(program["status"])
        if status is None or status[0] != "variable":
            yield Problem(path + ("status",), f"program status {program['status']!r} is not a variable")
        else:
            missing = {"idle", "running", "finished"} - set(status[1].get("values", ()))
            if missing:
                yield Problem(path + ("status",), f"status variable needs values {', '.join(sorted(missing))}")
        if int(data.get("schema_version", 1)) >= 2:
            yield from _check_program_time(data, comps)
            return
        duration = program["duration"]
        if len(duration.keys() & {"part", "variable", "value"}) != 1:
            yield Problem(path + ("duration",), "duration needs exactly one of part, variable, value")
        if "part" in duration:
            comp = comps.get(duration["part"])
            nodes = (comp[1].get("states") or {}).get("nodes") or [] if comp is not None and comp[0] == "part" else []
            if not nodes or any("value" not in n for n in nodes):
                yield Problem(path + ("duration", "part"), f"{duration['part']!r} is not a part whose states have values")
        if "variable" in duration:
            comp = comps.get(duration["variable"])
            if comp is None or comp[0] != "variable" or comp[1]["type"] not in ("digits", "duration"):
                yield Problem(path + ("duration", "variable"),
                              f"{duration['variable']!r} is not a digits or duration variable")
        yield from _check_effects(program.get("on_finish", {}), comps, path + ("on_finish",))
    if int(data.get("schema_version", 1)) >= 2 and not program:
        yield from _check_timers(data, comps)


def _check_program_time(data: Mapping[str, Any], comps: Mapping[str, Any]) -> Iterator[Problem]:
    """schema_version 2 programs: computed durations, stages, delayed start, keep-warm, the stage and
    time-left variables; then the timers."""
    program = data["logic"]["program"]
    path = ("logic", "program")
    status = comps.get(program["status"])
    values = set(status[1].get("values", ())) if status and status[0] == "variable" else set()
    has_duration, stages = "duration" in program, program.get("stages", ())
    if has_duration == bool(stages):
        yield Problem(path, "a program needs either `duration` or `stages` (not both)")
    if has_duration:
        yield from _check_expr(program["duration"], path + ("duration",), comps)
    yield from _check_effects(program.get("on_finish", {}), comps, path + ("on_finish",))
    seen: set[str] = set()
    for i, stage in enumerate(stages):
        where = path + ("stages", i)
        if stage["id"] in seen:
            yield Problem(where + ("id",), f"two stages are called {stage['id']!r}")
        seen.add(stage["id"])
        yield from _check_expr(stage["duration"], where + ("duration",), comps)
        if i < len(stages) - 1 and _expr_infinite(stage["duration"]):
            yield Problem(where + ("duration",), f"stage {stage['id']!r} never ends, so the stages after it never run; "
                                                 f"make it the last stage or give it a duration")
    infinite = _expr_infinite(program["duration"]) if has_duration else bool(stages) and _expr_infinite(stages[-1]["duration"])
    if infinite and program.get("on_finish"):
        yield Problem(path + ("on_finish",), "an infinite program never finishes, so on_finish never applies; "
                                             "drop on_finish (stopping it is an edge's effect)")
    if "stage" in program:
        var = comps.get(program["stage"])
        if not stages:
            yield Problem(path + ("stage",), "`stage` names the variable that shows the current stage; add `stages`")
        elif var is None or var[0] != "variable" or var[1]["type"] != "enum":
            yield Problem(path + ("stage",), f"stage variable {program['stage']!r} is not an enum variable")
        else:
            missing = [s["id"] for s in stages if s["id"] not in var[1].get("values", ())]
            if missing:
                yield Problem(path + ("stage",), f"stage variable {program['stage']!r} has no value "
                                                 f"{', '.join(map(repr, missing))} (add the stage ids to its values)")
    if "remaining" in program:
        yield from _check_remaining(program, path, comps)
    delay = program.get("delay")
    if delay:
        yield from _check_expr(delay["duration"], path + ("delay", "duration"), comps, zero_ok=True)
        if _expr_infinite(delay["duration"]):
            yield Problem(path + ("delay", "duration"), "a delay must end; an infinite delay never starts the program")
        if delay.get("status", "delayed") not in values:
            yield Problem(path + ("delay",), f"status variable {program['status']!r} needs the value "
                                             f"{delay.get('status', 'delayed')!r} for the delayed start")
    warm = program.get("keep_warm")
    if warm:
        where = path + ("keep_warm",)
        if infinite:
            yield Problem(where, "keep_warm follows the program's end, but this program never finishes")
        if program["status"] in program.get("on_finish", {}).get("set", {}):
            yield Problem(path + ("on_finish", "set", program["status"]),
                          "with keep_warm the program's end sets the status to the keep-warm one; "
                          "drop the status from on_finish")
        yield from _check_expr(warm["for"], where + ("for",), comps)
        if warm.get("status", "keep_warm") not in values:
            yield Problem(where, f"status variable {program['status']!r} needs the value "
                                 f"{warm.get('status', 'keep_warm')!r} for keep-warm")
        yield from _check_effects(warm.get("on_end", {}), comps, where + ("on_end",))
        if warm.get("on_end") and _expr_infinite(warm["for"]):
            yield Problem(where + ("on_end",), "keep-warm for ever never ends, so on_end never applies")
    yield from _check_timers(data, comps)


def _check_remaining(program: Mapping[str, Any], path: tuple, comps: Mapping[str, Any]) -> Iterator[Problem]:
    var = comps.get(program["remaining"])
    if var is None or var[0] != "variable" or var[1]["type"] != "duration":
        yield Problem(path + ("remaining",), f"remaining {program['remaining']!r} is not a duration variable")
        return
    read: set[str] = set()
    exprs = [program.get("duration")] + [s["duration"] for s in program.get("stages", ())]
    exprs += [program.get("delay", {}).get("duration"), program.get("keep_warm", {}).get("for")]
    for raw in exprs:
        read |= _expr_reads(raw)
    if program["remaining"] in read:
        yield Problem(path + ("remaining",), f"the simulator writes the time left into {program['remaining']!r}, "
                                             f"but a duration reads it; show the time left in a variable of its own")


def _check_timers(data: Mapping[str, Any], comps: Mapping[str, Any]) -> Iterator[Problem]:
    """Timers: unique ids, a positive `after`, valid conditions and effects, known restart parts."""
    part_ids = {p["id"] for p in data["parts"]}
    seen: set[str] = set()
    for i, timer in enumerate(data.get("logic", {}).get("timers", ())):
        path = ("logic", "timers", i)
        if timer["id"] in seen:
            yield Problem(path + ("id",), f"two timers are called {timer['id']!r}")
        seen.add(timer["id"])
        if "after" not in timer:
            yield Problem(path, f"timer {timer['id']!r} needs `after`: how long until it fires, e.g. after: 5s")
        else:
            yield from _check_expr(timer["after"], path + ("after",), comps)
            if _expr_infinite(timer["after"]):
                yield Problem(path + ("after",), f"timer {timer['id']!r} would never fire; give it a duration")
        yield from _check_condition(timer.get("when", {}), comps, path + ("when",))
        yield from _check_effects(timer["effects"], comps, path + ("effects",))
        restart = timer.get("restart")
        if isinstance(restart, Mapping):
            for j, pid in enumerate(restart["parts"]):
                if pid not in part_ids:
                    yield Problem(path + ("restart", "parts", j), f"timer restart names unknown part {pid!r}")


EXPR_KEYS = ("value", "part", "variable", "sum", "table", "per", "infinite")


def _expr_infinite(raw: Any) -> bool:
    if not isinstance(raw, Mapping):
        return False
    if raw.get("infinite"):
        return True
    if "sum" in raw:
        return any(_expr_infinite(t) for t in raw["sum"])
    if "table" in raw:
        spec = raw["table"]
        depth = 1 if isinstance(spec["by"], str) else len(spec["by"])
        return _expr_infinite(spec.get("default")) or any(_expr_infinite(leaf) for _, leaf in
                                                           table_leaves(spec["values"], depth))
    return False


def _expr_reads(raw: Any) -> set[str]:
    """Components a (well-formed) duration expression reads."""
    if not isinstance(raw, Mapping):
        return set()
    out = {raw[k] for k in ("part", "variable") if k in raw}
    for term in raw.get("sum", ()):
        out |= _expr_reads(term)
    if "per" in raw:
        out.add(raw["per"]["variable"])
    if "table" in raw:
        spec = raw["table"]
        by = [spec["by"]] if isinstance(spec["by"], str) else list(spec["by"])
        out |= set(by) | _expr_reads(spec.get("default"))
        for _, leaf in table_leaves(spec["values"], len(by)):
            out |= _expr_reads(leaf)
    return out


def _check_expr(raw: Any, path: tuple, comps: Mapping[str, Any], *, zero_ok: bool = False) -> Iterator[Problem]:
    """One duration expression: exactly one kind, known components of the right type, durations with
    units, positive constants (`zero_ok`: a delay may be 0), tables that cover every value of their keys."""
    if isinstance(raw, (str, int, float)) and not isinstance(raw, bool):
        yield from _check_constant(raw, path, zero_ok)
        return
    if not isinstance(raw, Mapping):
        yield Problem(path, f"{raw!r} is not a duration; write one with its unit (3h, 1h30min, 90s)")
        return
    kinds = [k for k in EXPR_KEYS if k in raw]
    if len(kinds) != 1:
        yield Problem(path, f"a duration needs exactly one of {', '.join(EXPR_KEYS)}"
                            + (f", not {' and '.join(kinds)}" if kinds else ""))
        return
    kind = kinds[0]
    if "format" in raw and kind != "variable":
        yield Problem(path + ("format",), "format reads a digits variable; it goes with `variable`")
    if kind == "value":
        yield from _check_constant(raw["value"], path + ("value",), zero_ok)
    elif kind == "part":
        comp = comps.get(raw["part"])
        nodes = (comp[1].get("states") or {}).get("nodes") or [] if comp is not None and comp[0] == "part" else []
        if not nodes or any("value" not in n for n in nodes):
            yield Problem(path + ("part",), f"{raw['part']!r} is not a part whose states have values")
    elif kind == "variable":
        comp = comps.get(raw["variable"])
        if comp is None:
            yield Problem(path + ("variable",), f"unknown variable {raw['variable']!r} in a duration")
        elif comp[0] != "variable" or comp[1]["type"] not in ("digits", "duration"):
            yield Problem(path + ("variable",), f"{raw['variable']!r} is not a digits or duration variable "
                                                f"(a number is read with `per`)")
    elif kind == "sum":
        for i, term in enumerate(raw["sum"]):
            yield from _check_expr(term, path + ("sum", i), comps, zero_ok=True)
    elif kind == "table":
        yield from _check_table(raw["table"], path + ("table",), comps)
    elif kind == "per":
        yield from _check_per(raw["per"], path + ("per",), comps)


def _check_constant(text: Any, path: tuple, zero_ok: bool) -> Iterator[Problem]:
    if isinstance(text, (int, float)):
        yield Problem(path, f"{text} has no unit; write a duration such as {text}s, {text}min or {text}h")
        return
    if str(text).strip().startswith("-"):
        yield Problem(path, f"{text} is negative; times must be positive")
        return
    try:
        seconds = parse_duration(str(text))
    except PlanSyntaxError as err:
        yield Problem(path, err.message)
        return
    if seconds <= 0 and not zero_ok:
        yield Problem(path, f"a duration of {text} never lasts; times must be positive")


def _check_table(spec: Mapping[str, Any], path: tuple, comps: Mapping[str, Any]) -> Iterator[Problem]:
    by = [spec["by"]] if isinstance(spec["by"], str) else list(spec["by"])
    keys: list[list[str]] = []
    for j, comp in enumerate(by):
        where = path + (("by",) if isinstance(spec["by"], str) else ("by", j))
        item = comps.get(comp)
        allowed = _allowed_values(*item) if item is not None and item[0] != "object" else None
        if allowed is None:
            yield Problem(where, f"a table is keyed by an enum variable or a part with states; {comp!r} is not one")
            return
        keys.append([str(v) for v in (item[1].get("values", ()) if item[0] == "variable"
                                      else [n["id"] for n in item[1]["states"]["nodes"]])])
    yield from _check_table_values(spec["values"], path + ("values",), by, keys, comps, "default" in spec)
    if "default" in spec:
        yield from _check_expr(spec["default"], path + ("default",), comps)


def _check_table_values(values: Any, path: tuple, by: list[str], keys: list[list[str]], comps: Mapping[str, Any],
                        has_default: bool) -> Iterator[Problem]:
    if not isinstance(values, Mapping):
        yield Problem(path, f"a table by {by[0]!r} maps each of its values to a duration")
        return
    for key in values:
        if str(key) not in keys[0]:
            yield Problem(path + (key,), f"{by[0]!r} has no value {key!r} (values: {', '.join(keys[0])})")
    missing = [v for v in keys[0] if v not in {str(k) for k in values}]
    if missing and not has_default:
        yield Problem(path, f"the table by {by[0]!r} has no duration for {', '.join(map(repr, missing))}; "
                            f"add them or a `default`")
    for key, leaf in values.items():
        if str(key) not in keys[0]:
            continue
        if len(by) > 1:
            yield from _check_table_values(leaf, path + (key,), by[1:], keys[1:], comps, has_default)
        else:
            yield from _check_expr(leaf, path + (key,), comps)


def _check_per(spec: Mapping[str, Any], path: tuple, comps: Mapping[str, Any]) -> Iterator[Problem]:
    comp = comps.get(spec["variable"])
    if comp is None:
        yield Problem(path + ("variable",), f"unknown variable {spec['variable']!r} in a duration")
        return
    if comp[0] != "variable" or comp[1]["type"] != "number":
        yield Problem(path + ("variable",), f"per reads a number variable (a weight, a quantity); "
                                            f"{spec['variable']!r} is not one")
        return
    yield from _check_constant(spec["takes"], path + ("takes",), False)
    numeric = _numeric_of(comp[1])
    if numeric is None:
        return
    try:
        each = numeric.parse(spec["each"], amount=True)
    except NumericValueError as err:
        yield Problem(path + ("each",), f"each: {err}")
        return
    if each <= 0:
        yield Problem(path + ("each",), f"each must be a positive amount of {spec['variable']!r}")


def _check_objects(data: Mapping[str, Any], comps: Mapping[str, Any]) -> Iterator[Problem]:
    loc_ids = {loc["id"] for loc in data.get("locations", ())}
    for i, loc in enumerate(data.get("locations", ())):
        yield from _check_condition(loc.get("access", {}), comps, ("locations", i, "access"))
    for i, obj in enumerate(data.get("objects", ())):
        path = ("objects", i)
        for j, loc in enumerate(obj["locations"]):
            if loc not in loc_ids:
                yield Problem(path + ("locations", j), f"object {obj['id']!r} names unknown location {loc!r}")
        if obj["initial"] not in obj["locations"]:
            yield Problem(path + ("initial",), f"initial location {obj['initial']!r} is not in the object's locations")


def supported_hag_version() -> int:
    """The HAG schema_version this release reads."""
    return SUPPORTED_VERSIONS["hag"]
