"""The logic layer from a manual's sentences: guards on a part's moves, what a momentary button does,
interlocks ("While the child lock is on, every control except ... does not respond", "will not start with
the door open"), automatic behaviour ("If the door is open and cooking is in progress, cooking pauses"), and
their assembly into the draft with the program and objects (mage_cli.annotate.program, .objects), in the
vocabulary of mage_cli.annotate.vocabulary. Each proposal keeps the sentence it was read from (page, span,
quote).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Sequence

from mage_cli.annotate.objects import Objects, read_objects
from mage_cli.annotate.program import read_program
from mage_cli.annotate.sections import Section
from mage_cli.annotate.states import VERB_FORMS
from mage_cli.annotate.vocabulary import (STATUS, STATUS_VALUES, Sentence, Vocabulary, lowered, cuts, effects_record,
                                          find_vocabulary, page_sentences, parse_condition, parse_effect,
                                          parse_effects, plain_number, section_sentences)
from mage_cli.collect.draft import slug

_NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
                 "nine": 9, "ten": 10}


@dataclass
class Proposal:
    """One logic proposal (an edge of a part, a requires, an interlock or a rule) and its sentence."""

    what: str
    data: dict[str, Any]
    sentence: Sentence
    part: str | None = None


def _duration(match: re.Match[str]) -> str | None:
    raw = match.groupdict().get("dur")
    if not raw:
        return None
    seconds = int(raw) if raw.isdigit() else _NUMBER_WORDS.get(raw.lower())
    return f"{seconds}s" if seconds else None


def _press_forms(name: str) -> list[re.Pattern[str]]:
    """The sentence shapes that say what pressing (or holding) the part called `name` does."""
    n = re.escape(name)
    phrase = rf"(?P<verb>press and hold|press|hold down|hold|touch) (?:the )?{n}(?: for (?P<dur>\w+) seconds?)?"
    passive = rf"(?:the )?{n} is (?P<verb>pressed|held|touched)(?: down)?(?: for (?P<dur>\w+) seconds?)?"
    return [re.compile(p) for p in (
        rf"^(?:(?:while|when|if) (?P<w>.+?), )?{phrase}(?:: | and | to )(?P<e>.+)$",
        rf"^{phrase} while (?P<w>.+?)[;:] (?P<e>.+)$",
        rf"^when you {phrase}, (?P<e>.+)$",
        rf"^if you {phrase}(?: while (?P<w>.+?))?, (?P<e>.+)$",
        rf"^while (?P<w>.+?), (?P<e>.+?) as soon as {passive}$",
        rf"^(?P<e>.+?) when {passive}(?: while (?P<w>.+))?$",
        rf"^(?:(?:while|when) (?P<w>.+?), )?(?:each time|every time|whenever) {passive}, (?P<e>.+)$",
    )]


def press_edges(pid: str, vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """The momentary edges a part's sentences describe: action, hold time, when, effects."""
    out: list[Proposal] = []
    names = [name for name, owner in vocab.names if owner == pid]
    for sentence in found:
        low = lowered(sentence.text)
        for name in names:
            edge = _press_edge(low, name, vocab)
            if edge is not None:
                out.append(Proposal("edge", edge, sentence, pid))
                break
    return out


def _press_edge(low: str, name: str, vocab: Vocabulary) -> dict[str, Any] | None:
    for form in _press_forms(name):
        match = form.match(low)
        if not match:
            continue
        effects = parse_effects(match.group("e"), vocab)
        when = parse_condition(match.group("w"), vocab) if match.groupdict().get("w") else {}
        if effects is None or when is None:
            continue
        verb = match.group("verb")
        edge: dict[str, Any] = {"action": "hold" if "hold" in verb or verb == "held" else "press"}
        duration = _duration(match)
        if edge["action"] == "hold":
            edge["duration"] = duration or "3s"
        if when:
            edge["when"] = when
        if effects:
            edge["effects"] = effects_record(effects)
        return edge
    return None


_PART_GUARD = re.compile(r"^(?:it only responds while|it only works while|(?:the )?.+? can only be (?:used|operated|"
                         r"pressed|turned|opened) (?:when|while|if)|it can only be used (?:when|while|if)) (?P<c>.+)$")


_EDGE_GUARD = re.compile(r"^(?:this only works when|this is only possible if|this only works if|make sure that) "
                         r"(?P<c>.+?)(?: first)?$")


