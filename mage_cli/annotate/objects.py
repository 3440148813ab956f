"""Objects the manual has the user move and the places they go: "Take the plate from the counter", "Place
the plate on the turntable inside the appliance", "The turntable can only be reached when the door is open"."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Sequence

from mage_cli.annotate.vocabulary import Sentence, Vocabulary, lowered, parse_condition
from mage_cli.collect.draft import slug

_TAKE = re.compile(r"^(?:pick up|take|remove) the (?P<obj>.+?) from the (?P<loc>.+)$")


_PLACE = re.compile(r"^(?:place|put|set) the (?P<obj>.+?) (?:in|on|into|onto) the (?P<loc>.+?)(?P<inside> inside the appliance)?$")


# a place's name holds no 'the' (a heading run into the sentence: 'Loading the shelf 2 The shelf 2 can only ...')
_PLACE_NAME = r"(?P<loc>(?:(?!\bthe\b)[^,])+?)"


_REACH = tuple(re.compile(p) for p in (rf"\bthe {_PLACE_NAME} can only be reached (?:when|while|if) (?P<c>.+)$",
                                        rf"\byou can (?:only )?reach the {_PLACE_NAME} only (?:when|while|if) (?P<c>.+)$",
                                        rf"\byou can reach the {_PLACE_NAME} only (?:when|while|if) (?P<c>.+)$"))


@dataclass
class Objects:
    """Things the manual has the user move ('Take the plate from the counter', 'Place the plate on the
    turntable') and the places, with the condition a place can be reached under."""

    objects: dict[str, dict[str, Any]] = field(default_factory=dict)
    locations: dict[str, dict[str, Any]] = field(default_factory=dict)


def read_objects(found: Sequence[Sentence], vocab: Vocabulary) -> Objects:
    """The objects and locations of a manual's loading steps."""
    out = Objects()

    def place(name: str) -> str:
        lid = slug(name)
        out.locations.setdefault(lid, {"id": lid, "name": name})
        return lid

    reach: list[tuple[str, str]] = []
    for sentence in found:
        low = lowered(sentence.text)
        taken = _TAKE.match(low)
        placed = _PLACE.match(low)
        if taken and vocab.part_at(taken.group("obj")) is None:
            oid = slug(taken.group("obj"))
            start = place(taken.group("loc"))
            obj = out.objects.setdefault(oid, {"id": oid, "name": taken.group("obj"), "initial": start,
                                               "locations": [start]})
            if start not in obj["locations"]:
                obj["locations"].append(start)
        elif placed and slug(placed.group("obj")) in out.objects:
            obj = out.objects[slug(placed.group("obj"))]
            lid = place(placed.group("loc"))
            if placed.group("inside"):
                out.locations[lid]["inside"] = True
            if lid not in obj["locations"]:
                obj["locations"].append(lid)
        for form in _REACH:
            match = form.search(low)
            if match:
                reach.append((match.group("loc"), match.group("c")))
                break
    for name, cond in reach:
        parsed = parse_condition(cond, vocab)
        if parsed and slug(name) in out.locations:
            out.locations[slug(name)]["access"] = parsed
    return out
