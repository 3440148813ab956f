"""Instruction rewriters: give each synthesized task varied natural phrasings without changing its meaning.

Three built-in rewriters sit behind one registry (third-party ones come from the entry-point group
`mage.rewriters`): `none` keeps the instruction, `builtin` rephrases it with deterministic rules, and
`openai` asks any OpenAI-compatible chat endpoint. Every rewrite is checked by `preserves_meaning`:
the values that identify the goal (object, duration, state labels, setting labels, location, numbers)
must survive verbatim.
"""

from __future__ import annotations

import inspect
import json
import random
import re
import string
from dataclasses import dataclass
from typing import Any, Callable, Protocol, runtime_checkable

from mage_cli.errors import MageError
from mage_cli.llm import ChatClient, one_line
from mage_cli.registry import Registry


class RewriteError(MageError):
    """A rewriter could not produce an instruction that keeps the task's meaning."""


@runtime_checkable
class Rewriter(Protocol):
    """What every rewriter offers: a name and `rewrite(record, rng) -> instruction`."""

    name: str

    def rewrite(self, record: dict[str, Any], rng: random.Random) -> str:
        """A new instruction for the task `record`."""
        ...


rewriters: Registry[Callable[..., Rewriter]] = Registry("rewriters", "rewriter")


def get_rewriter(name: str, **options: Any) -> Rewriter:
    """The rewriter called `name`, built with `options`; unknown names raise ResolveError ("did you mean")."""
    factory = rewriters.get(name)
    try:
        signature = inspect.signature(factory)
    except (TypeError, ValueError):  # some C-level callables have no signature; let the call decide
        signature = None
    if signature is not None:
        try:
            signature.bind(**options)
        except TypeError:
            accepted = [p for p in signature.parameters if p not in ("self", "args", "kwargs")]
            unknown = sorted(set(options) - set(accepted))
            raise RewriteError(f"rewriter {name!r} does not take option(s) {', '.join(unknown) or '(as given)'}",
                               fix=f"its options are: {', '.join(accepted) or 'none'}") from None
    rewriter = factory(**options)
    if not callable(getattr(rewriter, "rewrite", None)):
        raise RewriteError(f"rewriter {name!r} has no rewrite(record, rng) method",
                           fix="make the registered entry a class or factory returning a Rewriter")
    return rewriter


# ---------------------------------------------------------------------------------------------------------------------
# The meaning check

CHECKED_KEYS = ("object", "duration", "value", "location", "source")
NUMBER_WORDS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
_NUMBER = re.compile(r"\d+(?:\.\d+)?")


def _contains(text: str, value: str) -> bool:
    """Whether `value` occurs in `text` as a whole phrase (case-insensitive, spacing-insensitive)."""
    words = value.split()
    if not words:
        return True
    pattern = r"\s+".join(re.escape(w) for w in words)
    return re.search(rf"(?<!\w){pattern}(?!\w)", text, re.IGNORECASE) is not None


def setting_pairs(settings: str) -> list[tuple[str, str]]:
    """`"the power knob at 30% and the timer at 2min"` -> `[("power knob", "30%"), ("timer", "2min")]`."""
    pairs = []
    for chunk in re.split(r"\s*,\s*(?:and\s+)?(?=the\s)|\s+and\s+(?=the\s)", settings.strip()):
        chunk = re.sub(r"^the\s+", "", chunk.strip(), flags=re.IGNORECASE)
        part, sep, label = chunk.partition(" at ")
        if sep and part and label:
            pairs.append((part.strip(), label.strip()))
    return pairs


def required_values(record: dict[str, Any]) -> list[str]:
    """The goal-identifying values a rewrite of `record` must keep.

    These are the attributes object, duration, value, location and source (where an object goes back
    to) plus each setting's label. A value the original instruction does not mention is not required
    (templates may leave the location or the target label implicit), so the original always passes.
    """
    attrs = record.get("attributes") or {}
    candidates = [str(attrs[k]) for k in CHECKED_KEYS if attrs.get(k) not in (None, "")]
    candidates += [label for _, label in setting_pairs(str(attrs.get("settings") or ""))]
    original = record.get("instruction")
    out: list[str] = []
    for value in candidates:
        if value not in out and (not isinstance(original, str) or _contains(original, value)):
            out.append(value)
    return out