_MESSAGE = re.compile(r"^(?:otherwise the appliance does not respond \((?P<m1>.+)\)|if not: (?P<m2>.+)|"
                      r"if nothing happens: (?P<m3>.+))$")


_SELECTING = re.compile(r"^selecting (?P<l>.+?) sets (?P<e>the .+)$")


def _setting_value(var: dict[str, Any], text: str) -> Any:
    """A variable's value as a manual writes it ('160 °c' for a number, a label for an enum); None if not."""
    if var["type"] == "number":
        match = re.match(r"^(-?\d+(?:\.\d+)?)\s*(?:°c|°f|%|[a-z]*)$", text)
        return plain_number(float(match.group(1))) if match else None
    if var["type"] == "enum":
        return text if text in [str(v) for v in var.get("values", [])] else None
    return None


def selection_effects(pid: str, vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """'Selecting cake sets the set temperature to 160 °C': what moving a part to a setting does besides;
    `data`: {to: node, set: {variable: value}}."""
    out = []
    for sentence in found:
        match = _SELECTING.match(lowered(sentence.text))
        node = vocab.node(pid, match.group("l")) if match else None
        if node is None:
            continue
        sets = {}
        for piece in re.split(r",\s*(?:and\s+)?|\s+and\s+", match.group("e")):  # type: ignore[union-attr]
            told = re.match(r"^the (?P<v>.+?) to (?P<x>.+)$", piece)
            var = vocab.variables.get(slug(told.group("v"))) if told else None
            value = _setting_value(var, told.group("x")) if var is not None and told else None
            if value is None:
                break
            sets[var["id"]] = value  # type: ignore[index]
        else:
            out.append(Proposal("selects", {"to": node, "set": sets}, sentence, pid))
    return out


def guards(pid: str, vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """The conditions a part's moves need: for all its moves ('It only responds while ...') or for the
    move the sentence before told ('This only works when ...'); `data`: {requires, message?, after?}."""
    out: list[Proposal] = []
    for k, sentence in enumerate(found):
        low = lowered(sentence.text)
        match = _PART_GUARD.match(low)
        scope = "all"
        if not match:
            match = _EDGE_GUARD.match(low)
            scope = "previous"
        if not match:
            continue
        cond = parse_condition(match.group("c"), vocab)
        if not cond:
            continue
        data: dict[str, Any] = {"requires": cond, "scope": scope}
        if k > 0:
            data["after"], data["after_at"] = lowered(found[k - 1].text), found[k - 1].start
        if k + 1 < len(found):
            message = _MESSAGE.match(lowered(found[k + 1].text))
            if message:
                data["message"] = next(g for g in message.groups() if g)
        out.append(Proposal("requires", data, sentence, pid))
    return out


_LOCKS = tuple(re.compile(p) for p in (
    r"^while (?P<c>.+?), (?P<b>.+?) (?:is locked|are locked|does not respond|do not respond|cannot be operated)"
    r"(?:[:;].*)?$",
    r"^(?P<b>.+?) (?:does|do) not respond while (?P<c>.+)$",
))


# 'The appliance will not start with the door open': what cannot start is each part that starts it.
_WONT_START = re.compile(r"^(?:the )?[a-z ]+? (?:will not|does not|cannot|won't|can not) (?:start|operate|run) "
                         r"(?:with|while|when|if|unless) (?P<c>.+)$")


def _starters(vocab: Vocabulary) -> list[str]:
    return [pid for pid, part in vocab.parts.items() if re.search(r"\bstart", lowered(part["name"]))]


def _blocked(text: str, vocab: Vocabulary) -> dict[str, list[str]] | None:
    """'every control except the door and the stop button' / 'the controls (except ...)' / part names."""
    low = lowered(text)
    match = re.match(r"^(?:every control|all controls|the controls)(?: \(?except (?P<x>[^)]+)\)?)?$", low)
    if match:
        spared = _part_list(match.group("x") or "", vocab)
        return {"all_except": spared} if spared is not None else None
    listed = _part_list(low, vocab)
    return {"parts": listed} if listed else None


def _part_list(text: str, vocab: Vocabulary) -> list[str] | None:
    if not text.strip():
        return []
    out = []
    for piece in re.split(r",\s*(?:and\s+)?|\s+and\s+", text):
        found = vocab.part_at(lowered(piece))
        if found is None or found[1]:
            return None
        out.append(found[0])
    return out


def interlocks(vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """'While C, X is locked' and the like, as interlock proposals {when, blocks}."""
    out = []
    for sentence in found:
        low = lowered(sentence.text)
        for form in _LOCKS:
            match = form.match(low)
            if not match:
                continue
            cond = parse_condition(match.group("c"), vocab)
            blocks = _blocked(match.group("b"), vocab)
            if cond and blocks:
                out.append(Proposal("interlock", {"when": cond, "blocks": blocks}, sentence))
                break
        else:
            wont = _WONT_START.match(low)
            unless = wont is not None and " unless " in low[:wont.start("c")]
            cond = parse_condition(wont.group("c"), vocab) if wont and not unless else None
            if cond and _starters(vocab):
                out.append(Proposal("interlock", {"when": cond, "blocks": {"parts": _starters(vocab)}}, sentence))
    return out


def _rule_split(low: str, vocab: Vocabulary) -> tuple[dict[str, Any], dict[str, Any]] | None:
    """(condition, effects) of 'when C, E' / 'E when C', trying each place the comma or 'when' could cut
    (a condition may list settings with commas); a cut where every effect is understood wins."""
    best = None
    lead = re.match(r"^(?:when|if|as soon as) ", low)
    cuts: list[tuple[str, str]] = []
    if lead:
        body = low[lead.end():]
        cuts = [(body[:m.start()], body[m.end():]) for m in re.finditer(r", ", body)]
    else:
        cuts = [(low[m.end():], low[:m.start()]) for m in re.finditer(r" (?:automatically )?(?:when|if|as soon as) ", low)]
    for cond_text, effect_text in cuts:
        cond = parse_condition(cond_text, vocab)
        if not cond:
            continue
        effects = {k: v for k, v in (parse_effects(effect_text, vocab) or {}).items()
                   if not k.startswith("@") or k.startswith("@clear")}
        if not effects:
            continue
        if _fully(effect_text, vocab):
            return cond, effects
        best = best or (cond, effects)
    return best


def _fully(text: str, vocab: Vocabulary) -> bool:
    """Whether every clause of an effect text is understood."""
    return any(all(parse_effect(piece, vocab) for piece in pieces)
               for pieces in cuts(lowered(text), r",\s+and\s+|,\s+|\s+and\s+"))


def rules(vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """Automatic behaviour: 'If the door is open and cooking is in progress, cooking pauses'."""
    out = []
    for sentence in found:
        low = lowered(sentence.text)
        if re.search(r"\b(?:you|press|turn|hold)\b", low):
            continue  # an action of the user's, not something the appliance does by itself
        found = _rule_split(low, vocab)
        if found is not None:
            when = dict(found[0])
            record = effects_record(found[1])
            sets = record.get("set", {})
            moved = [comp for comp in sets if comp in vocab.parts and comp not in when]
            if len(moved) == 1 and when != {STATUS: "finished"}:
                # 'when the timer is at 0, the lever returns to raised': it fires while the lever is elsewhere
                # (firing again where its effect already holds would undo what the program's end did)
                when[moved[0]] = {"not": sets[moved[0]]}
            data = {"when": when, "set": sets, **({"clear": record["clear"]} if record.get("clear") else {})}
            out.append(Proposal("rule", data, sentence))
    return out


LOGIC_PAGE_TYPES = frozenset({"operating_instructions", "control_panel", "programs_settings", "safety",
                              "product_overview"})


_HOLD_ANYWHERE = r"(?:press and hold|hold down|hold) (?:the )?{name} for (?P<dur>\w+) seconds?"


@dataclass
class Logic:
    """The logic layer of a draft: edges and guards per part id, variables, interlocks and rules, each with
    the sentence it came from."""

    edges: dict[str, list[Proposal]] = field(default_factory=dict)
    guards: dict[str, list[Proposal]] = field(default_factory=dict)
    selections: dict[str, list[Proposal]] = field(default_factory=dict)
    interlocks: list[Proposal] = field(default_factory=list)
    rules: list[Proposal] = field(default_factory=list)
    vocabulary: Vocabulary | None = None
    objects: Objects = field(default_factory=Objects)
    program: tuple[dict[str, Any], Sentence] | None = None


def _unique(proposals: Sequence[Proposal]) -> list[Proposal]:
    seen, out = set(), []
    for proposal in proposals:
        key = repr(sorted(proposal.data.items(), key=str)) + str(proposal.part)
        if key not in seen:
            seen.add(key)
            out.append(proposal)
    return out


def read_logic(parts: Sequence[dict[str, Any]], sections: dict[str, list[Section]], texts: Sequence[str],
               types: Sequence[str], numbers: Sequence[int]) -> Logic:
    """Everything the logic layer reads, before it is put into the draft."""
    logic_pages = [(t, n) for t, kind, n in zip(texts, types, numbers) if kind in LOGIC_PAGE_TYPES]
    vocab = find_vocabulary(parts, [t for t, _ in logic_pages])
    out = Logic(vocabulary=vocab)
    everything = [s for text, number in logic_pages for s in page_sentences(number, text)]
    out.objects = read_objects(everything, vocab)
    vocab.objects = out.objects.objects
    vocab.places = {lowered(loc["name"]): lid for lid, loc in out.objects.locations.items()}
    for part in parts:
        found = section_sentences(sections.get(part["id"], []))
        if (part.get("states") or {}).get("type") == "momentary":
            out.edges[part["id"]] = _unique(press_edges(part["id"], vocab, found))
        out.guards[part["id"]] = guards(part["id"], vocab, found)
        out.selections[part["id"]] = selection_effects(part["id"], vocab, found)
    out.program = read_program(vocab, everything, sections, parts)
    out.interlocks = _unique(interlocks(vocab, everything))
    out.rules = _unique(rules(vocab, everything))
    return out


def _provenance(sentence: Sentence, by: str) -> dict[str, Any]:
    return {"page": sentence.page, "status": "proposed", "by": by, "span": [sentence.start, sentence.end],
            "quote": sentence.text}


def _fallback_edge(part: dict[str, Any], texts: Sequence[str]) -> dict[str, Any]:
    """A momentary part whose effects were not understood is still pressed (or held, where the manual says
    how long)."""
    for name in (part["name"], *part.get("aliases", [])):
        pattern = re.compile(_HOLD_ANYWHERE.format(name=re.escape(lowered(name))))
        for text in texts:
            match = pattern.search(" ".join(text.lower().split()))
            if match:
                return {"action": "hold", "duration": _duration(match) or "3s"}
    return {"action": "press"}


def _verbs_in(text: str) -> set[str]:
    """The edge actions a sentence's verbs name ('The door can be closed (open to closed)': close)."""
    words = set(re.findall(r"[a-z]+", text))
    forms = {**VERB_FORMS, "turning": "rotate", "turn": "rotate", "turned": "rotate", "holding": "hold",
             "held": "hold"}
    return {forms.get(w, w) for w in words}


def apply_logic(parts: list[dict[str, Any]], logic: Logic, texts: Sequence[str], by: str) -> dict[str, Any]:
    """Put the logic into the draft's parts (momentary edges, requires) and return the top-level layers:
    {variables, logic} (empty ones left out)."""
    for part in parts:
        states = part.setdefault("states", {"type": "momentary"})
        if states.get("type") == "momentary":
            read = logic.edges.get(part["id"], [])
            states["edges"] = [dict(p.data, provenance=_provenance(p.sentence, by)) for p in read] or \
                [_fallback_edge(part, texts)]
        for chosen in logic.selections.get(part["id"], []):
            for edge in states.get("edges", []):
                if str(edge.get("to")) == chosen.data["to"]:
                    effects = edge.setdefault("effects", {})
                    effects["set"] = {**effects.get("set", {}), **chosen.data["set"]}
        for guard in logic.guards.get(part["id"], []):
            edges = states.get("edges", [])
            chosen = edges
            if guard.data["scope"] == "previous" and "after" in guard.data:
                told = [e for e in edges if (e.get("provenance") or {}).get("span", [None])[0] == guard.data["after_at"]
                        and (e.get("provenance") or {}).get("page") == guard.sentence.page]
                verbs = _verbs_in(guard.data["after"])
                chosen = told or [e for e in edges if e.get("action") in verbs] or edges
            for edge in chosen:
                edge["requires"] = {**edge.get("requires", {}), **guard.data["requires"]}
                if guard.data.get("message"):
                    edge.setdefault("message", guard.data["message"])
    vocab = logic.vocabulary
    out: dict[str, Any] = {}
    layers: dict[str, Any] = {}
    if logic.interlocks:
        layers["interlocks"] = [_interlock(k, p, by) for k, p in enumerate(_merge_locks(logic.interlocks))]
    if logic.rules:
        # The simulator runs rules in their order: what a state entails ('the waffle changes to baked when
        # baking has finished') before what moves the status on, whose condition may read that entailment
        # ('baking starts when the waffle is raw and ...'); a manual tells them in any order.
        ordered = sorted(logic.rules, key=lambda p: STATUS in p.data["set"])
        layers["rules"] = [{"id": f"rule_{k + 1}", "when": p.data["when"], "set": p.data["set"],
                            **({"clear": p.data["clear"]} if p.data.get("clear") else {}),
                            "provenance": _provenance(p.sentence, by)} for k, p in enumerate(ordered)]
    if logic.program is not None:
        layers["program"] = logic.program[0]
        finishing = [r for r in layers.get("rules", []) if r["when"] == {STATUS: "finished"}]
        if finishing and "on_finish" not in layers["program"]:
            # 'When toasting has finished, the lever returns to raised' is what the program's end does (as a
            # rule it would race the rule that starts toasting again while the lever is still down)
            layers["program"]["on_finish"] = {"set": dict(finishing[0]["set"]),
                                              **({"clear": finishing[0]["clear"]} if finishing[0].get("clear") else {})}
            layers["rules"] = [r for r in layers["rules"] if r is not finishing[0]]
            if not layers["rules"]:
                del layers["rules"]
    used = _used_components(parts, layers)
    variables = []
    if STATUS in used:
        values = vocab.status_values if vocab is not None else STATUS_VALUES
        variables.append({"id": STATUS, "name": STATUS, "type": "enum", "values": list(values), "initial": "idle"})
    if vocab is not None:
        variables += [v for vid, v in vocab.variables.items() if vid in used]
    if variables:
        out["variables"] = variables
    if logic.objects.objects:
        out["objects"] = list(logic.objects.objects.values())
        out["locations"] = list(logic.objects.locations.values())
    if layers:
        out["logic"] = layers
    return out


def _merge_locks(locks: Sequence[Proposal]) -> list[Proposal]:
    """Interlocks with the same condition that each name some parts, as one (a manual tells each part's)."""
    merged: dict[str, Proposal] = {}
    for lock in locks:
        key = repr(sorted(lock.data["when"].items(), key=str)) + ("parts" if "parts" in lock.data["blocks"] else repr(lock.data["blocks"]))
        if key in merged and "parts" in lock.data["blocks"]:
            have = merged[key].data["blocks"]["parts"]
            have += [p for p in lock.data["blocks"]["parts"] if p not in have]
        elif key not in merged:
            merged[key] = Proposal(lock.what, {"when": lock.data["when"], "blocks": {
                k: list(v) for k, v in lock.data["blocks"].items()}}, lock.sentence)
    return list(merged.values())


def _interlock(k: int, lock: Proposal, by: str) -> dict[str, Any]:
    return {"id": f"lock_{k + 1}", "when": lock.data["when"], "blocks": lock.data["blocks"],
            "provenance": _provenance(lock.sentence, by)}


def _used_components(parts: Sequence[dict[str, Any]], layers: dict[str, Any]) -> set[str]:
    """Every component a condition or effect of the draft names."""
    used: set[str] = set()
    for part in parts:
        for edge in (part.get("states") or {}).get("edges", []) or []:
            used |= set(edge.get("when") or {}) | set(edge.get("requires") or {})
            for kind in ("set", "inc", "dec", "append", "clear"):
                used |= set(((edge.get("effects") or {}).get(kind) or {}))
    for lock in layers.get("interlocks", []):
        used |= set(lock["when"])
    for rule in layers.get("rules", []):
        used |= set(rule["when"]) | set(rule["set"]) | set(rule.get("clear", []))
    if "program" in layers:
        finish = layers["program"].get("on_finish") or {}
        used |= {STATUS} | set(finish.get("set") or {}) | set(finish.get("clear") or [])
        used |= {layers["program"]["duration"].get("variable")} - {None}
    return used
