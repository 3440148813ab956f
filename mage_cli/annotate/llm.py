"""A collected manual's HAG draft written by a chat model (`mage annotate FOLDER --llm openai`).

The model gets a short spec of the HAG format, the offline draft (`annotate_collected`) as a starting
point and the manual's most telling pages, and answers with the part, variable and logic layers in
YAML. Its answer is parsed, its provenance normalised (every quote is looked up in the page it names;
one that is not there is dropped, never given a span) and checked: YAML, shape, duplicate parts,
`check_hag`, and the symbolic simulator's start state. Each failure goes back to the model as the next
user turn, for at most `repair_rounds` more answers; then `AnnotateError` says what was still wrong.
The document and page layers stay as `mage collect` wrote them.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Protocol

import yaml

from mage_cli.annotate.source import CollectedManual
from mage_cli.errors import AnnotateError, MageError
from mage_cli.fileio import dump_yaml
from mage_cli.llm import ChatClient, one_line
from mage_cli.registry import Registry

DEFAULT_REPAIR_ROUNDS = 2
# Page text sent to the model, in characters (about 6k tokens): with the spec, the offline draft and the
# answer it fits a 16k-token context, and it holds a small appliance's overview, operation, settings and
# safety pages whole. Longer manuals are trimmed by page type (PAGE_ORDER), then by page number.
DEFAULT_MAX_CHARS = 24_000
# The order pages are taken in while the budget lasts: what names the parts, then what they do.
PAGE_ORDER = ("product_overview", "operating_instructions", "programs_settings", "safety", "troubleshooting",
              "cleaning_maintenance", "installation", "specifications", "cover")
MIN_CUT_CHARS = 400  # the tail of the budget is not spent on a sliver of a page
MIN_QUOTE_CHARS = 3  # a quote shorter than this would "occur" almost anywhere
MAX_PROBLEMS = 6  # validator problems sent back per round: enough to fix many at once, short enough to read
LAYERS = ("parts", "variables", "logic", "objects", "locations")  # what the model writes; the rest is collect's
WRITTEN = ("parts", "states", "variables", "logic", "objects")  # draft.lacks entries an accepted answer fills

SYSTEM = ("You turn appliance manuals into Hierarchical Appliance Graph (HAG) drafts. Answer with one YAML "
          "document and nothing else.")


class Chat(Protocol):
    """What the annotator needs of a chat client (mage_cli.llm.ChatClient has it)."""

    model: str
    url: str

    def complete(self, messages: list[dict[str, Any]], where: str, **options: Any) -> str:
        """The model's answer to `messages`."""
        ...


@dataclass(frozen=True)
class LlmDraft:
    """An accepted answer: the annotated draft, the answers it took, and the quotes kept and dropped."""

    draft: dict[str, Any]
    rounds: int
    quotes_kept: int
    quotes_dropped: int


class _Rejected(Exception):
    """One answer's first failing check: what is wrong and how to fix it, in words for the model."""

    def __init__(self, problem: str, fix: str) -> None:
        super().__init__(problem)
        self.problem = problem
        self.fix = fix


def openai_client(endpoint: str | None, model: str, api_key: str | None, timeout: float,
                  retries: int = 1) -> ChatClient:
    """A ChatClient for an OpenAI-compatible endpoint whose errors are AnnotateErrors."""
    return ChatClient(endpoint, model, api_key, timeout=timeout, retries=retries, label="annotate endpoint",
                      error=AnnotateError)


# The chat backends `--llm` chooses from; a client factory each (endpoint, model, api_key, timeout).
ANNOTATE_LLMS: Registry[Callable[..., Chat]] = Registry("annotate_llms", "annotate LLM")
ANNOTATE_LLMS.register("openai", openai_client)