def _required_numbers(record: dict[str, Any]) -> list[str]:
    original = record.get("instruction")
    return list(dict.fromkeys(_NUMBER.findall(original))) if isinstance(original, str) else []


def missing_values(record: dict[str, Any], text: str) -> list[str]:
    """The required values (see `required_values`) and numbers of the original that `text` lacks."""
    missing = [v for v in required_values(record) if not _contains(text, v)]
    steps = (record.get("attributes") or {}).get("steps")
    found = set(_NUMBER.findall(text))
    for number in _required_numbers(record):
        if number in found:
            continue
        if isinstance(steps, int) and number == str(steps) and 0 <= steps < len(NUMBER_WORDS) \
                and _contains(text, NUMBER_WORDS[steps]):
            continue  # "2 steps" may become "two steps"
        if number not in missing and not any(number in v for v in missing):
            missing.append(number)
    return missing


def preserves_meaning(record: dict[str, Any], text: str) -> bool:
    """Whether `text` still names every value that identifies the goal of `record` (case-insensitive)."""
    return bool(text.strip()) and not missing_values(record, text)


def _instruction(record: dict[str, Any]) -> str:
    text = record.get("instruction")
    if not isinstance(text, str) or not text.strip():
        raise RewriteError("task record has no instruction", where=str(record.get("id", "<record>")),
                           fix="rewrite records made by synth-plans (they carry `instruction`)")
    return text


# ---------------------------------------------------------------------------------------------------------------------
# `none`

class NoneRewriter:
    """Keeps every instruction as it is."""

    name = "none"

    def rewrite(self, record: dict[str, Any], rng: random.Random) -> str:
        """The original instruction."""
        return _instruction(record)


# ---------------------------------------------------------------------------------------------------------------------
# `builtin`: rules over the instruction with its values protected as opaque slots
#
# The instruction is parsed (through its template when it has one) into literal text and slots; each
# slot is one private-use character standing for a value, so word rules never touch a value. Rules
# change verbs and connectors, reorder phrases whose order carries no meaning, add framing, and the
# slots are expanded last (settings in one of several equivalent forms).

SLOT_FIELDS = ("appliance", "object", "location", "source", "settings", "with_settings", "duration", "part",
               "value", "steps", "lock")
_SLOT_BASE = 0xE000
_ANY_SLOT = "[\ue000-\uf8ff]"
_SEQUENCE_WORDS = re.compile(r"\b(then|after|afterwards?|before|once|when|until|first|finally|next|again|it|"
                             r"them|wait|start|run|while)\b", re.IGNORECASE)
_FRAME_SKIP = {"i", "i'd", "i'm", "please", "could", "can", "would", "will", "let's", "you", "we", "the", "a", "an",
               "my", "to", "with", "using"}


@dataclass
class _Parsed:
    text: str  # literal text with one private-use character per slot
    slots: list[tuple[str, str]]  # (field, value) per slot, index = ord(char) - _SLOT_BASE

    def marker(self, field: str, value: str) -> str:
        self.slots.append((field, value))
        return chr(_SLOT_BASE + len(self.slots) - 1)

    def token(self, field: str) -> str:
        """A regex matching any slot of `field` (never matching when there is none)."""
        chars = [chr(_SLOT_BASE + k) for k, (f, _) in enumerate(self.slots) if f == field]
        return f"[{''.join(chars)}]" if chars else "(?!)"

    def compile(self, pattern: str) -> re.Pattern[str]:
        """`pattern` with `<field>` tokens replaced by slot matchers."""
        return re.compile(re.sub(r"<(\w+)>", lambda m: self.token(m.group(1)), pattern), re.IGNORECASE)


