"""A collected manual's draft with the part layer proposed (`mage annotate FOLDER`).

The draft `mage collect` wrote gets `draft: {stage: annotated, by: mage-annotate}`, the parts that
mage_cli.annotate.parts reads from the manual (each with `status: proposed`, the page, span and quote of its
legend line, and the pages that name it) and a first state-graph type from its kind, which the state layer
replaces. What is still to write is listed in `draft.lacks`.
"""

from __future__ import annotations

import copy
from typing import Any

from mage_cli.annotate.parts import ProposedPart, propose_parts
from mage_cli.annotate.source import CollectedManual

BY = "mage-annotate"
# The state graph a part of each kind most often has; a first guess, marked proposed like the rest.
_STATES_BY_KIND = {"button": "momentary", "key": "momentary", "door": "binary", "lid": "binary", "switch": "binary",
                   "drawer": "binary", "knob": "discrete", "dial": "discrete", "slider": "discrete",
                   "lever": "binary", "handle": "momentary", "tray": "binary", "other": "binary"}


def part_record(part: ProposedPart) -> dict[str, Any]:
    """The HAG part entry of one proposal."""
    record: dict[str, Any] = {"id": part.id, "name": part.name, "kind": part.kind}
    if part.aliases:
        record["aliases"] = list(part.aliases)
    record["pages"] = list(part.pages)
    if part.kind_evidence is not None:
        record["description"] = f"{part.name} is a {part.kind_evidence.text} (page {part.kind_evidence.page})"
    record["states"] = {"type": _STATES_BY_KIND.get(part.kind, "binary")}
    record["provenance"] = {"page": part.evidence.page, "status": "proposed", "by": BY,
                            "span": list(part.evidence.span), "quote": part.evidence.text}
    return record


def annotate_collected(manual: CollectedManual) -> tuple[dict[str, Any], list[ProposedPart]]:
    """(the annotated draft, the proposals it holds). Display parts are left to the state layer, which
    knows what they show (a HAG display part must say so)."""
    parts = [p for p in propose_parts(manual.texts, manual.types, manual.numbers) if p.kind != "display"]
    draft = copy.deepcopy(manual.draft)
    lacks = [x for x in draft.get("draft", {}).get("lacks", []) if x != "parts"]
    for layer in ("states", "logic", "boxes"):
        if layer not in lacks:
            lacks.append(layer)
    draft["draft"] = {"stage": "annotated", "by": BY, "lacks": lacks + ([] if parts else ["parts"])}
    draft["parts"] = [part_record(p) for p in parts]
    return draft, parts
