"""A collected manual's draft with the part and state layers proposed (`mage annotate FOLDER`).

The draft `mage collect` wrote gets `draft: {stage: annotated, by: mage-annotate}`, the parts that
mage_cli.annotate.parts reads from the manual (each with `status: proposed`, the page, span and quote of its
legend line, and the pages that name it) and each part's state graph as mage_cli.annotate.states reads it
from the part's section of the operating pages (nodes and edges carry the page, span and quote they were
read from); a part the text gives no settings is momentary. What is still to write is in `draft.lacks`.
"""

from __future__ import annotations

import copy
from typing import Any

from mage_cli.annotate.parts import ProposedPart, propose_parts
from mage_cli.annotate.sections import Section, part_sections
from mage_cli.annotate.source import CollectedManual
from mage_cli.annotate.faults import fault_locks, new_locks
from mage_cli.annotate.logic import apply_logic, read_logic
from mage_cli.annotate.states import ProposedStates, Reading, propose_states

BY = "mage-annotate"


def _provenance(reading: Reading) -> dict[str, Any]:
    return {"page": reading.page, "status": "proposed", "by": BY, "span": list(reading.span), "quote": reading.text}


def states_record(proposed: ProposedStates) -> dict[str, Any]:
    """The HAG `states` of a proposal, nodes and edges marked with the reading of the settings."""
    graph = copy.deepcopy(proposed.graph)
    values = next((r for r in proposed.readings if r.what == "values"), None)
    if values is not None:
        for item in graph.get("nodes", []) + graph.get("edges", []):
            item["provenance"] = _provenance(values)
    return graph


def part_names(parts: list[ProposedPart]) -> list[tuple[str, str]]:
    """(lowercase name or alias, part id) for every proposal, to find the sections about each."""
    out = []
    for part in parts:
        for name in (part.name, *part.aliases):
            out.append((" ".join(name.lower().split()), part.id))
    return out


def part_record(part: ProposedPart, sections: list[Section] | None = None) -> dict[str, Any]:
    """The HAG part entry of one proposal."""
    record: dict[str, Any] = {"id": part.id, "name": part.name, "kind": part.kind}
    if part.aliases:
        record["aliases"] = list(part.aliases)
    record["pages"] = list(part.pages)
    if part.kind_evidence is not None:
        record["description"] = f"{part.name} is a {part.kind_evidence.text} (page {part.kind_evidence.page})"
    record["states"] = states_record(propose_states(part.kind, sections or []))
    record["provenance"] = {"page": part.evidence.page, "status": "proposed", "by": BY,
                            "span": list(part.evidence.span), "quote": part.evidence.text}
    return record


def annotate_collected(manual: CollectedManual) -> tuple[dict[str, Any], list[ProposedPart]]:
    """(the annotated draft, the proposals it holds). Display parts are left to the state layer, which
    knows what they show (a HAG display part must say so)."""
    parts = [p for p in propose_parts(manual.texts, manual.types, manual.numbers) if p.kind != "display"]
    sections = part_sections(manual.texts, manual.types, manual.numbers, part_names(parts))
    draft = copy.deepcopy(manual.draft)
    lacks = [x for x in draft.get("draft", {}).get("lacks", []) if x not in ("parts", "states", "logic")]
    for layer in ("boxes",):
        if layer not in lacks:
            lacks.append(layer)
    draft["draft"] = {"stage": "annotated", "by": BY, "lacks": lacks + ([] if parts else ["parts"])}
    draft["parts"] = [part_record(p, sections.get(p.id)) for p in parts]
    logic = read_logic(draft["parts"], sections, manual.texts, manual.types, manual.numbers)
    if logic.vocabulary is not None:
        faults = fault_locks(logic.vocabulary, manual.texts, manual.types, manual.numbers)
        logic.interlocks += new_locks(faults, logic.guards, logic.interlocks)
    draft.update(apply_logic(draft["parts"], logic, manual.texts, BY))
    drop_invalid(draft)
    return draft, parts