def _add_settings(parsed: _Parsed, field: str, value: str) -> str:
    """Marked text for one settings-like value: ' with <settings>' keeps 'with' as literal text."""
    if field == "with_settings":
        head, sep, rest = value.partition("with ")
        if sep and not head.strip() and setting_pairs(rest):
            return f"{head}with {parsed.marker('settings', rest)}"
    return parsed.marker(field, value)


def _parse_with_template(record: dict[str, Any]) -> _Parsed | None:
    template, instruction = record.get("instruction_template"), record["instruction"]
    if not isinstance(template, str):
        return None
    attrs = {k: str(v) for k, v in (record.get("attributes") or {}).items() if v is not None}
    try:
        pieces = list(string.Formatter().parse(template))
    except ValueError:
        return None
    regex, groups = "", {}
    for literal, field, spec, conversion in pieces:
        regex += re.escape(literal)
        if field is None:
            continue
        if spec or conversion or not field.isidentifier():
            return None
        if field in groups:
            regex += f"(?P={groups[field]})"
        elif field in attrs:
            regex += re.escape(attrs[field])
        else:
            groups[field] = f"g{len(groups)}"
            regex += f"(?P<{groups[field]}>.+?)"
    match = re.fullmatch(regex, instruction, re.IGNORECASE | re.DOTALL)
    if match is None:
        return None
    parsed = _Parsed("", [])
    for literal, field, _, _ in pieces:
        parsed.text += literal
        if field is None:
            continue
        value = attrs[field] if field in attrs else match.group(groups[field])
        if not value:
            continue
        parsed.text += _add_settings(parsed, field, value) if field in SLOT_FIELDS else value
    if parsed.text and parsed.text[0].isalpha() and instruction[:1].isupper():
        parsed.text = parsed.text[0].upper() + parsed.text[1:]
    return parsed


def _parse_by_values(record: dict[str, Any]) -> _Parsed:
    """Protect every attribute value found in the text (for records without a usable template)."""
    attrs = record.get("attributes") or {}
    parsed = _Parsed(record["instruction"], [])
    values = {(k, str(v)) for k, v in attrs.items() if k in SLOT_FIELDS and k != "with_settings" and str(v).strip()}
    for field, value in sorted(values, key=lambda kv: -len(kv[1])):
        pattern = re.compile(r"(?<!\w)" + r"\s+".join(re.escape(w) for w in value.split()) + r"(?!\w)", re.IGNORECASE)
        if pattern.search(parsed.text):
            mark = parsed.marker(field, value)
            parsed.text = pattern.sub(lambda m: mark, parsed.text)
    return parsed


def _parse(record: dict[str, Any]) -> _Parsed:
    return _parse_with_template(record) or _parse_by_values(record)


