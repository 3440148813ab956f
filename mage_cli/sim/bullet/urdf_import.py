"""Import a PartNet-Mobility style folder (`mobility.urdf` + `semantics.txt`) into pybullet and map
its links to the parts of a HAG.

`semantics.txt` has one line per link: `link_name joint_type semantic_label`, e.g. `link_0 hinge door`,
`link_1 slider drawer`, `link_2 hinge rotation_knob`. A link's label says which HAG part kinds it can
be (`link_kinds`: a `toggle_button` or `rocker_switch` is a switch, a `slider` a slide control, a
`lever` a lever or handle, a `rotation_knob` a knob or dial, a `pressing_button` a button or key,
a `slider_drawer` a drawer, ...), its joint type which motions it has; parts are matched to links of their kind whose joint
fits (`JOINTS`), links of the part's own kind before links that can stand in for it (a lid on a
`door` link), each in layout order: left to right, then top to bottom. Display parts have no
moving link and stay unmatched.

The body is placed like an `ApplianceScene`: centred on the origin, standing on z = 0, front towards
-y, so the canonical cameras of `render` and `render.part_boxes` work on an `ImportedScene` too.
PartNet-Mobility URDFs load z-up with their front towards -x, so the default `orientation` is
`PARTNET_ORIENTATION` (+90 degrees about z); pass (0, 0, 0, 1) for assets already facing -y.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, NamedTuple, Sequence

import numpy as np
import pybullet as p

from mage_cli.errors import MageError
from mage_cli.hag.model import Hag, Part

URDF_NAME = "mobility.urdf"
SEMANTICS_NAME = "semantics.txt"
PARTNET_ORIENTATION = (0.0, 0.0, 0.7071067811865476, 0.7071067811865476)  # +90 deg about z: front -x -> -y
COLUMN = 0.08  # parts whose normalised x centres differ by less than this count as one column


class PartNetError(MageError):
    """A PartNet-Mobility folder is missing files or has malformed ones."""


class Semantic(NamedTuple):
    """One line of semantics.txt."""

    link: str
    joint: str  # hinge | slider | free | heavy | static | ...
    label: str  # door, drawer, rotation_knob, button, ...


# label words -> the HAG part kinds such a link can be, best first; the first rule whose word is one
# of the label's `_`-separated words decides (so `toggle_button` is a switch, not a push button)
LABEL_RULES: tuple[tuple[frozenset[str], tuple[str, ...]], ...] = (
    (frozenset({"toggle", "switch", "rocker", "flip"}), ("switch",)),
    (frozenset({"lever"}), ("lever", "handle")),
    (frozenset({"knob", "dial"}), ("knob", "dial")),
    (frozenset({"button", "key", "pad"}), ("button", "key")),
    (frozenset({"drawer"}), ("drawer", "tray")),
    (frozenset({"lid", "cover"}), ("lid", "door")),
    (frozenset({"door"}), ("door", "lid")),
    (frozenset({"handle"}), ("handle", "lever")),
    (frozenset({"tray", "basket"}), ("tray", "drawer")),
    (frozenset({"slider", "fader", "slide"}), ("slider", "switch")),  # last: `slider_drawer` is a drawer
)
# part kinds -> the semantics.txt joint types (hinge: revolute, slider: prismatic) that can move like it
JOINTS: dict[str, frozenset[str]] = {
    "door": frozenset({"hinge"}), "lid": frozenset({"hinge", "slider"}),
    "knob": frozenset({"hinge", "slider"}), "dial": frozenset({"hinge", "slider"}),
    "button": frozenset({"slider", "hinge"}), "key": frozenset({"slider", "hinge"}),
    "switch": frozenset({"hinge", "slider"}), "slider": frozenset({"slider"}),
    "lever": frozenset({"hinge", "slider"}), "handle": frozenset({"hinge", "slider"}),
    "drawer": frozenset({"slider"}), "tray": frozenset({"slider"}),
}


def link_kinds(sem: "Semantic") -> tuple[str, ...]:
    """The part kinds a link can be, best first (() for bodies, turntables and unknown labels)."""
    words = set(sem.label.lower().replace("-", "_").split("_"))
    for rule_words, kinds in LABEL_RULES:
        if words & rule_words:
            return tuple(k for k in kinds if sem.joint in JOINTS[k])
    return ()


def parse_semantics(path: Path | str) -> list[Semantic]:
    """The lines of a semantics.txt; a MageError names the file and line when one is malformed."""
    path = Path(path)
    if not path.is_file():
        raise PartNetError("no semantics file", where=str(path),
                           fix="add semantics.txt with lines `link_name joint_type label`, e.g. `link_0 hinge door`")
    out = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = line.split()
        if len(fields) != 3:
            raise PartNetError(f"expected 3 fields `link_name joint_type label`, got {len(fields)}",
                               where=f"{path}:{number}", fix="write one `link_0 hinge door` style line per link")
        out.append(Semantic(*fields))
    if not out:
        raise PartNetError("semantics file is empty", where=str(path),
                           fix="add one `link_name joint_type label` line per link")
    return out



def _part_key(part: Part) -> tuple[float, float]:
    lay = part.layout
    if not lay:
        return (float("inf"), float("inf"))
    return (float(lay["x"]) + float(lay["w"]) / 2, float(lay["y"]) + float(lay["h"]) / 2)


def layout_order(keys: Mapping[str, tuple[float, float]]) -> list[str]:
    """Ids ordered left to right (columns of width COLUMN), then top to bottom."""
    return sorted(keys, key=lambda k: (round(keys[k][0] / COLUMN), keys[k][1], keys[k][0]))


def match_links(hag: Hag, semantics: Sequence[Semantic],
                positions: Mapping[str, tuple[float, float]] | None = None
                ) -> tuple[dict[str, str], list[str], list[str]]:
    """(part id -> link name, unmatched part ids, unused movable link names).

    `positions` gives each link's normalised (x right, y down) centre on the front; without it links
    keep their semantics.txt order."""
    order = {s.link: i for i, s in enumerate(semantics)}
    kinds = {s.link: link_kinds(s) for s in semantics}
    link_keys = dict(positions or {})
    taken: set[str] = set()
    mapping: dict[str, str] = {}
    unmatched: list[str] = []
    parts = {part.id: part for part in hag.parts}
    for pid in layout_order({pid: _part_key(part) for pid, part in parts.items()}):
        kind = parts[pid].kind
        candidates = [s.link for s in semantics if s.link not in taken and kind in kinds[s.link]]
        if positions is not None:
            known = {c: link_keys[c] for c in candidates if c in link_keys}
            candidates = layout_order(known) + [c for c in candidates if c not in known]
        else:
            candidates.sort(key=order.__getitem__)
        # a link of the part's own kind before one that can stand in for it; stable keeps layout order
        candidates.sort(key=lambda link: kinds[link].index(kind))
        if not candidates:
            unmatched.append(pid)
            continue
        mapping[pid] = candidates[0]
        taken.add(candidates[0])
    unused = [s.link for s in semantics if s.link not in taken and s.joint in ("hinge", "slider")]
    return mapping, unmatched, unused


def map_links(hag: Hag, semantics: Sequence[Semantic],
              positions: Mapping[str, tuple[float, float]] | None = None) -> dict[str, str]:
    """Part id -> link name, by kind in layout order (see `match_links` for what stays unmatched)."""
    return match_links(hag, semantics, positions)[0]


class ImportedScene:
    """A PartNet-Mobility asset in its own DIRECT client, with HAG parts mapped onto its links."""

    def __init__(self, folder: Path | str, hag: Hag, *, orientation: Sequence[float] = PARTNET_ORIENTATION,
                 client: int | None = None) -> None:
        self.folder = Path(folder)
        self.hag = hag
        urdf = self.folder / URDF_NAME
        if not urdf.is_file():
            raise PartNetError("no URDF", where=str(urdf),
                               fix=f"give a PartNet-Mobility folder holding {URDF_NAME} and {SEMANTICS_NAME}")
        self.semantics = parse_semantics(self.folder / SEMANTICS_NAME)
        self.own_client = client is None
        self.client = p.connect(p.DIRECT) if client is None else client
        try:
            self.body = p.loadURDF(str(urdf), [0, 0, 0], list(orientation), useFixedBase=True,
                                   flags=p.URDF_USE_MATERIAL_COLORS_FROM_MTL, physicsClientId=self.client)
        except p.error as err:
            self.close()
            raise PartNetError(f"pybullet cannot load the URDF ({err})", where=str(urdf),
                               fix="check the XML and that every mesh file it names exists") from None
        self.joint_index: dict[str, int] = {}
        self.limits: dict[str, tuple[float, float]] = {}
        self.joint_type: dict[str, int] = {}
        for j in range(p.getNumJoints(self.body, physicsClientId=self.client)):
            info = p.getJointInfo(self.body, j, physicsClientId=self.client)
            name = info[12].decode()
            self.joint_index[name] = j
            self.joint_type[name] = info[2]
            self.limits[name] = (float(info[8]), float(info[9]))
        missing = [s.link for s in self.semantics if s.link not in self.joint_index and s.joint in ("hinge", "slider")]
        if missing:
            self.close()
            raise PartNetError(f"semantics name links the URDF lacks: {', '.join(missing)}",
                               where=str(self.folder / SEMANTICS_NAME), fix="use the URDF's link names")
        self._place()
        self.mapping, self.unmatched, self.unused_links = match_links(hag, self.semantics, self._link_positions())
        self.parts: dict[str, Part] = {part.id: part for part in hag.parts if part.id in self.mapping}
        self.link_of: dict[str, int] = {pid: self.joint_index[link] for pid, link in self.mapping.items()}
        self.set_state(self.initial_state())

    # ----- placement
    def _aabb(self) -> tuple[np.ndarray, np.ndarray]:
        cid = self.client
        boxes = [p.getAABB(self.body, -1, physicsClientId=cid)]
        boxes += [p.getAABB(self.body, j, physicsClientId=cid) for j in range(p.getNumJoints(self.body, physicsClientId=cid))]
        lo = np.min([b[0] for b in boxes], axis=0)
        hi = np.max([b[1] for b in boxes], axis=0)
        return lo, hi

    def _place(self) -> None:
        """Joints to their lower limits, then centre the body on the origin standing on z = 0."""
        for name, j in self.joint_index.items():
            if self.joint_type[name] != p.JOINT_FIXED:
                p.resetJointState(self.body, j, self._lower(name), physicsClientId=self.client)
        pos, orn = p.getBasePositionAndOrientation(self.body, physicsClientId=self.client)
        lo, hi = self._aabb()
        shift = np.array([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]])
        p.resetBasePositionAndOrientation(self.body, (np.array(pos) + shift).tolist(), orn, physicsClientId=self.client)
        lo, hi = self._aabb()
        self.bounds = (lo, hi)
        self.dims = tuple(float(x) for x in hi - lo)

    def _link_positions(self) -> dict[str, tuple[float, float]]:
        """Normalised front-view centre (x right, y down) of every link."""
        lo, hi = self.bounds
        out = {}
        for name, j in self.joint_index.items():
            a, b = (np.array(v) for v in p.getAABB(self.body, j, physicsClientId=self.client))
            c = (a + b) / 2
            out[name] = (float((c[0] - lo[0]) / max(hi[0] - lo[0], 1e-9)),
                         float((hi[2] - c[2]) / max(hi[2] - lo[2], 1e-9)))
        return out

    # ----- joints
    def _lower(self, link: str) -> float:
        lo, hi = self.limits[link]
        return lo if hi >= lo else 0.0

    def _upper(self, link: str) -> float:
        lo, hi = self.limits[link]
        return hi if hi >= lo else 2 * np.pi

    def node_positions(self, part_id: str) -> list[float]:
        """Joint position per node: knobs/dials with node angles -> the angle; otherwise nodes evenly
        over the joint range (binary: first node = lower limit, second = upper limit)."""
        part, link = self.parts[part_id], self.mapping[part_id]
        if not part.nodes:
            return []
        revolute = self.joint_type[link] == p.JOINT_REVOLUTE
        if revolute and part.kind not in ("door", "lid") and all(n.angle is not None for n in part.nodes):
            return [float(np.radians(n.angle)) for n in part.nodes]
        lo, hi = self._lower(link), self._upper(link)
        n = len(part.nodes)
        return [lo + (hi - lo) * i / (n - 1) for i in range(n)] if n > 1 else [lo]

    def initial_state(self) -> dict[str, Any]:
        """The HAG's initial node of every mapped stateful part."""
        return {pid: part.initial for pid, part in self.parts.items() if part.stateful}

    def set_state(self, state: Mapping[str, Any]) -> None:
        """Move mapped parts' joints to node positions; momentary parts return to rest; others stay put."""
        for pid, part in self.parts.items():
            if pid not in state and part.stateful:
                continue
            node = state.get(pid)
            link = self.mapping[pid]
            ids = [n.id for n in part.nodes]
            if node is not None and node not in ids:
                raise KeyError(f"part {pid!r} has no node {node!r}")
            q = self.node_positions(pid)[ids.index(node)] if part.stateful and node is not None else self._lower(link)
            p.resetJointState(self.body, self.link_of[pid], q, physicsClientId=self.client)

    def joint_position(self, part_id: str) -> float:
        """Current joint position of a part's link."""
        return float(p.getJointState(self.body, self.link_of[part_id], physicsClientId=self.client)[0])

    def read_state(self) -> dict[str, Any]:
        """Mapped stateful parts -> the node nearest to their joint position."""
        out: dict[str, Any] = {}
        for pid, part in self.parts.items():
            if part.stateful and part.nodes:
                q = self.joint_position(pid)
                targets = self.node_positions(pid)
                out[pid] = part.nodes[int(np.argmin([abs(q - t) for t in targets]))].id
        return out

    def close(self) -> None:
        """Disconnect the client if this scene opened it."""
        if self.own_client and self.client is not None and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = None  # type: ignore[assignment]

    def __enter__(self) -> "ImportedScene":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def import_partnet(folder: Path | str, hag: Hag, **options: Any) -> ImportedScene:
    """Load a PartNet-Mobility folder and map `hag`'s parts onto it."""
    return ImportedScene(folder, hag, **options)