def _spec() -> str:
    """The HAG format in brief, as the model needs it to write the three layers."""
    from mage_cli.plan.vocabulary import APPLIANCE_ACTIONS

    return f"""\
HAG draft format. Answer with one YAML mapping:
  parts: [...]        required, every control and movable part the manual names
  variables: [...]    appliance state that no single part holds (status, settings)
  logic: {{...}}        interlocks, rules, program
(document and pages are kept as collected: do not write them.)
Ids match [a-z0-9_]+; part, variable and object ids share one namespace. Names and aliases are unique
(ignoring case), one line, written as the manual prints them.

Part: {{id, name, aliases: [..], kind, pages: [numbers of the pages naming it], states, provenance}}
  kind: door lid button knob dial switch lever slider drawer handle key display tray other
  states.type:
    binary      two nodes, an edge each way (open/close, lift/lower, push/pull, toggle, press for power)
    discrete    nodes for modes/programs/levels; press edges cycling m1 -> m2 -> .. -> m1, rotate edges
                (direction, angle) for a program dial, set edges for a slide switch
    continuous  a knob at the manual's detents: nodes with value and angle (degrees), states.unit
                (s, min, h, °C); neighbours joined by rotate edges with direction clockwise or
                counterclockwise and angle
    momentary   push buttons and keys: no nodes, no initial; edges without from/to act by effects
    display     kind display only: no nodes or edges; the part lists in `shows` what it reads out
  states.initial: the node at power-up (every type with nodes); nodes: [{{id, label}}]
  edges: [{{from, to, action, requires, message, when, effects, direction, angle, duration}}]
    action: one of {", ".join(APPLIANCE_ACTIONS)}
    requires: a condition that must hold, else the action is refused; message: what the manual says then
    when: a condition choosing among edges of the same action (first match wins)
    effects: {{set: {{component: value}}, inc: var, dec: var, add: {{var: amount}}, clear: [var]}}
    duration: how long a hold edge must be held (3s)
Condition: {{component id: value}}, a list of allowed values, or {{not: value}}; numbers also {{ge: 5}}, {{le: 9}}.

Variable: {{id: status, name: status, type: enum, values: [idle, running, finished], initial: idle}}
  or type number (min, max, step, unit, initial) or duration (min: 0s, max: 90min, step: 1min, initial: 0s)
logic:
  interlocks: [{{id, when: condition, blocks: {{parts: [ids]}} or {{all_except: [ids]}}, message}}]
  rules: [{{id, when: condition, set: {{component: value}}}}]   applied after every action
  program: {{status: variable id, duration: {{value: 3min}} or {{variable: id}} or {{part: id}},
            on_finish: {{set: {{..}}}}}}   what waiting does; its status variable has idle, running, finished
Provenance on parts, nodes, variables, interlocks and rules: {{page: N, quote: words copied exactly from
page N}} (quotes are checked against the page; leave a quote out rather than paraphrase).
Quote YAML strings that hold ": " or start with a symbol, and the words on, off, yes, no."""


def _rank(page_type: str) -> int:
    return PAGE_ORDER.index(page_type) if page_type in PAGE_ORDER else len(PAGE_ORDER)


def select_pages(manual: CollectedManual, max_chars: int = DEFAULT_MAX_CHARS) -> list[tuple[int, str, str]]:
    """(number, type, text) of the pages sent to the model, in page order: whole pages by PAGE_ORDER
    while `max_chars` lasts, the last one cut when at least MIN_CUT_CHARS are left."""
    order = sorted(range(len(manual.texts)), key=lambda i: (_rank(manual.types[i]), manual.numbers[i]))
    chosen: dict[int, str] = {}
    left = max_chars
    for i in order:
        text = manual.texts[i].strip()
        if not text:
            continue
        if len(text) <= left:
            chosen[i], left = text, left - len(text)
        elif left >= MIN_CUT_CHARS:
            chosen[i], left = text[:left] + "\n[... the rest of this page is left out]", 0
    return [(manual.numbers[i], manual.types[i], chosen[i]) for i in sorted(chosen, key=lambda i: manual.numbers[i])]


def _starting_point(offline: Mapping[str, Any]) -> str:
    """The offline draft's layers as YAML, spans left out (the model quotes; spans are computed here)."""
    layers = {key: copy.deepcopy(offline[key]) for key in LAYERS if offline.get(key)}
    for part in layers.get("parts", []):
        if isinstance(part.get("provenance"), dict):
            part["provenance"] = {k: v for k, v in part["provenance"].items() if k in ("page", "quote")}
    return dump_yaml(layers) if layers else "parts: []\n"