# Word rules: (pattern with <field> tokens, alternatives; the first alternative that equals the match keeps it).
_RULES: tuple[tuple[str, tuple[str, ...]], ...] = (
    (r"\bwarm up\b", ("warm up", "heat", "heat up")),
    (r"\breheat\b", ("reheat", "warm up", "heat up")),
    (r"\bheat(?: up)?\b(?=\s+(?:the\s+)?<object>)", ("heat", "warm up", "heat up")),
    (r"\bi want to\b", ("I want to", "I'd like to", "I need to")),
    (r"\btake it out\b", ("take it out", "remove it", "take it back out")),
    (r"\btake (the )?(<object>) out\b", (r"take \1\2 out", r"remove \1\2", r"take out \1\2")),
    (r"\btake them out\b", ("take them out", "remove them", "take them back out")),
    (r"\bwhen finished\b", ("when finished", "once finished", "when it is done")),
    (r"\bwhen ready\b", ("when ready", "once ready")),
    (r"\bput it back on the\b", ("put it back on the", "return it to the", "place it back on the")),
    (r"\bput (the )?(<object>) back on the\b", (r"put \1\2 back on the", r"return \1\2 to the")),
    (r"\bput it (on|in|into)\b", (r"put it \1", r"place it \1", r"set it \1")),
    (r"\bput (?=(?:the )?<object>)", ("put ", "place ")),
    (r"\bplace (?=(?:the )?<object>)", ("place ", "put ")),
    (r"\bmove (?=(?:the )?<object>)", ("move ", "transfer ", "take ")),
    (r" and ((?:(?! and )[^,;:.?!])*?) afterwards\b", (r" and \1 afterwards", r", then \1", r" and then \1",
                                                      r" and \1 after that")),
    (r"\b(set|turn|switch) (?=(?:the )?<part> (?:to|on|at)\b)", ("set ", "turn ", "adjust ", "switch ")),
    (r"\bput (?=(?:the )?<part> (?:of (?:the )?<appliance> )?on\b)", ("put ", "set ", "turn ")),
    (r"\bmake sure (?=(?:the )?<part> is\b)", ("make sure ", "ensure that ", "see to it that ")),
    (r"\bturn on (?=(?:the )?<lock>)", ("turn on ", "switch on ", "activate ", "enable ")),
    (r"\brelease (?=(?:the )?<lock>)", ("release ", "turn off ", "switch off ", "disable ")),
    (r"\bselect\b", ("select", "choose", "pick")),
    (r"\bchange (?=the)", ("change ", "adjust ")),
    (r"\bstart (?=(?:the )?<appliance>)", ("start ", "run ")),
    (r"\brun (?=(?:the )?<appliance>)", ("run ", "operate ", "start ")),
    (r"\bwhen it is done\b", ("when it is done", "once it is done", "when it has finished", "once it finishes")),
    (r"\buntil it is done\b", ("until it is done", "until it finishes", "until it has finished")),
    (r"\buntil it finishes\b", ("until it finishes", "until it is done", "until it has finished")),
    (r"\bclose it again\b", ("close it again", "shut it again")),
    (r"\bwith (?=<settings>)", ("with ", "using ")),
    (r"\bfor (<duration>) (with|using) (<settings>)", (r"for \1 \2 \3", r"\2 \3 for \1")),
)


def _apply_rules(parsed: _Parsed, rng: random.Random) -> None:
    for pattern, alternatives in _RULES:
        regex = parsed.compile(pattern)

        def choose(match: re.Match[str], alternatives: tuple[str, ...] = alternatives) -> str:
            new = match.expand(rng.choice(alternatives))
            if match.group(0)[:1].isupper() and new[:1].isalpha():
                new = new[0].upper() + new[1:]
            return new

        parsed.text = regex.sub(choose, parsed.text)


def _reorder_parallel(parsed: _Parsed, rng: random.Random) -> None:
    """Shuffle clauses like 'set A to x and turn B to y': independent goals whose order carries no meaning."""
    body, end = re.match(r"^(.*?)([.!?]?)$", parsed.text, re.DOTALL).groups()  # type: ignore[union-attr]
    if re.search(r"[;:]", body):
        return
    clauses = re.split(r",? and |, ", body)
    verbs = ("set", "turn", "switch", "adjust", "select", "choose", "change", "put")
    if len(clauses) < 2 or len(clauses) > 4:
        return
    goals, blocked = parsed.compile("<part>|<settings>"), parsed.compile("<lock>|<object>|<duration>|<appliance>")
    for clause in clauses:
        first = clause.split(" ", 1)[0].lower()
        if first not in verbs or _SEQUENCE_WORDS.search(clause) or not goals.search(clause) or blocked.search(clause):
            return
    order = clauses[:]
    rng.shuffle(order)
    if order == clauses:
        return
    order[0] = order[0][0].upper() + order[0][1:]
    for k in range(1, len(order)):
        if order[k][:1].isupper() and order[k].split(" ", 1)[0].lower() in verbs:
            order[k] = order[k][0].lower() + order[k][1:]
    joined = ", ".join(order[:-1]) + " and " + order[-1]
    parsed.text = joined + end


def _lower_first(text: str) -> str | None:
    """`text` with its first word in lower case, or None when that would be wrong (a value, 'I', an acronym)."""
    if not text or not text[0].isalpha():
        return None
    word = re.match(r"[^\s,;:.?!]+", text).group(0)  # type: ignore[union-attr]
    if word.lower() in _FRAME_SKIP or not word[1:].islower() and len(word) > 1:
        return None
    return text[0].lower() + text[1:]


