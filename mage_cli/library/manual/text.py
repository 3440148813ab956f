"""Page wording: the blocks of every page of a HAG's manual, phrased with seeded variation.

The phrasing of a manual is drawn from a `random.Random` seeded with the HAG id, so one HAG always
reads the same while two instances of a category read differently (templates, synonyms, voice,
sentence order, list style). `page_texts` gives the plain text that the page files contain.
"""

from __future__ import annotations

import random
from typing import Any, Callable, Sequence

from mage_cli.library.manual import catalog
from mage_cli.library.manual.blocks import (Block, Figure, Heading, Items, Legend, Page, Paragraph, Table, block_lines,
                                            page_to_text)
from mage_cli.library.manual.describe import (GERUND, KIND_NOUN, PARTICIPLE, Lexicon, cap, degrees, duration_words,
                                              join_words, num)

Section = tuple[str, list[Block]]  # (heading text or "", blocks under it)


def sentence(text: str) -> str:
    """Capitalised, with a final full stop."""
    text = cap(text.strip())
    return text if text.endswith((".", "!", "?", ":")) else text + "."


def _seq_example(count: int) -> str:
    return {1: "once", 2: "twice", 3: "three times"}.get(count, f"{count} times")


class Writer:
    """Builds the pages of one manual."""

    def __init__(self, hag: dict[str, Any]) -> None:
        self.hag = hag
        self.lex = Lexicon(hag)
        self.ident = str(hag.get("id", "manual"))
        base = random.Random(f"manual:{self.ident}")
        self.voice = base.choice(["imperative", "descriptive"])
        self.bullet = base.choice(["-", "-", "*", "1."])
        self.step_marker = base.choice(["1.", "1)"])
        self.legend_sep = base.choice(["  ", " - ", ". ", ": "])
        self.heading_style = base.choice(["num_dot", "name_paren", "num_space", "name_callout"])
        self.footer_style = base.choice(["brand_dash", "page_of", "pipe", "model_only"])
        self.signal_words = base.random() < 0.6
        self.op_format = base.choice(["prose", "steps", "mixed"])
        doc = hag.get("document", {}) or {}
        self.brand = str(doc.get("brand", ""))
        self.model = str(doc.get("model", ""))
        self.pages = list(hag.get("pages", []) or [])
        self.total = len(self.pages)
        self.appliance = self.lex.appliance
        self.part_voice: bool | None = None
        self.rules_told: set[str] = set()
        self.overview_page = next((p["number"] for p in self.pages if p["type"] == "product_overview"), None)

    # ----- helpers ---------------------------------------------------------------------------------

    def rng(self, tag: Any) -> random.Random:
        """A random stream for one page or section of this manual."""
        return random.Random(f"manual:{self.ident}:{tag}")

    def imperative(self, rng: random.Random) -> bool:
        """Imperative or descriptive voice for one sentence (biased by the manual's voice)."""
        if self.part_voice is not None:
            return self.part_voice
        return rng.random() < (0.75 if self.voice == "imperative" else 0.3)

    def footer(self, number: int) -> str:
        """The footer line of page `number`."""
        name = f"{self.brand} {self.model}".strip()
        return {"brand_dash": f"{name} - {number}", "page_of": f"Page {number} of {self.total}  {name}",
                "pipe": f"{number} | {name}", "model_only": f"{self.model}   {number}"}[self.footer_style]

    def part_heading(self, pid: str) -> str:
        """The heading of a part's section, with its callout number."""
        n = self.lex.callout[pid]
        name = cap(self.lex.name(pid))
        return {"num_dot": f"{n}. {name}", "name_paren": f"{name} ({n})", "num_space": f"{n}  {name}",
                "name_callout": f"{name} - item {n}"}[self.heading_style]

    def items(self, texts: Sequence[str], steps: bool = False) -> Items:
        """A list block in this manual's list style."""
        return Items(tuple(texts), self.step_marker if steps else self.bullet)

    # ----- pages -----------------------------------------------------------------------------------

    def build(self) -> list[Page]:
        """Every page of the manual, in page order."""
        groups: dict[str, list[dict[str, Any]]] = {}
        for page in self.pages:
            groups.setdefault(page["type"], []).append(page)
        content: dict[int, list[Block]] = {}
        builders: dict[str, Callable[[list[dict[str, Any]]], list[list[Block]]]] = {
            "cover": self.cover, "safety": self.safety, "installation": self.installation,
            "product_overview": self.overview, "operating_instructions": self.operating,
            "programs_settings": self.programs, "cleaning_maintenance": self.cleaning,
            "troubleshooting": self.troubleshooting, "specifications": self.specifications,
        }
        for kind, pages in groups.items():
            builder = builders.get(kind, self.generic)
            for page, blocks in zip(pages, builder(pages)):
                content[page["number"]] = blocks
        out = []
        for page in self.pages:
            title = str(page.get("title") or page["type"].replace("_", " ").capitalize())
            out.append(Page(page["number"], page["type"], title, tuple(content.get(page["number"], [])),
                            self.footer(page["number"])))
        return out

    def generic(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """Fallback for an unknown page type: an empty page body."""
        return [[] for _ in pages]

    # ----- cover -----------------------------------------------------------------------------------

    def cover(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """Brand, model, product name, a drawing, a read-me note and the contents."""
        out = []
        for page in pages:
            rng = self.rng(page["number"])
            blocks: list[Block] = [Paragraph(self.brand, "brand"), Paragraph(cap(self.appliance), "lead")]
            blocks.append(Paragraph(rng.choice([f"Model {self.model}", f"Model: {self.model}",
                                                f"Type {self.model}", f"Model number {self.model}"]), "center"))
            blocks.append(Figure("cover", 0.28))
            blocks.append(Paragraph(rng.choice([
                "Please read these instructions carefully before using the appliance and keep them for future "
                "reference.",
                "Read this manual thoroughly before first use and keep it in a safe place.",
                f"Thank you for choosing this {self.appliance}. Read the safety instructions and the operating "
                "instructions before using it.",
                "Keep this manual for future use. If you pass the appliance on, pass the manual on too.",
            ]), "center"))
            rows = []
            for title, first, last in self._contents():
                rows.append((title, str(first) if first == last else f"{first}-{last}"))
            blocks.append(Heading(rng.choice(["Contents", "Table of contents", "In this manual"])))
            blocks.append(Table(("Section", "Page"), tuple(rows), (0.8, 0.2)))
            out.append(blocks)
        return out

    def _contents(self) -> list[tuple[str, int, int]]:
        runs: list[tuple[str, int, int]] = []
        last_type = None
        for page in self.pages[1:]:
            if page["type"] == last_type:
                title, first, _ = runs[-1]
                runs[-1] = (title, first, page["number"])
            else:
                runs.append((str(page.get("title") or page["type"]), page["number"], page["number"]))
            last_type = page["type"]
        return runs

    # ----- distribution over several pages of one type --------------------------------------------

    def distribute(self, sections: list[Section], count: int) -> list[list[Block]]:
        """Spread sections (heading + blocks) over `count` pages, splitting long lists, by text size."""
        units: list[tuple[str, Block, int]] = []
        for heading, blocks in sections:
            for block in blocks:
                if isinstance(block, Items) and count > 1 and len(block.items) > 3:
                    for start in range(0, len(block.items), 2):
                        part = Items(block.items[start:start + 2], block.marker)
                        units.append((heading, part, sum(len(t) for t in part.items)))
                elif isinstance(block, Table) and count > 1 and len(block.rows) > 2:
                    for start in range(0, len(block.rows), 2):
                        part_t = Table(block.header, block.rows[start:start + 2], block.widths)
                        units.append((heading, part_t, sum(len(" ".join(r)) for r in part_t.rows)))
                else:
                    size = sum(len(line) for line in block_lines(block))
                    units.append((heading, block, size))
        total = sum(max(u[2], 40) for u in units) or 1
        pages: list[list[tuple[str, Block]]] = [[] for _ in range(max(count, 1))]
        acc = 0
        for heading, block, size in units:
            index = min(int(acc * count / total), count - 1)
            pages[index].append((heading, block))
            acc += max(size, 40)
        out: list[list[Block]] = []
        for chunk in pages:
            blocks: list[Block] = []
            current = None
            for heading, block in chunk:
                if heading != current:
                    if heading:
                        blocks.append(Heading(heading))
                    current = heading
                if blocks and isinstance(block, Items) and isinstance(blocks[-1], Items) and \
                        blocks[-1].marker == block.marker:
                    prev = blocks.pop()
                    assert isinstance(prev, Items)
                    block = Items(prev.items + block.items, block.marker)
                elif blocks and isinstance(block, Table) and isinstance(blocks[-1], Table) and \
                        blocks[-1].header == block.header:
                    prev_t = blocks.pop()
                    assert isinstance(prev_t, Table)
                    block = Table(block.header, prev_t.rows + block.rows, block.widths)
                blocks.append(block)
            out.append(blocks)
        return out

    # ----- safety ----------------------------------------------------------------------------------

    def safety(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """General, category-specific and interlock-derived warnings."""
        rng = self.rng("safety")
        cat = self.lex.cat
        intro = rng.choice([
            f"Read these safety instructions carefully before using the {self.appliance}. Failure to follow "
            "them may result in fire, electric shock, serious injury or damage to property.",
            "To reduce the risk of fire, electric shock or injury, always follow the basic safety precautions "
            "below.",
            f"Your safety is important to us. Please observe the following instructions when using this "
            f"{self.appliance}.",
            "The following warnings protect you and others from injury and prevent damage to the appliance.",
        ])
        general = [t for t in catalog.GENERIC_SAFETY if rng.random() < 0.7 and catalog.suits(t, cat)] \
            or list(catalog.GENERIC_SAFETY[:5])
        specific = list(cat.safety)
        rng.shuffle(specific)
        if self.signal_words and specific:
            words = ["WARNING", "CAUTION"]
            specific = [f"{words[k % 2] if rng.random() < 0.5 else 'WARNING'}: {t}" if k < 3 else t
                        for k, t in enumerate(specific)]
        derived = self.interlock_warnings(rng)
        sections: list[Section] = [("", [Paragraph(intro)])]
        sections.append((rng.choice(["General safety", "General safety instructions", "Basic precautions"]),
                         [self.items(general)]))
        if specific:
            sections.append((rng.choice([f"Using your {self.appliance} safely", f"{cap(self.appliance)} safety",
                                         "Specific safety instructions", "Appliance-specific warnings"]),
                             [self.items(specific)]))
        if derived:
            sections.append((rng.choice(["Safety interlocks", "Protective functions", "Built-in safety features"]),
                             [self.items(derived)]))
        sections.append(("", [Paragraph(rng.choice(["SAVE THESE INSTRUCTIONS", "Keep these instructions.",
                                                   "SAVE THESE INSTRUCTIONS FOR FUTURE USE"]), "note")]))
        return self.distribute(sections, len(pages))

    def interlock_warnings(self, rng: random.Random) -> list[str]:
        """Warnings derived from the guards, interlocks and rules of the HAG."""
        lex = self.lex
        out: list[str] = []
        for pid in self.start_guard_parts():
            closed = lex.atom(pid, self.start_guard_parts()[pid])
            other = lex.atom(pid, self.start_guard_parts()[pid], negate=True)
            out.append(sentence(rng.choice([
                f"The {self.appliance} only operates when {closed}. Never try to operate it while {other}, "
                f"and never tamper with the interlock of {lex.the(pid)}",
                f"{cap(lex.activity)} can only start when {closed}. Do not attempt to defeat this safety "
                "interlock",
            ])))
        for lock in lex.interlocks():
            when = lex.condition(lock.get("when"))
            blocked = lex.blocked_phrase(lock)
            singular = blocked.startswith("every") or len(lex.blocked(lock)) == 1
            verb = rng.choice(["is locked", "does not respond", "cannot be operated"] if singular
                              else ["are locked", "do not respond", "cannot be operated"])
            text = f"While {when}, {blocked} {verb}"
            if lock.get("message"):
                text += f": {lock['message']}"
            out.append(sentence(text))
        for rule in lex.rules():
            sets = rule.get("set") or {}
            if lex.status_var and str(sets.get(lex.status_var)) in ("paused", "idle", "finished"):
                parts = [c for c in (rule.get("when") or {}) if c in lex.parts]
                if parts:
                    clauses = lex.effect_clauses({"set": sets, "clear": rule.get("clear")}, rule.get("when"))
                    out.append(sentence(f"Safety feature: when {lex.condition(self.rule_condition(rule))}, "
                                        f"{join_words(clauses)}"))
        for vid, var in lex.variables.items():
            if "lock" in str(var.get("name", "")).lower() and "on" in [str(v) for v in var.get("values", [])]:
                how = lex.fix(vid, "on")
                undo = lex.fix(vid, "off")
                if how and not how.startswith("make sure"):
                    text = rng.choice([
                        f"Use the {lex.name(vid)} to stop children from operating the {self.appliance}: {how}",
                        f"When children are nearby, switch the {lex.name(vid)} on: {how}",
                    ])
                    if undo and undo != how:
                        text += f". To release it, {undo}"
                    elif undo:
                        text += "; do the same again to release it"
                    out.append(sentence(text))
        return out

    def start_guard_parts(self) -> dict[str, Any]:
        """Binary parts whose state is required to start the program: part -> required spec."""
        lex = self.lex
        out: dict[str, Any] = {}
        if not lex.status_var:
            return out
        conds: list[dict[str, Any]] = []
        for pid in lex.parts:
            for edge in lex.edges(pid):
                if str(((edge.get("effects") or {}).get("set") or {}).get(lex.status_var)) == "running":
                    conds.append(edge.get("requires") or {})
        for rule in lex.rules():
            if str((rule.get("set") or {}).get(lex.status_var)) == "running":
                conds.append(rule.get("when") or {})
        for cond in conds:
            for cid, spec in cond.items():
                if cid in lex.parts and lex.states(cid).get("type") == "binary" and cid not in out:
                    out[cid] = spec
        return out

    # ----- installation ----------------------------------------------------------------------------

    def installation(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """Unpacking, placement, electrical connection and first use."""
        rng = self.rng("installation")
        cat = self.lex.cat
        unpack = [t for t in catalog.UNPACKING if rng.random() < 0.75] or list(catalog.UNPACKING[:3])
        place = list(cat.placement) + [t for t in catalog.GENERIC_PLACEMENT
                                       if rng.random() < 0.6 and catalog.suits(t, cat)]
        size = (self.hag.get("appearance") or {}).get("size")
        if size and len(size) == 3:
            w, d, h = (round(float(v) * 100) for v in size)
            place.insert(0, rng.choice([
                f"The appliance measures {w} x {d} x {h} cm (width x depth x height). Choose a place with "
                "enough room around it.",
                f"Allow for the size of the appliance ({w} cm wide, {d} cm deep and {h} cm high) plus the "
                "clearances given below.",
            ]))
        elec = [t for t in catalog.ELECTRICAL if rng.random() < 0.7] or list(catalog.ELECTRICAL[:2])
        specs = (self.hag.get("instance") or {}).get("specs") or {}
        volt = next((str(v) for k, v in specs.items() if "volt" in str(k).lower()), None)
        if volt:
            elec.insert(0, f"Connect the appliance only to a {volt} supply.")
        first = list(cat.first_use) + [t for t in catalog.GENERIC_FIRST_USE if rng.random() < 0.6]
        initial = self.initial_settings()
        sections: list[Section] = [
            (rng.choice(["Unpacking", "Unpacking the appliance", "Removing the packaging"]), [self.items(unpack)]),
            (rng.choice(["Placement", "Choosing a location", "Where to place the appliance"]), [self.items(place)]),
            (rng.choice(["Electrical connection", "Connecting to the mains", "Power supply"]), [self.items(elec)]),
            (rng.choice(["Before first use", "First use", "Getting started"]), [self.items(first, steps=True)]),
        ]
        if initial:
            sections[-1][1].append(Paragraph(initial))
        if rng.random() < 0.5:
            sections[1], sections[2] = sections[2], sections[1]
        return self.distribute(sections, len(pages))

    def initial_settings(self) -> str:
        """One sentence naming how each stateful part is set when delivered."""
        lex = self.lex
        rng = self.rng("initial")
        phrases = []
        for pid, part in lex.parts.items():
            states = part.get("states") or {}
            if states.get("type") == "momentary" or states.get("initial") is None:
                continue
            label = lex.label(pid, states["initial"])
            if states.get("type") == "binary":
                phrases.append(f"{lex.the(pid)} is {label}")
            else:
                phrases.append(f"{lex.the(pid)} is set to {label}")
        if not phrases:
            return ""
        lead = rng.choice(["When the appliance is delivered,", "Factory settings:", "Initially,",
                           "When you first unpack it,"])
        return sentence(f"{lead} {join_words(phrases)}")

    # ----- product overview ------------------------------------------------------------------------

    def overview(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """The drawing, its caption and the numbered legend."""
        out = []
        lex = self.lex
        faces = {str((p.get("layout") or {}).get("face", "front")) for p in lex.parts.values()}
        for page in pages:
            rng = self.rng(page["number"])
            views = ["front"] + [f for f in ("top", "side", "inside") if f in faces]
            view_text = join_words([{"front": "the front", "top": "the top", "side": "the side",
                                     "inside": "the inside"}[v] for v in views])
            intro = rng.choice([
                f"The illustration shows {view_text} of the {self.appliance}. The numbers refer to the list below.",
                f"Get to know the parts of your {self.appliance}. Each number in the drawing marks one part.",
                f"The drawing below shows {view_text} of the appliance; the key names every numbered part.",
                f"Before using the {self.appliance}, identify its parts with the help of this diagram.",
            ])
            caption = rng.choice([f"Fig. 1 {cap(self.appliance)}, {view_text}", f"Figure 1: {cap(view_text)} view",
                                  f"{cap(self.appliance)} - parts and controls"])
            legend = []
            for pid, part in lex.parts.items():
                face = str((part.get("layout") or {}).get("face", "front"))
                suffix = "" if face == "front" else f" ({face})"
                legend.append((lex.callout[pid], f"{lex.name(pid)}{suffix}"))
            blocks: list[Block] = [Paragraph(intro), Figure("overview", 0.5, caption),
                                   Heading(rng.choice(["Key", "Legend", "Parts", "Parts and controls"]), 2),
                                   Legend(tuple(legend), self.legend_sep)]
            panel = str((self.hag.get("appearance") or {}).get("panel", "") or "")
            if panel in ("right", "left", "top", "bottom", "front"):
                where = {"right": "on the right-hand side of the front", "left": "on the left-hand side of the front",
                         "top": "along the top of the front", "bottom": "along the bottom of the front",
                         "front": "on the front"}[panel]
                blocks.append(Paragraph(rng.choice([f"The control panel is {where}.",
                                                    f"All controls are grouped on a panel {where}."])))
            out.append(blocks)
        return out

    # ----- operating instructions ------------------------------------------------------------------

    def operating(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """For each part on each page: what it is, its settings, how to use it, guards and effects."""
        lex = self.lex
        object_page = self.object_page(pages)
        program_page = self.program_page(pages)
        out = []
        for index, page in enumerate(pages):
            rng = self.rng(page["number"])
            number = page["number"]
            parts = [pid for pid, p in lex.parts.items() if number in (p.get("pages") or [])]
            blocks: list[Block] = []
            if index == 0:
                ref = f" on page {self.overview_page}" if self.overview_page else ""
                blocks.append(Paragraph(rng.choice([
                    f"This section explains every control of the {self.appliance}. The numbers in brackets refer "
                    f"to the product overview{ref}.",
                    f"The following pages describe how to operate each part. Numbers refer to the drawing{ref}.",
                    f"Each control is described below with its settings and how to use it (see the "
                    f"overview{ref}).",
                ])))
            self.rules_told = set()
            for pid in parts:
                blocks.extend(self.part_section(pid, rng))
            locks = self.page_interlocks(parts, rng)
            if locks:
                blocks.append(Heading(rng.choice(["Locks and safety functions", "Interlocks", "Blocked controls"]), 2))
                blocks.append(self.items(locks))
            if number == program_page:
                blocks.extend(self.program_section(rng))
            if number == object_page:
                blocks.extend(self.object_section(rng))
            out.append(blocks)
        return out

    def part_section(self, pid: str, rng: random.Random) -> list[Block]:
        """The blocks describing one part."""
        lex = self.lex
        part = lex.parts[pid]
        states = part.get("states") or {}
        gtype = states.get("type")
        what = self.what_it_is(pid, rng)
        if gtype == "display":
            return [Heading(self.part_heading(pid), 2), Paragraph(" ".join([what] + self.display_sentences(pid, rng)))]
        settings = self.settings_sentences(pid, rng)
        self.part_voice = None
        self.part_voice = self.imperative(rng)
        how = self.how_to_sentences(pid, rng)
        self.part_voice = None
        guards = self.common_guard(pid, rng) + self.guard_sentences(pid, rng)
        effects = self.rule_sentences(pid, rng)
        blocks: list[Block] = [Heading(self.part_heading(pid), 2)]
        first = " ".join([what] + settings)
        blocks.append(Paragraph(first))
        fmt = self.op_format if self.op_format != "mixed" else rng.choice(["prose", "steps"])
        if how:
            if fmt == "steps" and len(how) > 1:
                blocks.append(self.items(how, steps=gtype != "momentary"))
            else:
                blocks.append(Paragraph(" ".join(how)))
        tail = guards + effects
        if rng.random() < 0.5:
            tail = effects + guards
        if tail:
            if fmt == "steps" and len(tail) > 1 and rng.random() < 0.5:
                blocks.append(self.items(tail))
            else:
                blocks.append(Paragraph(" ".join(tail)))
        return blocks

    def what_it_is(self, pid: str, rng: random.Random) -> str:
        """'The timer knob (3) is a rotary knob on the right of the front panel, near the bottom.'"""
        lex = self.lex
        part = lex.parts[pid]
        kind = str(part.get("kind", "other"))
        noun = KIND_NOUN.get(kind, "part")
        where = self.where(part)
        n = lex.callout[pid]
        article = "an" if noun[:1] in "aeiou" else "a"
        text = rng.choice([
            f"{cap(lex.the(pid))} ({n}) is {article} {noun} {where}.",
            f"{cap(lex.the(pid))} is {article} {noun} {where} (item {n} in the overview).",
            f"You will find {lex.the(pid)} ({n}), {article} {noun}, {where}.",
        ])
        aliases = [a for a in part.get("aliases") or [] if str(a).lower() != lex.name(pid).lower()]
        if aliases:
            text += " " + rng.choice([f"It is also called the {join_words(aliases, 'or')}.",
                                      f"This manual also refers to it as the {join_words(aliases, 'or')}."])
        if part.get("description"):
            text += " " + sentence(str(part["description"]))
        return text

    def display_sentences(self, pid: str, rng: random.Random) -> list[str]:
        """What a display shows and when it is lit; it has no action of its own."""
        lex = self.lex
        part = lex.parts[pid]
        shown = []
        for cid in part.get("shows") or []:
            if cid == lex.status_var:
                shown.append(f"the {lex.activity} status")
            elif cid in lex.parts:
                shown.append(f"the setting of {lex.the(cid)}")
            else:
                shown.append(lex.the(cid))
        out = [rng.choice([f"It shows {join_words(shown)}.", f"{cap(lex.the(pid))} reads out {join_words(shown)}.",
                           f"Here you can read {join_words(shown)}."])]
        lit = lex.condition(part.get("lit") or {})
        if lit:
            out.append(rng.choice([f"It is lit only while {lit}.", f"The display stays dark unless {lit}."]))
        out.append(rng.choice(["It only shows information; it is not a control.",
                               "The display has no buttons of its own; use the controls described on these pages."]))
        return out

    def where(self, part: dict[str, Any]) -> str:
        """Position words from the part's layout."""
        layout = part.get("layout") or {}
        face = str(layout.get("face", "front"))
        try:
            cx = float(layout.get("x", 0.5)) + float(layout.get("w", 0)) / 2
            cy = float(layout.get("y", 0.5)) + float(layout.get("h", 0)) / 2
            area = float(layout.get("w", 0)) * float(layout.get("h", 0))
        except (TypeError, ValueError):
            cx, cy, area = 0.5, 0.5, 0.0
        horiz = "on the left of" if cx < 0.34 else ("in the middle of" if cx < 0.66 else "on the right of")
        vert = "near the top" if cy < 0.34 else ("halfway down" if cy < 0.66 else "near the bottom")
        if face == "front":
            if area > 0.25:
                across = "left-hand" if cx < 0.42 else "right-hand" if cx > 0.58 else ""
                height = "upper" if cy < 0.42 else "lower" if cy > 0.58 else ""
                region = " ".join(w for w in (height, across) if w)
                return f"covering the {region} part of the front" if region else "covering most of the front"
            return f"{horiz} the front, {vert}"
        if face == "top":
            depth = "back" if cy < 0.4 else ("front" if cy > 0.6 else "middle")
            across = "left" if cx < 0.34 else ("right" if cx > 0.66 else "centre")
            spot = "in the centre" if (depth, across) == ("middle", "centre") else \
                f"at the {depth}" + ("" if across == "centre" else f" {across}") if depth != "middle" else \
                f"on the {across}"
            return f"on the top of the appliance, {spot}"
        if face == "side":
            return f"on the side of the appliance, {vert}"
        if face == "inside":
            return "inside the appliance"
        return f"on the {face}"

    # states, operation, guards, effects ----------------------------------------------------------

    def chain(self, pid: str, action: str) -> tuple[list[str], bool]:
        """Node ids in the order one action walks them from the initial node; True if it wraps."""
        lex = self.lex
        states = lex.states(pid)
        nxt: dict[str, str] = {}
        for edge in lex.edges(pid):
            if edge.get("action") == action and edge.get("from") is not None and str(edge["from"]) not in nxt:
                nxt[str(edge["from"])] = str(edge["to"])
        start = str(states.get("initial", lex.nodes(pid)[0]["id"] if lex.nodes(pid) else ""))
        order = [start]
        while order[-1] in nxt and nxt[order[-1]] not in order:
            order.append(nxt[order[-1]])
        wraps = order[-1] in nxt and nxt[order[-1]] == order[0]
        return order, wraps

    def rotation(self, pid: str) -> dict[str, Any]:
        """Increase direction, step angle, wrap and one-way facts of a rotary part."""
        lex = self.lex
        nodes = lex.nodes(pid)
        ids = [str(n["id"]) for n in nodes]
        inc, step, wrap, back = "clockwise", None, False, False
        for edge in lex.edges(pid):
            if edge.get("action") != "rotate":
                continue
            a, b = str(edge.get("from")), str(edge.get("to"))
            if a in ids and b in ids:
                ia, ib = ids.index(a), ids.index(b)
                if ib == ia + 1:
                    inc, step = str(edge.get("direction", "clockwise")), edge.get("angle", step)
                elif ib == ia - 1:
                    back = True
                elif ia == len(ids) - 1 and ib == 0:
                    wrap = True
        dec = "counterclockwise" if inc == "clockwise" else "clockwise"
        return {"inc": inc, "dec": dec, "step": step, "wrap": wrap, "one_way": not back}

    def settings_sentences(self, pid: str, rng: random.Random) -> list[str]:
        """What states the part has."""
        lex = self.lex
        states = lex.states(pid)
        gtype = states.get("type")
        nodes = lex.nodes(pid)
        labels = [str(n.get("label", n["id"])) for n in nodes]
        init = lex.label(pid, states.get("initial")) if states.get("initial") is not None else None
        if gtype == "binary":
            return [rng.choice([
                f"It has two positions, {labels[0]} and {labels[1]}; it is {init} when the appliance is delivered.",
                f"Its two states are {labels[0]} and {labels[1]} (initially {init}).",
                f"It is either {labels[0]} or {labels[1]}; the starting position is {init}.",
            ])]
        if gtype == "discrete":
            return [rng.choice([
                f"It offers {len(labels)} settings: {join_words(labels)}. The default setting is {init}.",
                f"The available settings are {join_words(labels)} (default: {init}).",
                f"You can choose between {join_words(labels, 'and')}; {init} is selected at first.",
            ])]
        if gtype == "continuous":
            values = [n.get("value") for n in nodes]
            quantity = str(states.get("quantity", "setting")).replace("_", " ")
            out = []
            if values and all(isinstance(v, (int, float)) for v in values):
                steps = {round(float(values[k + 1]) - float(values[k]), 6) for k in range(len(values) - 1)}
                step_text = f" {lex.step_text(pid, steps.pop())}" if len(steps) == 1 else ""
                rng_text = f"from {num(values[0])} to {lex.value_text(pid, values[-1])}"
                out.append(rng.choice([
                    f"It sets the {quantity} {rng_text}{step_text}.",
                    f"The {quantity} can be set {rng_text}{step_text}.",
                    f"Its range is {rng_text}{step_text}.",
                ]))
            out.append(rng.choice([f"The positions are marked {join_words(labels)}.",
                                   f"Markings: {', '.join(labels)}.",
                                   f"The scale reads {join_words(labels)}."]))
            out.append(rng.choice([f"It starts at {init}.", f"Its initial position is {init}.",
                                   f"When delivered it is at {init}."]))
            return out
        return []

    def how_to_sentences(self, pid: str, rng: random.Random) -> list[str]:
        """How to operate the part, from its edges."""
        lex = self.lex
        states = lex.states(pid)
        gtype = states.get("type")
        edges = lex.edges(pid)
        actions = [str(e.get("action")) for e in edges]
        common = self.common_requires(edges)
        out: list[str] = []
        if gtype == "momentary":
            counters, rest = self.counter_groups(edges)
            out = [self.counter_sentence(pid, group, rng, common is None) for group in counters]
            out += [self.momentary_sentence(pid, edge, rng, common is None) for edge in rest]
        elif gtype == "continuous" or (gtype == "discrete" and actions and all(a == "rotate" for a in actions)):
            out = self.rotary_sentences(pid, rng)
        elif gtype == "discrete" and actions and all(a == "press" for a in actions):
            out = self.cycle_sentences(pid, rng)
        elif gtype == "discrete" and actions and all(a == "set" for a in actions):
            labels = [lex.label(pid, n["id"]) for n in lex.nodes(pid)]
            verb = "Slide" if lex.part_kind(pid) == "slider" else "Set"
            out = [rng.choice([
                f"{verb} {lex.the(pid)} directly to the position you want: {join_words(labels, 'or')}.",
                f"To change the setting, move {lex.the(pid)} to {join_words(labels, 'or')}.",
            ])]
        else:
            out = [self.edge_sentence(pid, edge, rng, common is None) for edge in edges]
        return [s for s in out if s]

    def common_guard(self, pid: str, rng: random.Random) -> list[str]:
        """The guard shared by all of a part's edges, as one sentence."""
        lex = self.lex
        common = self.common_requires(lex.edges(pid))
        cond = lex.condition(common) if common else ""
        if not cond:
            return []
        return [rng.choice([f"{cap(lex.the(pid))} can only be used when {cond}.",
                            f"It only responds while {cond}.",
                            f"Note: {lex.the(pid)} can only be operated when {cond}."])]

    def common_requires(self, edges: list[dict[str, Any]]) -> dict[str, Any] | None:
        """The `requires` shared by every edge, or None when they differ or are absent."""
        reqs = [e.get("requires") for e in edges]
        if not reqs or any(r is None for r in reqs):
            return None
        first = reqs[0]
        return first if all(r == first for r in reqs) else None

    def edge_sentence(self, pid: str, edge: dict[str, Any], rng: random.Random, with_requires: bool) -> str:
        """One sentence for a state-changing edge of a binary or irregular part."""
        lex = self.lex
        action = str(edge.get("action"))
        to_label = lex.label(pid, edge.get("to"))
        from_label = lex.label(pid, edge.get("from"))
        phrase = lex.action_phrase(pid, edge)
        implied = {"open": "open", "close": "closed", "lift": "up", "lower": "down"}.get(action) == to_label.lower() \
            or "switch it" in phrase
        effects = lex.effect_clauses(edge.get("effects"), edge.get("when"))
        if self.imperative(rng):
            text = cap(phrase) + ("" if implied else f" (position: {to_label})")
            if edge.get("when"):
                text = f"{cap(rng.choice(['when', 'if', 'while']))} {lex.condition(edge['when'])}, {phrase}"
            if effects:
                text += f"; {join_words(effects)}"
        else:
            gerund = GERUND.get(action, action + "ing")
            options = [f"{cap(gerund)} {lex.the(pid)} changes it from {from_label} to {to_label}"]
            if not implied:
                options.append(f"{cap(lex.the(pid))} goes from {from_label} to {to_label} when it is "
                               f"{PARTICIPLE.get(action, action)}")
            else:
                options.append(f"{cap(lex.the(pid))} can be {PARTICIPLE.get(action, action)} "
                               f"({from_label} to {to_label})")
            text = rng.choice(options)
            if effects:
                text += f", and {join_words(effects)}"
        text = sentence(text)
        return text + self.requires_text(edge, rng) if with_requires else text

    def requires_text(self, edge: dict[str, Any], rng: random.Random) -> str:
        """' This only works when ... Otherwise ...' for an edge's guard."""
        lex = self.lex
        req = edge.get("requires")
        if not req:
            return ""
        cond = lex.condition(req)
        if not cond:
            return ""
        text = " " + rng.choice([f"This only works when {cond}.", f"This is only possible if {cond}.",
                                 f"Make sure that {cond} first."])
        if edge.get("message"):
            text += " " + rng.choice([f"Otherwise the appliance does not respond ({edge['message']}).",
                                      f"If not: {edge['message']}.",
                                      f"If nothing happens: {edge['message']}."])
        return text

    def momentary_sentence(self, pid: str, edge: dict[str, Any], rng: random.Random, with_requires: bool) -> str:
        """One sentence for a push-button edge."""
        lex = self.lex
        action = str(edge.get("action", "press"))
        phrase = lex.action_phrase(pid, edge)
        effects = join_words(lex.effect_clauses(edge.get("effects"), edge.get("when"))) or "nothing else changes"
        when = lex.condition(edge.get("when")) if edge.get("when") else ""
        passive = f"{lex.the(pid)} is {PARTICIPLE.get(action, action)}"
        if action == "hold":
            passive += f" for {duration_words(edge.get('duration', '3s'))}"
        if self.imperative(rng):
            options = [f"{phrase}: {effects}", f"{phrase} and {effects}"]
            if when:
                options = [f"{rng.choice(['while', 'when', 'if'])} {when}, {phrase}: {effects}",
                           f"{phrase} while {when}; {effects}"]
        else:
            options = [f"when you {phrase}, {effects}", f"{effects} when {passive}"]
            if when:
                options = [f"if you {phrase} while {when}, {effects}", f"{effects} when {passive} while {when}",
                           f"while {when}, {effects} as soon as {passive}"]
        text = sentence(rng.choice(options))
        return text + self.requires_text(edge, rng) if with_requires else text

    def counter_groups(self, edges: list[dict[str, Any]]) -> tuple[list[list[dict[str, Any]]], list[dict[str, Any]]]:
        """Edges that step one numeric component up or down by a fixed amount, grouped; and the rest.

        A group shares the action, the stepped component, the step, the other `when` conditions and
        the guard, e.g. the 9 edges 'press -: level 9 -> 8, 8 -> 7, ...' of one cooking zone.
        """
        groups: dict[str, list[dict[str, Any]]] = {}
        rest: list[dict[str, Any]] = []
        for edge in edges:
            sets = (edge.get("effects") or {}).get("set") or {}
            when = edge.get("when") or {}
            key = None
            if len(sets) == 1 and not (edge.get("effects") or {}).get("append") and \
                    not (edge.get("effects") or {}).get("clear"):
                (cid, after), = sets.items()
                delta = self.step_delta(cid, when.get(cid), after)
                if delta:
                    others = {k: v for k, v in when.items() if k != cid}
                    key = repr((edge.get("action"), cid, delta, sorted(others.items(), key=str),
                                edge.get("requires"), edge.get("message"), edge.get("duration")))
            if key is None:
                rest.append(edge)
            else:
                groups.setdefault(key, []).append(edge)
        counters = [g for g in groups.values() if len(g) >= 3]
        for group in groups.values():
            if len(group) < 3:
                rest.extend(group)
        rest.sort(key=edges.index)
        return counters, rest

    def step_delta(self, cid: str, before: Any, after: Any) -> float:
        """after - before for numbers, else the distance in the component's value list (0 if unknown)."""
        if before is None or isinstance(before, (list, dict)):
            return 0.0
        try:
            return float(str(after)) - float(str(before))
        except (TypeError, ValueError):
            pass
        domain = [str(v) for v in self.lex.domain(cid) or []]
        if str(before) in domain and str(after) in domain:
            return float(domain.index(str(after)) - domain.index(str(before)))
        return 0.0

    def counter_sentence(self, pid: str, group: list[dict[str, Any]], rng: random.Random,
                         with_requires: bool) -> str:
        """'While the selected zone is fl, press the plus key to raise the power level by one step (up to 9).'"""
        lex = self.lex
        first = group[0]
        (cid, _), = ((first.get("effects") or {}).get("set") or {}).items()
        values = [((e.get("effects") or {}).get("set") or {})[cid] for e in group]
        delta = self.step_delta(cid, (first.get("when") or {})[cid], values[0])
        others = {k: v for k, v in (first.get("when") or {}).items() if k != cid}
        cond = lex.condition(others) if others else ""
        up = delta > 0
        try:
            numbers = [float(str(v)) for v in values]
            limit = num(max(numbers) if up else min(numbers))
            amount = "one step" if abs(delta) == 1 else f"{num(abs(delta))}"
        except ValueError:
            domain = [str(v) for v in lex.domain(cid) or []]
            ranks = sorted((domain.index(str(v)), str(v)) for v in values if str(v) in domain)
            limit = lex.label(cid, (ranks[-1] if up else ranks[0])[1]) if ranks else "the limit"
            amount = "one step" if abs(delta) == 1 else f"{num(abs(delta))} steps"
        name = lex.name(cid)
        phrase = lex.action_phrase(pid, first)
        way = "up" if up else "down"
        if self.imperative(rng):
            text = f"{phrase} to {'raise' if up else 'lower'} the {name} by {amount} ({way} to {limit})"
        else:
            done = PARTICIPLE.get(str(first.get("action")), "pressed")
            text = f"each time {lex.the(pid)} is {done}, the {name} goes {way} by {amount} ({way} to {limit})"
        if cond:
            text = f"{rng.choice(['while', 'when'])} {cond}, {text}"
        text = sentence(text)
        return text + self.requires_text(first, rng) if with_requires else text

    def cycle_sentences(self, pid: str, rng: random.Random) -> list[str]:
        """A button that steps through settings."""
        lex = self.lex
        order, wraps = self.chain(pid, "press")
        labels = [lex.label(pid, n) for n in order]
        the = lex.the(pid)
        back = f", and then back to {labels[0]}" if wraps else ""
        if self.imperative(rng):
            out = [rng.choice([
                f"Press {the} repeatedly to step through the settings in this order: {', '.join(labels)}{back}.",
                f"Each time you press {the}, the next setting is selected: {', '.join(labels)}{back}.",
            ])]
        else:
            out = [rng.choice([
                f"Every press of {the} selects the next setting ({', then '.join(labels)}){back}.",
                f"Pressing {the} moves from one setting to the next in the order {', '.join(labels)}{back}.",
            ])]
        if not wraps and len(labels) > 1:
            out.append(f"At {labels[-1]} further presses have no effect.")
        if len(labels) >= 3:
            k = rng.randint(2, len(labels) - 1)
            out.append(rng.choice([
                f"For example, pressing it {_seq_example(k)} from {labels[0]} selects {labels[k]}.",
                f"Starting from {labels[0]}, {k} presses give {labels[k]}.",
            ]))
        return out

    def rotary_sentences(self, pid: str, rng: random.Random) -> list[str]:
        """A knob or dial turned by angles."""
        lex = self.lex
        rot = self.rotation(pid)
        nodes = lex.nodes(pid)
        labels = [lex.label(pid, n["id"]) for n in nodes]
        the = lex.the(pid)
        inc, dec, step = rot["inc"], rot["dec"], rot["step"]
        gtype = lex.states(pid).get("type")
        quantity = str(lex.states(pid).get("quantity", "setting")).replace("_", " ")
        out: list[str] = []
        if gtype == "continuous":
            up, up3 = f"to increase the {quantity}", f"increases the {quantity}"
            down, down3 = "to reduce it", "reduces it"
        else:
            up, up3 = f"to move from {labels[0]} towards {labels[-1]}", \
                f"moves it from {labels[0]} towards {labels[-1]}"
            down, down3 = "to go back", "moves it back"
        if rot["one_way"]:
            out.append(rng.choice([f"Turn {the} {inc} {up}. It turns {inc} only and cannot be turned back by hand.",
                                   f"{cap(the)} can only be turned {inc}; turning it {up3}."]))
        elif self.imperative(rng):
            out.append(f"Turn {the} {inc} {up} and {dec} {down}.")
        else:
            out.append(rng.choice([f"Turning {the} {inc} {up3}; turning it {dec} {down3}.",
                                   f"{cap(the)} is turned {inc} {up} and {dec} {down}."]))
        if step is not None:
            out.append(rng.choice([f"Each click is {degrees(step)} of rotation.",
                                   f"The positions are {degrees(step)} apart.",
                                   f"One step corresponds to a rotation of {degrees(step)}."]))
            if len(labels) >= 3:
                k = rng.randint(2, min(len(labels) - 1, 6))
                out.append(rng.choice([
                    f"For example, turning it {inc} by {degrees(k * float(step))} from {labels[0]} selects "
                    f"{labels[k]}.",
                    f"To go from {labels[0]} to {labels[k]}, turn it {degrees(k * float(step))} {inc}.",
                ]))
        if rot["wrap"]:
            out.append(rng.choice([f"It turns all the way round: after {labels[-1]} it continues with {labels[0]}.",
                                   f"There is no end stop; {labels[-1]} is followed by {labels[0]}."]))
        elif not rot["one_way"] and len(labels) > 2:
            out.append(rng.choice([f"It stops at {labels[0]} and at {labels[-1]}.",
                                   f"The end positions are {labels[0]} and {labels[-1]}."]))
        return out

    def guard_sentences(self, pid: str, rng: random.Random) -> list[str]:
        """Interlocks that block this part, when there are only a few blocked parts."""
        lex = self.lex
        out = []
        for lock in lex.interlocks():
            if pid in lex.blocked(lock) and len(lex.blocked(lock)) <= 2:
                when = lex.condition(lock.get("when"))
                text = rng.choice([f"While {when}, {lex.the(pid)} is locked.",
                                   f"{cap(lex.the(pid))} does not respond while {when}."])
                if lock.get("message"):
                    text += " " + sentence(str(lock["message"]))
                out.append(text)
        return out

    def page_interlocks(self, parts: list[str], rng: random.Random) -> list[str]:
        """Interlocks blocking several of this page's parts, described once per page."""
        lex = self.lex
        out = []
        for lock in lex.interlocks():
            blocked = lex.blocked(lock)
            here = [p for p in parts if p in blocked]
            if not here or len(blocked) <= 2:
                continue
            when = lex.condition(lock.get("when"))
            plural = len(here) > 1 or any(lex.part_kind(p) == "key" for p in here) and len(here) > 1
            text = rng.choice([f"While {when}, {lex.names(here)} {'are' if plural else 'is'} locked",
                               f"{cap(lex.names(here))} {'do' if plural else 'does'} not respond while {when}"])
            text = sentence(text)
            if lock.get("message"):
                text += " " + sentence(str(lock["message"]))
            out.append(text)
        return out

    def rule_sentences(self, pid: str, rng: random.Random) -> list[str]:
        """Automatic behaviour (rules, program end) that involves this part."""
        lex = self.lex
        out = []
        for rule in lex.rules():
            if pid not in (rule.get("when") or {}) or rule.get("id") in self.rules_told:
                continue
            self.rules_told.add(str(rule.get("id")))
            clauses = lex.effect_clauses({"set": rule.get("set"), "clear": rule.get("clear")}, rule.get("when"))
            if not clauses:
                continue
            cond = lex.condition(self.rule_condition(rule))
            out.append(sentence(rng.choice([f"when {cond}, {join_words(clauses)}",
                                            f"{join_words(clauses)} automatically when {cond}",
                                            f"if {cond}, {join_words(clauses)}"])))
        program = lex.logic.get("program") or {}
        duration = program.get("duration") or {}
        if duration.get("part") == pid:
            out.append(self.program_summary(rng))
            finish = self.finish_clauses()
            if finish:
                out.append(sentence(f"When the time is up, {join_words(finish)}"))
        return out

    def initial_value(self, cid: str) -> Any:
        """The initial value of a part, variable or object (None if unknown)."""
        lex = self.lex
        if cid in lex.parts:
            return lex.states(cid).get("initial")
        if cid in lex.variables:
            return lex.variables[cid].get("initial")
        if cid in lex.objects:
            return lex.objects[cid].get("initial")
        return None

    def rule_condition(self, rule: dict[str, Any]) -> dict[str, Any]:
        """A rule's `when` without the guards that only stop it from firing twice (X is not <new X>)."""
        lex = self.lex
        sets = rule.get("set") or {}
        out = {}
        for cid, spec in (rule.get("when") or {}).items():
            if cid in sets:
                split = lex.allowed(cid, spec)
                if split is not None and [str(v) for v in split[1]] == [str(sets[cid])]:
                    continue
            out[cid] = spec
        return out or dict(rule.get("when") or {})

    def program_page(self, pages: list[dict[str, Any]]) -> int | None:
        """The operating page that explains the program duration (digits entry / fixed time)."""
        lex = self.lex
        program = lex.logic.get("program") or {}
        duration = program.get("duration") or {}
        if not program or duration.get("part"):
            return None
        var = duration.get("variable")
        for page in pages:
            for pid, part in lex.parts.items():
                if page["number"] in (part.get("pages") or []) and var and any(
                        var in ((e.get("effects") or {}).get("append") or {}) for e in lex.edges(pid)):
                    return page["number"]
        return pages[0]["number"] if pages else None

    def program_section(self, rng: random.Random) -> list[Block]:
        """How the program time is entered and what happens at its end."""
        lex = self.lex
        program = lex.logic.get("program") or {}
        duration = program.get("duration") or {}
        out: list[str] = []
        var = duration.get("variable")
        if var:
            name = lex.name(var)
            max_len = lex.variables.get(var, {}).get("max_length")
            if duration.get("format") == "mmss":
                limit = f" (up to {max_len} digits)" if max_len else ""
                out.append(rng.choice([
                    f"Enter the {name} as minutes and seconds{limit}: the last two digits are seconds. For example, "
                    f"1, 3, 0 sets 1 minute 30 seconds and 5, 0 sets 50 seconds.",
                    f"The {name} is typed in minutes and seconds{limit}; for example 2, 0, 0 means 2 minutes and "
                    f"4, 5 means 45 seconds.",
                ]))
            else:
                out.append(f"Enter the {name} with the keys" + (f" (up to {max_len} digits)." if max_len else "."))
            fix = lex.fix(var, {"not": ""})
            if fix:
                out.append(sentence(f"{fix}, then start {lex._bare_activity()}"))
        elif duration.get("value"):
            out.append(f"{cap(lex.activity)} always lasts {duration_words(str(duration['value']))}.")
        finish = self.finish_clauses()
        if finish:
            out.append(sentence(f"When {lex.activity} has finished, {join_words(finish)}"))
        if not out:
            return []
        heading = rng.choice(["Setting the time", "Entering the time"]) if var else \
            rng.choice(["Programme duration", "Duration"])
        return [Heading(heading, 2), Paragraph(" ".join(out))]

    def finish_clauses(self) -> list[str]:
        """What the program's end changes, leaving out the obvious status change to finished."""
        lex = self.lex
        finish = dict((lex.logic.get("program") or {}).get("on_finish") or {})
        sets = {k: v for k, v in (finish.get("set") or {}).items()
                if not (k == lex.status_var and str(v) == "finished")}
        finish["set"] = sets
        return lex.effect_clauses(finish)

    def object_page(self, pages: list[dict[str, Any]]) -> int | None:
        """The operating page that explains loading objects (where the access parts are)."""
        lex = self.lex
        if not lex.objects or not pages:
            return None
        access_parts = [cid for loc in lex.locations.values() for cid in (loc.get("access") or {}) if cid in lex.parts]
        for page in pages:
            for cid in access_parts:
                if page["number"] in (lex.parts[cid].get("pages") or []):
                    return page["number"]
        return pages[0]["number"]

    def object_section(self, rng: random.Random) -> list[Block]:
        """Steps for putting each object into its location(s)."""
        lex = self.lex
        blocks: list[Block] = []
        for oid, obj in lex.objects.items():
            locs = [str(v) for v in obj.get("locations") or []]
            start = str(obj.get("initial", locs[0] if locs else ""))
            for lid in locs:
                if lid == start:
                    continue
                loc = lex.locations.get(lid, {})
                access = loc.get("access") or {}
                steps = []
                closing = []
                for cid, spec in access.items():
                    initial = self.initial_value(cid)
                    split = lex.allowed(cid, spec)
                    holds = initial is not None and split is not None and \
                        str(initial) in [str(v) for v in split[0]]
                    if holds or (initial is not None and split is None and not lex.fix(cid, spec)):
                        clause = lex.atom(cid, spec)
                        if clause:
                            steps.append(sentence(f"make sure {clause}"))
                    elif lex.fix(cid, spec):
                        steps.append(sentence(lex.fix(cid, spec)))
                        if cid in lex.parts and initial is not None:
                            back = lex.fix(cid, initial)
                            if back:
                                closing.insert(0, sentence(back))
                obj_name = lex.name(oid)
                start_name = lex.name(start) if start else ""
                pick = rng.choice([f"Pick up the {obj_name}", f"Take the {obj_name}"])
                steps.append(sentence(pick + (f" from the {start_name}" if start_name else "")))
                inside = " inside the appliance" if loc.get("inside") and "inside" not in lex.name(lid) else ""
                steps.append(sentence(rng.choice(["place", "put"]) +
                                      f" the {obj_name} {lex.prep(lid)} the {lex.name(lid)}{inside}"))
                steps.extend(closing)
                cond = lex.condition(access)
                heading = rng.choice([f"Putting the {lex.name(oid)} {lex.prep(lid)} the {lex.name(lid)}",
                                      f"Loading the {lex.name(lid)}", f"Using the {lex.name(lid)}"])
                blocks.append(Heading(cap(heading), 2))
                if cond:
                    blocks.append(Paragraph(rng.choice([
                        f"The {lex.name(lid)} can only be reached when {cond}.",
                        f"You can reach the {lex.name(lid)} only while {cond}.",
                    ])))
                blocks.append(self.items(steps, steps=True))
        return blocks

    # ----- programs and settings -------------------------------------------------------------------

    def programs(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """Settings tables of the discrete and continuous parts, plus tips."""
        lex = self.lex
        rng = self.rng("programs")
        header = rng.choice([("Control", "Setting", "Value", "Angle", "How to select"),
                             ("Control", "Position", "Value", "Dial angle", "Operation"),
                             ("Control", "Label", "Value", "Angle", "To select")])
        tips = list(lex.cat.tips) + [t for t in catalog.GENERIC_TIPS if rng.random() < 0.5]
        out = []
        assigned = {page["number"]: [pid for pid, p in lex.parts.items()
                                     if page["number"] in (p.get("pages") or [])
                                     and (p.get("states") or {}).get("type") in ("discrete", "continuous")]
                    for page in pages}
        if not any(assigned.values()):
            assigned[pages[-1]["number"]] = [pid for pid, p in lex.parts.items()
                                             if (p.get("states") or {}).get("type") in ("discrete", "continuous")]
        for index, page in enumerate(pages):
            prng = self.rng(page["number"])
            blocks: list[Block] = []
            parts = assigned[page["number"]]
            if index == 0 and not parts:
                later = next((pg["number"] for pg in pages if assigned[pg["number"]]), None)
                if later:
                    blocks.append(Paragraph(prng.choice([
                        f"The table on page {later} lists every position of each control with its value and "
                        "the angle or number of presses needed to reach it from the default setting.",
                        f"See page {later} for the settings of each control.",
                    ])))
            elif index == 0:
                blocks.append(Paragraph(prng.choice([
                    "The table lists every position of each control with its value and the angle or number of "
                    "presses needed to reach it from the default setting.",
                    "Use this chart to choose the right setting. Angles are measured from the starting position.",
                    "Each control and its settings are listed below.",
                ])))
            for pid in parts:
                blocks.append(Heading(self.part_heading(pid), 2))
                rows = [row[1:] for row in self.setting_rows(pid)]
                keep = [0] + [c for c in (1, 2) if any(r[c] != "-" for r in rows)] + [3]
                widths = (0.26, 0.22, 0.18, 0.34)
                blocks.append(Table(tuple(header[1:][c] for c in keep), tuple(tuple(r[c] for c in keep) for r in rows),
                                    tuple(widths[c] for c in keep)))
            if index == 0 or not parts:
                extra = self.program_summary(prng)
                if extra:
                    blocks.append(Paragraph(extra))
            tip_page = next((k for k, pg in enumerate(pages) if not assigned[pg["number"]]), len(pages) - 1)
            if index == tip_page and tips:
                blocks.append(Heading(prng.choice(["Tips", "Useful tips", "Recommendations"]), 2))
                blocks.append(self.items(tips if not parts else tips[:3]))
            out.append(blocks)
        return out

    def setting_rows(self, pid: str) -> list[tuple[str, str, str, str, str]]:
        """One table row per state of a discrete/continuous part."""
        lex = self.lex
        states = lex.states(pid)
        nodes = lex.nodes(pid)
        edges = lex.edges(pid)
        actions = {str(e.get("action")) for e in edges}
        init = str(states.get("initial"))
        name = lex.name(pid)
        rows = []
        presses: dict[str, int] = {}
        if actions == {"press"}:
            order, _ = self.chain(pid, "press")
            presses = {n: k for k, n in enumerate(order)}
        rot = self.rotation(pid) if "rotate" in actions else None
        init_angle = next((n.get("angle") for n in nodes if str(n["id"]) == init), 0) or 0
        for node in nodes:
            nid = str(node["id"])
            label = str(node.get("label", nid))
            value = lex.value_text(pid, node["value"]) if node.get("value") is not None else "-"
            angle = degrees(node["angle"]) if node.get("angle") is not None else "-"
            if nid == init:
                how = "default"
            elif presses:
                k = presses.get(nid)
                how = f"press {_seq_example(k)}" if k is not None else "-"
            elif rot and node.get("angle") is not None:
                diff = float(node["angle"]) - float(init_angle)
                direction = rot["inc"] if diff > 0 else rot["dec"]
                how = f"turn {degrees(abs(diff))} {direction}"
            elif "set" in actions:
                how = f"set to {label}"
            else:
                how = "-"
            rows.append((name, label, value, angle, how))
        return rows

    def program_summary(self, rng: random.Random) -> str:
        """How the program duration is set, for the settings page."""
        lex = self.lex
        program = lex.logic.get("program") or {}
        duration = program.get("duration") or {}
        if duration.get("part"):
            pid = duration["part"]
            unit = str(lex.states(pid).get("unit", "") or "")
            if lex.states(pid).get("type") == "continuous" and unit in ("min", "s", "h"):
                return rng.choice([f"The duration of {lex.activity} is set with {lex.the(pid)}.",
                                   f"Set the time with {lex.the(pid)}; {lex.activity} ends when it has run down."])
            return rng.choice([f"How long {lex.activity} lasts depends on the setting of {lex.the(pid)} "
                               "(see the Value column).",
                               f"The duration of {lex.activity} follows from the position of {lex.the(pid)}."])
        if duration.get("variable"):
            var = duration["variable"]
            fmt = " in minutes and seconds" if duration.get("format") == "mmss" else ""
            return f"The {lex.name(var)} is entered{fmt} before starting; see the operating instructions."
        if duration.get("value"):
            return f"{cap(lex.activity)} lasts {duration_words(str(duration['value']))}."
        return ""

    # ----- cleaning --------------------------------------------------------------------------------

    def cleaning(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """Category-aware cleaning, maintenance and storage text."""
        lex = self.lex
        rng = self.rng("cleaning")
        cat = lex.cat
        clean = [t for t in catalog.GENERIC_CLEANING if rng.random() < 0.7 and catalog.suits(t, cat)] \
            or list(catalog.GENERIC_CLEANING[:1])
        clean += list(cat.cleaning)
        power = [pid for pid in lex.parts if lex.states(pid).get("type") == "binary"
                 and {str(n.get("label")).lower() for n in lex.nodes(pid)} == {"on", "off"}]
        if power:
            clean.insert(0, f"Switch the appliance off with {lex.the(power[0])} and unplug it before cleaning.")
        controls = [pid for pid in lex.parts if lex.part_kind(pid) in ("knob", "dial", "button", "key", "switch")]
        if controls:
            clean.append(rng.choice([
                "Wipe the control panel with a slightly damp cloth only; do not let water get behind "
                f"{lex.names(controls[:3])}.",
                f"Clean the controls ({lex.names(controls[:3])}) with a soft, slightly damp cloth.",
            ]))
        doors = [pid for pid in lex.parts if lex.part_kind(pid) in ("door", "lid")]
        for pid in doors[:1]:
            clean.append(rng.choice([f"Clean {lex.the(pid)} inside and out and check that it closes properly.",
                                     f"Wipe the inside of {lex.the(pid)} and its edges after use."]))
        maint = list(cat.maintenance) + [t for t in catalog.GENERIC_MAINTENANCE if rng.random() < 0.7]
        intro = rng.choice([
            f"Regular cleaning keeps your {self.appliance} in good condition and extends its life.",
            "Clean the appliance regularly and remove any food or dirt residues.",
            "Proper care ensures safe operation and good results.",
        ])
        sections: list[Section] = [("", [Paragraph(intro)]),
                                   (rng.choice(["Cleaning", "Cleaning the appliance", "Everyday cleaning"]),
                                    [self.items(clean)]),
                                   (rng.choice(["Maintenance", "Care and storage", "Maintenance and disposal"]),
                                    [self.items(maint)])]
        return self.distribute(sections, len(pages))

    # ----- troubleshooting -------------------------------------------------------------------------

    def troubleshooting(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """A problem / cause / solution table from the HAG's guards plus common faults."""
        rng = self.rng("troubleshooting")
        header = rng.choice([("Problem", "Possible cause", "Solution"), ("Symptom", "Cause", "What to do"),
                             ("Fault", "Reason", "Remedy")])
        rows = self.trouble_rows()
        cat_rows = list(self.lex.cat.trouble)
        rng.shuffle(cat_rows)
        generic = [r for r in catalog.GENERIC_TROUBLE if rng.random() < 0.7] or list(catalog.GENERIC_TROUBLE[:1])
        order = [generic[:1], rows, cat_rows, generic[1:]]
        all_rows = [tuple(r) for group in order for r in group]
        intro = rng.choice([
            "Before calling for service, check whether you can solve the problem yourself with the help of this "
            "table.",
            "Many problems are easy to solve. Check the table below before contacting customer service.",
            f"If your {self.appliance} does not work as expected, look for the problem in the table.",
        ])
        outro = rng.choice([
            f"If the problem persists, switch the appliance off, unplug it and contact customer service. Quote "
            f"the model number {self.model}.",
            f"If none of these solutions helps, contact an authorised service centre and give the model number "
            f"{self.model}.",
        ])
        sections: list[Section] = [("", [Paragraph(intro)]),
                                   ("", [Table(header, tuple(all_rows), (0.3, 0.33, 0.37))]),
                                   ("", [Paragraph(outro)])]
        return self.distribute(sections, len(pages))

    def trouble_rows(self) -> list[tuple[str, str, str]]:
        """Rows derived from requires guards, interlocks and pausing rules."""
        lex = self.lex
        rows: list[tuple[str, str, str]] = []
        seen: set[tuple[str, str]] = set()

        def add(problem: str, cause: str, solution: str) -> None:
            """Add one row unless it repeats an earlier problem and cause."""
            key = (problem, cause)
            if cause and solution and key not in seen:
                seen.add(key)
                rows.append((sentence(problem)[:-1], sentence(cause)[:-1], sentence(solution)[:-1]))

        act = lex.activity
        groups: dict[tuple[str, str, str, str], list[str]] = {}
        for pid in lex.parts:
            for edge in lex.edges(pid):
                req = edge.get("requires")
                if not req:
                    continue
                starts = lex.status_var and str(((edge.get("effects") or {}).get("set") or {})
                                                .get(lex.status_var)) == "running"
                action = str(edge.get("action"))
                for cid, spec in req.items():
                    cause = lex.atom(cid, spec, negate=True)
                    solution = lex.fix(cid, spec)
                    if edge.get("message") and len(req) == 1:
                        solution = f"{solution} ({edge['message']})" if solution else str(edge["message"])
                    key = ("start" if starts else "respond", action, cause, solution)
                    if pid not in groups.setdefault(key, []):
                        groups[key].append(pid)
        for (what, action, cause, solution), pids in groups.items():
            if what == "start":
                problem = f"{cap(act)} does not start when {lex.names(pids, 'or')} is " \
                          f"{PARTICIPLE.get(action, action)}"
            else:
                many = len(pids) > 1
                problem = f"{cap(lex.names(pids))} {'do' if many else 'does'} not respond"
            add(problem, cause, solution)
        for lock in lex.interlocks():
            subject, plural = lex.blocked_subject(lock)
            problem = f"{cap(subject)} {'do' if plural else 'does'} not respond"
            cause = lex.condition(lock.get("when"))
            fixes = [lex.fix(cid, {"not": spec}) for cid, spec in (lock.get("when") or {}).items()]
            solution = "; ".join(f for f in fixes if f) or str(lock.get("message", ""))
            add(problem, cause, solution)
        if lex.status_var:
            for rule in lex.rules():
                new = str((rule.get("set") or {}).get(lex.status_var))
                when = rule.get("when") or {}
                parts = {cid: spec for cid, spec in when.items() if cid in lex.parts}
                if not parts:
                    continue
                normal = any(str(lex.states(c).get("initial")) in lex.yes(c, s_) for c, s_ in parts.items())
                if new in ("paused", "idle", "finished") and not normal:
                    verb = {"paused": "pauses", "idle": "stops", "finished": "stops"}[new]
                    cause = lex.condition(parts)
                    solution = "; ".join(f for f in (lex.fix(c, {"not": s}) for c, s in parts.items()) if f)
                    resume = self.resume_hint()
                    if resume and new == "paused":
                        solution += f"; {resume}"
                    add(f"{cap(act)} {verb} unexpectedly", cause, solution)
                elif new == "running":
                    for cid, spec in parts.items():
                        add(f"{cap(act)} does not start", lex.atom(cid, spec, negate=True), lex.fix(cid, spec))
        return rows

    def resume_hint(self) -> str:
        """How paused operation continues: a button press or automatically."""
        lex = self.lex
        for pid, edge in lex.setters(lex.status_var or "", ["running"]):
            when = (edge.get("when") or {}).get(lex.status_var or "")
            if when is not None and "paused" in lex.yes(lex.status_var or "", when):
                return f"then {lex.action_phrase(pid, edge)} to resume"
        for rule in lex.rules():
            if str((rule.get("set") or {}).get(lex.status_var)) == "running":
                return f"{lex.activity} then continues automatically"
        return ""

    # ----- specifications --------------------------------------------------------------------------

    def specifications(self, pages: list[dict[str, Any]]) -> list[list[Block]]:
        """The specification table with dimensions and colour."""
        rng = self.rng("specifications")
        header = rng.choice([("Item", "Value"), ("Specification", ""), ("Parameter", "Data")])
        rows: list[tuple[str, str]] = [("Brand", self.brand), ("Model", self.model),
                                       ("Product", cap(self.appliance))]
        for key, value in ((self.hag.get("instance") or {}).get("specs") or {}).items():
            rows.append((str(key), num(value)))
        appearance = self.hag.get("appearance") or {}
        size = appearance.get("size")
        if size and len(size) == 3:
            w, d, h = (round(float(v) * 1000) for v in size)
            rows.append(("Dimensions (W x D x H)", f"{w} x {d} x {h} mm"))
        if appearance.get("color"):
            rows.append(("Colour", colour_name(str(appearance["color"]))))
        note = rng.choice(["Specifications are subject to change without notice.",
                           "The rating plate with the electrical data is on the back of the appliance.",
                           "In the interest of continuous improvement, technical data may change without notice."])
        sections: list[Section] = [("", [Table(header, tuple(rows), (0.5, 0.5))]), ("", [Paragraph(note, "small")])]
        return self.distribute(sections, len(pages))


def colour_name(hex_colour: str) -> str:
    """A rough colour name for '#rrggbb'."""
    text = hex_colour.lstrip("#")
    try:
        r, g, b = (int(text[k:k + 2], 16) / 255 for k in (0, 2, 4))
    except (ValueError, IndexError):
        return hex_colour
    high, low = max(r, g, b), min(r, g, b)
    light = (high + low) / 2
    if high - low < 0.12:
        return "white" if light > 0.88 else "silver" if light > 0.7 else "grey" if light > 0.35 else "black"
    if r >= g and r >= b:
        hue = "red" if g < 0.6 * r else "orange" if b < 0.5 * g else "pink"
    elif g >= r and g >= b:
        hue = "green"
    else:
        hue = "blue"
    return ("dark " if light < 0.3 else "light " if light > 0.75 else "") + hue


def build_pages(hag: dict[str, Any]) -> list[Page]:
    """The page model of a HAG's manual (title, blocks and footer of every page)."""
    return Writer(hag).build()


def page_texts(hag: dict[str, Any]) -> list[str]:
    """The plain text of each page of the manual, in page order (pure: same HAG, same text)."""
    return [page_to_text(page) for page in build_pages(hag)]