def build_messages(manual: CollectedManual, offline: Mapping[str, Any],
                   max_chars: int = DEFAULT_MAX_CHARS) -> list[dict[str, Any]]:
    """The first two turns: the system line, then the spec, the offline draft and the pages."""
    pages = select_pages(manual, max_chars)
    sent = {number for number, _, _ in pages}
    left_out = [n for n in manual.numbers if n not in sent]
    document = offline.get("document") or {}
    about = (f"Appliance: {offline.get('category', 'unknown')}, {document.get('brand', 'unknown')} "
             f"{document.get('model', 'unknown')}; pages {', '.join(map(str, manual.numbers))}")
    text = "\n\n".join(f"=== page {number} ({kind}) ===\n{page}" for number, kind, page in pages)
    user = (f"{_spec()}\n\n{about}" + (f" (left out for length: {', '.join(map(str, left_out))})" if left_out else "")
            + ".\n\nStarting point, read offline from the parts legend (correct it, then write the states, "
            f"variables and logic):\n{_starting_point(offline)}\nManual pages:\n\n{text}\n\n"
            "Write the YAML document for this appliance now.")
    return [{"role": "system", "content": SYSTEM}, {"role": "user", "content": user}]


_FENCED = re.compile(r"```[ \t]*(?:ya?ml|YAML)?[ \t]*\n(.*?)(?:```|\Z)", re.DOTALL)


def answer_yaml(answer: str) -> str:
    """The YAML in an answer: the first ``` fenced block when there is one (closed or cut off), else all."""
    match = _FENCED.search(answer)
    return match.group(1) if match else answer


def find_quote(text: str, quote: str) -> tuple[int, int] | None:
    """The [start, end) span of `quote` in `text`: exactly, else with any whitespace and case (models
    re-flow lines); None when it does not occur."""
    quote = quote.strip()
    if len(quote) < MIN_QUOTE_CHARS:
        return None
    start = text.find(quote)
    if start >= 0:
        return start, start + len(quote)
    pattern = r"\s+".join(re.escape(word) for word in quote.split())
    match = re.search(pattern, text, flags=re.IGNORECASE)
    return (match.start(), match.end()) if match else None


@dataclass
class _Provenance:
    """Rewrites the model's provenance entries: `by` is the model, quotes are checked against the pages."""

    by: str
    pages: dict[int, str]
    kept: int = 0
    dropped: int = 0

    def page_of(self, value: Any) -> int | None:
        """`value` when it is the number of one of the manual's pages."""
        return value if isinstance(value, int) and not isinstance(value, bool) and value in self.pages else None

    def entry(self, given: Any, default_page: int | None) -> dict[str, Any]:
        """The normalised provenance for what the model gave (anything) on an item whose page defaults
        to `default_page`."""
        given = given if isinstance(given, Mapping) else {}
        page = self.page_of(given.get("page")) or default_page
        out: dict[str, Any] = {"status": "proposed", "by": self.by}
        if page is not None:
            out = {"page": page, **out}
        quote = given.get("quote")
        if isinstance(quote, str) and quote.strip():
            span = find_quote(self.pages[page], quote) if page is not None else None
            if span is None:
                self.dropped += 1
            else:
                self.kept += 1
                out["span"], out["quote"] = list(span), self.pages[page][span[0]:span[1]]
        return out

    def items(self, items: Any, default_page: int | None) -> None:
        """Normalise the provenance of every mapping in the list `items` (others are left to the checks)."""
        for item in items if isinstance(items, list) else ():
            if isinstance(item, dict):
                item["provenance"] = self.entry(item.get("provenance"), default_page)


def _part_page(part: Mapping[str, Any], prov: _Provenance) -> int | None:
    given = part.get("provenance")
    page = prov.page_of(given.get("page")) if isinstance(given, Mapping) else None
    pages = part.get("pages") if isinstance(part.get("pages"), list) else []
    return page or next((p for p in pages if prov.page_of(p)), None)


def normalise(layers: dict[str, Any], prov: _Provenance) -> None:
    """Give every part, node, variable, interlock and rule `provenance: {page, status: proposed, by}`, with
    `span`/`quote` only for a quote found in its page; edges keep one only when the model gave one."""
    for part in layers["parts"]:
        if not isinstance(part, dict):
            continue
        page = _part_page(part, prov)
        part["provenance"] = prov.entry(part.get("provenance"), page)
        states = part.get("states")
        if isinstance(states, dict):
            prov.items(states.get("nodes"), page)
            for edge in states.get("edges") if isinstance(states.get("edges"), list) else ():
                if isinstance(edge, dict) and "provenance" in edge:
                    edge["provenance"] = prov.entry(edge["provenance"], page)
    prov.items(layers.get("variables"), None)
    logic = layers.get("logic")
    if isinstance(logic, dict):
        prov.items(logic.get("interlocks"), None)
        prov.items(logic.get("rules"), None)