def _frame(parsed: _Parsed, rng: random.Random) -> None:
    """Politeness and framing: 'Please ...', 'Could you ...?', "I'd like you to ...", 'Go ahead and ...'."""
    text = parsed.text
    body = _lower_first(text)
    single = text.endswith(".") and not re.search(r"[.!?]\s", text[:-1])
    options = ["none", "suffix"] if text.endswith(".") else ["none"]
    if body is not None:
        options += ["please", "like"]
        if single and not re.search(r"[;:]", text):
            options += ["could", "can"]
        if not text.lower().startswith("make sure"):
            options.append("go")
    choice = rng.choice(options)
    if choice == "suffix":
        parsed.text = text[:-1] + ", please."
    elif choice == "please":
        parsed.text = "Please " + body  # type: ignore[operator]
    elif choice == "like":
        parsed.text = "I'd like you to " + body  # type: ignore[operator]
    elif choice in ("could", "can"):
        parsed.text = ("Could you " if choice == "could" else "Can you ") + body[:-1] + "?"  # type: ignore[index]
    elif choice == "go":
        parsed.text = "Go ahead and " + body  # type: ignore[operator]


def _front_settings(parsed: _Parsed, rng: random.Random) -> bool:
    """'Heat X for 2min with S and ...' -> 'With S, heat X for 2min and ...' when S sits in the first clause."""
    match = parsed.compile(r" (with|using) (<settings>)").search(parsed.text)
    if match is None or rng.random() < 0.6:
        return False
    boundary = re.search(r",|;|:| and | then ", parsed.text)
    head = parsed.text[: boundary.start()] if boundary else parsed.text
    if boundary is not None and match.start() > boundary.start():
        return False
    if not parsed.compile("<duration>").search(head):
        return False
    rest = _lower_first(parsed.text[: match.start()] + parsed.text[match.end():])
    if rest is None:
        return False
    parsed.text = f"{match.group(1).capitalize()} {match.group(2)}, {rest}"
    return True


def _settings_text(value: str, verb_context: bool, style: int, rng: random.Random) -> str:
    pairs = setting_pairs(value)
    if not pairs:
        return value
    rng.shuffle(pairs)  # settings are simultaneous conditions: their order carries no meaning
    forms = []
    for part, label in pairs:
        toggle = label.lower() in ("on", "off")
        if verb_context:
            choices = [f"the {part} at {label}", f"the {part} to {label}", f"{label} on the {part}"]
        else:
            choices = [f"the {part} at {label}", f"{label} on the {part}", f"the {part} set to {label}",
                       f"the {part} on {label}"]
        if toggle:
            choices = [c for c in choices if not c.startswith(label) and " on " + label not in c] or choices[:1]
        forms.append(choices[style % len(choices)])
    return forms[0] if len(forms) == 1 else ", ".join(forms[:-1]) + " and " + forms[-1]


def _expand(parsed: _Parsed, rng: random.Random) -> str:
    style = rng.randrange(12)
    out = []
    for k, char in enumerate(parsed.text):
        index = ord(char) - _SLOT_BASE
        if not 0 <= index < len(parsed.slots):
            out.append(char)
            continue
        field, value = parsed.slots[index]
        if field == "settings":
            before = parsed.text[:k]
            verb = re.search(r"\b(set|adjust|turn|switch|put|change|select|choose)\s*$", before, re.IGNORECASE)
            value = _settings_text(value, verb is not None, style, rng)
        out.append(value)
    return "".join(out)


def _tidy(text: str) -> str:
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"\s+([,.;:?!])", r"\1", text)
    text = re.sub(r",\s*,", ",", text)
    return text[:1].upper() + text[1:]