def layers_summary(draft: dict[str, Any]) -> str:
    """What the state and logic layers of a draft hold, in words: '14 edge(s) (3 guarded), 2 variable(s),
    3 rule(s), 1 interlock(s), a program, 1 object(s)'."""
    edges = [e for p in draft.get("parts", []) for e in (p.get("states") or {}).get("edges", []) or []]
    logic = draft.get("logic") or {}
    bits = [f"{len(edges)} edge(s) ({sum(1 for e in edges if e.get('requires'))} guarded)"]
    for key, items in (("variable(s)", draft.get("variables")), ("rule(s)", logic.get("rules")),
                       ("interlock(s)", logic.get("interlocks")), ("object(s)", draft.get("objects"))):
        if items:
            bits.append(f"{len(items)} {key}")
    if logic.get("program"):
        bits.append("a program")
    return ", ".join(bits)


MAX_DROPS = 50


def drop_invalid(draft: dict[str, Any]) -> list[str]:
    """Take out the state and logic proposals the validator rejects, one at a time (a rule naming a dropped
    variable goes next), so that the draft always validates; the paths taken out, in order. A misread
    sentence costs its own proposal, not the draft."""
    from mage_cli.hag.validate import check_hag

    dropped: list[str] = []
    for _ in range(MAX_DROPS):
        problems = check_hag(draft)
        if not problems:
            break
        if any(_operable_again(draft, p.path, p.message) for p in problems):
            continue
        path = next((p.path for p in problems if _droppable(draft, p.path)), None)
        if path is None:
            break  # a problem in the part layer itself: the CLI reports it as a bug
        dropped.append(".".join(map(str, path)))
        _drop(draft, path)
    return dropped


def _operable_again(draft: dict[str, Any], path: tuple, message: str) -> bool:
    """A part whose moves were all dropped gets 'set' moves between its settings (nothing the manual said about
    them survived, but its settings did): the draft keeps the part and a reviewer sees unproven moves."""
    if len(path) != 3 or path[0] != "parts" or path[2] != "states" or "no action edges" not in message:
        return False
    states = draft["parts"][path[1]]["states"]
    ids = [n["id"] for n in states.get("nodes", []) or []]
    if states.get("type") == "momentary" or len(ids) < 2:
        return False
    states["edges"] = [{"from": a, "to": b, "action": "set"} for a in ids for b in ids if a != b]
    return True


def _droppable(draft: dict[str, Any], path: tuple) -> bool:
    return bool(path) and (path[0] in ("variables", "logic", "objects", "locations") or
                           (path[0] == "parts" and len(path) >= 5 and path[2] == "states" and path[3] == "edges"))


def _drop(draft: dict[str, Any], path: tuple) -> None:
    """Remove the item a problem path points into: a variable, object or location, a rule or interlock,
    the program, or one edge of a part (a part left without edges is pressed, as before)."""
    head = path[0]
    if head in ("variables", "objects", "locations") and len(path) >= 2 and isinstance(path[1], int):
        del draft[head][path[1]]
        if not draft[head]:
            del draft[head]
    elif head in ("variables", "objects", "locations"):
        del draft[head]
    elif head == "logic":
        logic = draft["logic"]
        if len(path) >= 3 and path[1] in ("rules", "interlocks") and isinstance(path[2], int):
            del logic[path[1]][path[2]]
            if not logic[path[1]]:
                del logic[path[1]]
        elif len(path) >= 2 and path[1] in logic:
            del logic[path[1]]
        else:
            draft.pop("logic")
        if "logic" in draft and not draft["logic"]:
            del draft["logic"]
    else:
        states = draft["parts"][path[1]]["states"]
        del states["edges"][path[4]]
        if not states["edges"] and states.get("type") == "momentary":
            states["edges"] = [{"action": "press"}]