def _parse(answer: str) -> dict[str, Any]:
    """The answer's layers; _Rejected when it is not YAML, not a mapping or has no parts list."""
    try:
        data = yaml.safe_load(answer_yaml(answer))
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(err, "problem", None) or str(err)
        raise _Rejected(f"is not valid YAML: {one_line(problem, 120)}{where}",
                        "answer with the YAML document only, indented with spaces, strings with ': ' quoted") from None
    if not isinstance(data, dict):
        raise _Rejected(f"is a YAML {type(data).__name__}, not a mapping",
                        "answer with one mapping whose keys are parts, variables and logic")
    parts = data.get("parts")
    if not isinstance(parts, list) or not parts:
        raise _Rejected("has no parts", "list the appliance's parts under `parts:`, each a mapping")
    return {key: data[key] for key in (*LAYERS, "category") if data.get(key) is not None}


def _check_unique(parts: list[Any]) -> None:
    """_Rejected when two parts share an id, or a name or alias (case and spacing ignored)."""
    ids: dict[str, int] = {}
    names: dict[str, int] = {}
    for i, part in enumerate(parts):
        if not isinstance(part, dict):
            continue
        pid = part.get("id")
        if isinstance(pid, str):
            if pid in ids:
                raise _Rejected(f"uses the part id {pid!r} twice (parts[{ids[pid]}] and parts[{i}])",
                                "give each part one entry with its own id")
            ids[pid] = i
        aliases = part.get("aliases") if isinstance(part.get("aliases"), list) else []
        for name in [part.get("name"), *aliases]:
            key = " ".join(name.lower().split()) if isinstance(name, str) else None
            if key is None:
                continue
            if names.get(key, i) != i:
                raise _Rejected(f"names the part {name!r} twice (parts[{names[key]}] and parts[{i}])",
                                "merge the two entries into one part, or name each as the manual prints it")
            names[key] = i


def merge(offline: Mapping[str, Any], layers: Mapping[str, Any], by: str, rounds: int) -> dict[str, Any]:
    """The draft: collect's document and pages with the model's layers, `draft: {stage: annotated, by,
    rounds, lacks}`; the offline layers are replaced (they were the model's starting point)."""
    draft = {key: copy.deepcopy(value) for key, value in offline.items() if key not in LAYERS}
    lacks = [x for x in (offline.get("draft") or {}).get("lacks", []) if x not in WRITTEN]
    if draft.get("category") == "unknown" and isinstance(layers.get("category"), str):
        draft["category"] = layers["category"]  # the model may name what collect could not
        lacks = [x for x in lacks if x != "category"]
    if "boxes" not in lacks:
        lacks.append("boxes")  # no page image is looked at: boxes come from a later stage
    draft["draft"] = {"stage": "annotated", "by": by, "rounds": rounds, "lacks": lacks}
    draft.update({key: copy.deepcopy(layers[key]) for key in LAYERS if key in layers})
    return draft


def _path_text(path: tuple, data: Any) -> str:
    """`parts[3] (start_button).states.initial`: a validator path as the model can find it."""
    out, node = "", data
    for step in path:
        out += f"[{step}]" if isinstance(step, int) else (f".{step}" if out else str(step))
        node = node[step] if isinstance(node, (list, dict)) and _has(node, step) else None
        if isinstance(step, int) and isinstance(node, dict) and isinstance(node.get("id"), str):
            out += f" ({node['id']})"
    return out or "top"


def _has(node: list | dict, step: Any) -> bool:
    return (0 <= step < len(node)) if isinstance(node, list) and isinstance(step, int) else (
        isinstance(node, dict) and step in node)


def _message(path: tuple, message: str) -> str:
    """A validator message without the dotted path that schema messages start with (it is shown already)."""
    prefix = ".".join(map(str, path)) + ": "
    return message[len(prefix):] if path and message.startswith(prefix) else message