# Indirect goals for relative changes (`steps`): keyword in the part name -> (goal when up, goal when down).
RELATIVE_WORDS: tuple[tuple[tuple[str, ...], str, str], ...] = (
    (("browning", "shade", "crust", "colour", "color", "darkness", "toast"),
     "make {thing} darker", "make {thing} lighter"),
    (("temperature", "temp", "heat", "thermostat"), "make it hotter", "make it cooler"),
    (("speed",), "make it run faster", "make it run slower"),
    (("time", "timer", "duration"), "make it run longer", "make it run shorter"),
    (("power",), "make it stronger", "make it weaker"),
    (("fan",), "make the airflow stronger", "make the airflow weaker"),
)
_UP = re.compile(r"\b(up|higher|increase|raise|more|clockwise)\b", re.IGNORECASE)
_DOWN = re.compile(r"\b(down|lower|decrease|reduce|less|counter-?clockwise|anticlockwise)\b", re.IGNORECASE)


def relative_goal(record: dict[str, Any]) -> tuple[str, str] | None:
    """(goal phrase such as 'make the toast darker', 'up'|'down') for a relative-change task, else None."""
    attrs = record.get("attributes") or {}
    if "steps" not in attrs or not attrs.get("part"):
        return None
    direction = str(attrs.get("direction", "")).lower()
    if direction not in ("up", "down"):
        source = str(record.get("instruction_template") or record.get("instruction") or "")
        up, down = bool(_UP.search(source)), bool(_DOWN.search(source))
        if up == down:
            return None
        direction = "up" if up else "down"
    words = set(re.findall(r"[a-z]+", str(attrs["part"]).lower()))
    thing = "the toast" if record.get("category") == "toaster" else "it"
    for keys, up_goal, down_goal in RELATIVE_WORDS:
        if words & set(keys):
            return (up_goal if direction == "up" else down_goal).format(thing=thing), direction
    return None


def _relative_sentence(record: dict[str, Any], goal: str, direction: str, rng: random.Random) -> str:
    attrs = record["attributes"]
    part, steps, value = attrs["part"], attrs["steps"], attrs.get("value")
    count = f"{steps} {'step' if str(steps) == '1' else 'steps'}"
    to = f" to {value}" if value not in (None, "") else ""
    forms = [
        f"{goal}: turn the {part} {direction} {count}{to}.",
        f"Please {goal} by turning the {part} {direction} {count}{to}.",
        f"I'd like you to {goal}, so move the {part} {count} {direction}{to}.",
        f"Could you {goal}? Turn the {part} {direction} by {count}{to}.",
    ]
    if to:
        forms.append(f"{goal} by {count}: the {part} should end up at {value}.")
    return _tidy(rng.choice(forms))


def _only_relative(record: dict[str, Any]) -> bool:
    """Whether the instruction is about the relative change alone (so it may be replaced as a whole)."""
    template = record.get("instruction_template")
    allowed = {"part", "value", "steps", "appliance", "direction"}
    if isinstance(template, str):
        try:
            fields = {f for _, f, _, _ in string.Formatter().parse(template) if f}
        except ValueError:
            return False
        return fields <= allowed and not re.search(r"[;:]| and | then ", template)
    return set(record.get("attributes") or {}) <= allowed


class BuiltinRewriter:
    """Deterministic rule-based paraphrases (given the rng); falls back to the original when a check fails."""

    name = "builtin"

    def __init__(self, attempts: int = 3) -> None:
        self.attempts = max(1, int(attempts))

    def compose(self, record: dict[str, Any], rng: random.Random) -> str:
        """One candidate paraphrase (not yet checked)."""
        relative = relative_goal(record)
        if relative is not None and _only_relative(record) and rng.random() < 0.5:
            return _relative_sentence(record, relative[0], relative[1], rng)
        parsed = _parse(record)
        _apply_rules(parsed, rng)
        _reorder_parallel(parsed, rng)
        _frame(parsed, rng)
        fronted = _front_settings(parsed, rng)
        if relative is not None and not fronted and rng.random() < 0.5:
            rest = _lower_first(parsed.text)
            if rest is not None:
                parsed.text = f"To {relative[0]}, {rest}"
        return _tidy(_expand(parsed, rng))

    def rewrite(self, record: dict[str, Any], rng: random.Random) -> str:
        """A varied phrasing of the record's instruction that keeps every goal value."""
        original = _instruction(record)
        for _ in range(self.attempts):
            text = self.compose(record, rng)
            if preserves_meaning(record, text):
                return text
        return original