def _check(draft: dict[str, Any]) -> None:
    """_Rejected with the validator's problems, or the simulator's refusal of the start state."""
    from mage_cli.hag.io import load_hag_dict
    from mage_cli.hag.validate import check_hag
    from mage_cli.sim.symbolic.engine import Simulator

    problems = check_hag(draft)
    if problems:
        shown = "; ".join(f"{_path_text(p.path, draft)}: {_message(p.path, p.message)}" for p in problems[:MAX_PROBLEMS])
        more = f" (and {len(problems) - MAX_PROBLEMS} more)" if len(problems) > MAX_PROBLEMS else ""
        raise _Rejected(f"fails validation with {len(problems)} problem(s): {shown}{more}",
                        "correct each named place as the spec says")
    # the typed model wants the split a finished HAG has; a draft has none yet, and the split changes no semantics
    try:
        Simulator(load_hag_dict({**draft, "split": draft.get("split", "train")}, source="answer")).initial_state()
    except MageError as err:
        raise _Rejected(f"cannot be simulated: {err.message}", err.fix or "correct the named place") from None
    except (KeyError, ValueError, TypeError, AttributeError, IndexError) as err:
        # the simulator trusts validated HAGs; whatever still trips it is a problem of this answer
        raise _Rejected(f"cannot be simulated: {type(err).__name__}: {one_line(str(err), 120)}",
                        "check that every id the states, variables and logic name is defined") from None


def _accept(answer: str, manual: CollectedManual, offline: Mapping[str, Any], model: str, backend: str,
            rounds: int) -> LlmDraft:
    """The checked draft of one answer, or _Rejected."""
    layers = _parse(answer)
    _check_unique(layers["parts"])
    prov = _Provenance(f"llm:{model}", dict(zip(manual.numbers, manual.texts)))
    normalise(layers, prov)
    draft = merge(offline, layers, f"mage-annotate --llm {backend}:{model}", rounds)
    _check(draft)
    return LlmDraft(draft, rounds, prov.kept, prov.dropped)


def repair_message(problem: str, fix: str) -> str:
    """The user turn that sends a rejected answer's problem back to the model."""
    return (f"Your answer {problem}. Fix: {fix}. Answer again with the whole corrected YAML document "
            "(parts, variables, logic) and nothing else.")


def _ask(client: Chat, messages: list[dict[str, Any]], folder: str) -> str:
    """The model's answer, at temperature 0; a failed or timed-out request is one AnnotateError line."""
    try:
        return client.complete(messages, folder, temperature=0)
    except MageError as err:
        timed_out = "timed out" in err.message
        fix = ("raise --llm-timeout (the model took longer to answer), or use a smaller model" if timed_out
               else err.fix or "start the server or check --endpoint")
        raise AnnotateError(err.message, where=folder, fix=fix) from None


def annotate_with_llm(manual: CollectedManual, client: Chat, *, backend: str = "openai",
                      offline: Mapping[str, Any] | None = None, repair_rounds: int = DEFAULT_REPAIR_ROUNDS,
                      max_chars: int = DEFAULT_MAX_CHARS,
                      progress: Callable[[str], None] | None = None) -> LlmDraft:
    """The draft `client`'s model writes for `manual` (offline draft: `annotate_collected`'s), asked again
    with each answer's problem at most `repair_rounds` times; `progress` hears of each rejected answer.
    Raises AnnotateError (endpoint failure, or still broken after the last round)."""
    if offline is None:
        from mage_cli.annotate.draft import annotate_collected

        offline = annotate_collected(manual)[0]
    folder = str(manual.folder)
    messages = build_messages(manual, offline, max_chars)
    problem = ""
    for rounds in range(1, max(0, repair_rounds) + 2):
        answer = _ask(client, messages, folder)
        try:
            return _accept(answer, manual, offline, client.model, backend, rounds)
        except _Rejected as rejected:
            problem = rejected.problem
            if progress is not None:
                progress(f"{folder}: answer {rounds} rejected: your answer {one_line(problem, 200)}")
            messages += [{"role": "assistant", "content": answer},
                         {"role": "user", "content": repair_message(rejected.problem, rejected.fix)}]
    raise AnnotateError(f"the model's draft still fails after {repair_rounds} repair round(s): your answer "
                        f"{one_line(problem, 240)}", where=folder,
                        fix="use the offline draft: drop --llm, or raise --repair-rounds")