# ---------------------------------------------------------------------------------------------------------------------
# `openai`: any OpenAI-compatible chat endpoint, standard library only

SYSTEM_PROMPT = (
    "You rephrase instructions given to a household robot that operates appliances. Rewrite the user's "
    "instruction as one natural English sentence (or two short ones) with exactly the same meaning. Keep every "
    "listed value verbatim, with the same spelling, numbers and units: object names, durations, setting labels, "
    "state labels, locations and part names. Do not add, drop or reorder steps that happen one after another. "
    "Answer with the rewritten instruction only, on one line, without quotes or explanations."
)
_LABEL = re.compile(r"^(?:(?:rephrased|rewritten|paraphrased|new)\s+)?"
                    r"(?:instruction|version|rewrite|paraphrase)\s*:\s*", re.IGNORECASE)


def parse_answer(content: str) -> str:
    """The instruction in a chat answer: first non-empty line, without quotes or a leading label."""
    for line in str(content).splitlines():
        line = line.strip().strip("\"'`“”‘’").strip()
        line = _LABEL.sub("", line).strip().strip("\"'`“”‘’").strip()
        if line:
            return line
    return ""


class OpenAIRewriter:
    """Rephrases through `POST {endpoint}/chat/completions` of any OpenAI-compatible server."""

    name = "openai"

    def __init__(self, endpoint: str | None = None, model: str = "gpt-4o-mini", api_key: str | None = None,
                 timeout: float = 30.0, retries: int = 3, backoff: float = 1.0, temperature: float = 0.7,
                 fallback: bool = True) -> None:
        self.client = ChatClient(endpoint, model, api_key, timeout, retries, backoff, label="rewriter endpoint",
                                 error=RewriteError)
        self.temperature = float(temperature)
        self.fallback = bool(fallback)
        self.failures = 0
        self.last_error: RewriteError | None = None

    @property
    def url(self) -> str:
        """The chat-completions URL requests go to."""
        return self.client.url

    def messages(self, record: dict[str, Any]) -> list[dict[str, str]]:
        """The chat messages sent for `record`."""
        attrs = {k: v for k, v in (record.get("attributes") or {}).items() if k != "with_settings"}
        keep = required_values(record)
        user = f"Instruction: {record['instruction']}\n"
        if keep:
            user += f"Values to keep verbatim: {'; '.join(keep)}\n"
        user += f"Attributes: {json.dumps(attrs, ensure_ascii=False)}"
        return [{"role": "system", "content": SYSTEM_PROMPT}, {"role": "user", "content": user}]

    def request(self, record: dict[str, Any], rng: random.Random) -> str:
        """Ask the endpoint once (with retries) and return its checked rewrite; failures raise RewriteError."""
        _instruction(record)
        where = str(record.get("id", "<record>"))
        content = self.client.complete(self.messages(record), where, temperature=self.temperature,
                                       seed=rng.getrandbits(31))
        text = parse_answer(content)
        missing = missing_values(record, text) if text else ["(empty answer)"]
        if missing:
            raise RewriteError(one_line(f"rewrite from {self.url} dropped {', '.join(repr(m) for m in missing)}: "
                                        f"{text!r}", 300), where=where,
                               fix="use a stronger model or a lower temperature, or keep fallback=True")
        return text

    def rewrite(self, record: dict[str, Any], rng: random.Random) -> str:
        """The endpoint's rewrite; on failure the original (counted in `failures`) or RewriteError."""
        try:
            return self.request(record, rng)
        except RewriteError as err:
            if not self.fallback:
                raise
            self.failures += 1
            self.last_error = err
            return _instruction(record)


rewriters.register("none", NoneRewriter)
rewriters.register("builtin", BuiltinRewriter)
rewriters.register("openai", OpenAIRewriter)
