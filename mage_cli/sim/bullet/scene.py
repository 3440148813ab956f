"""A procedural pybullet scene of one HAG appliance: a (hollow) body, one articulated link per part,
and one small body per object.

Each scene owns its own DIRECT client, so several scenes can coexist in one process. Joints are
only ever *set* (`resetJointState`), never simulated, so `set_state` / `read_state` are exact.
Display parts are flat textured panels whose image (`mage_cli.hag.display.display_lines`) follows
the values of the parts and variables they show. A schema_version 2 HAG without any layout is given a
plain panel first (`mage_cli.sim.bullet.autolayout`).
"""

from __future__ import annotations

import colorsys
import zlib
from typing import Any, Mapping

import numpy as np
import pybullet as p

from mage_cli.hag.display import display_lines, initial_values
from mage_cli.hag.model import Hag, Part
from mage_cli.sim.bullet import geometry as g
from mage_cli.sim.bullet.autolayout import auto_layout
from mage_cli.sim.bullet.display import DisplayTextures, texture_size

JOINT_TYPES = {"revolute": p.JOINT_REVOLUTE, "prismatic": p.JOINT_PRISMATIC, "fixed": p.JOINT_FIXED}
HELD_LIFT = 0.08  # metres above the location while the gripper holds an object
INSIDE_INSET = 0.03  # how far behind its door a part on the door's own face sits
FLOOR_RGBA = (0.78, 0.76, 0.72, 1.0)


def hex_rgba(color: str | None, default: str = "#b0b0b0") -> tuple[float, float, float, float]:
    """'#rrggbb' -> (r, g, b, 1) in 0..1."""
    text = (color or default).lstrip("#")
    if len(text) != 6:
        text = default.lstrip("#")
    return tuple(int(text[i:i + 2], 16) / 255 for i in (0, 2, 4)) + (1.0,)  # type: ignore[return-value]


def shade(rgba: tuple[float, ...], amount: float) -> tuple[float, float, float, float]:
    """Lighten (amount > 0) or darken (amount < 0) a colour; dark colours are lightened either way."""
    r, gg, b = rgba[:3]
    h, l, s = colorsys.rgb_to_hls(r, gg, b)
    l = min(1.0, max(0.0, l + (abs(amount) if l < 0.35 else amount)))
    return colorsys.hls_to_rgb(h, l, s) + (1.0,)  # type: ignore[return-value]


def contrast(rgba: tuple[float, ...]) -> tuple[float, float, float, float]:
    """A control colour that stands out on the body."""
    lum = 0.3 * rgba[0] + 0.59 * rgba[1] + 0.11 * rgba[2]
    return (0.82, 0.82, 0.84, 1.0) if lum < 0.45 else (0.16, 0.16, 0.18, 1.0)


def object_rgba(obj_id: str) -> tuple[float, float, float, float]:
    """A stable, saturated colour per object id."""
    hue = (zlib.crc32(obj_id.encode()) % 360) / 360
    return colorsys.hsv_to_rgb(hue, 0.75, 0.9) + (1.0,)  # type: ignore[return-value]


def quat_z_to(n: np.ndarray) -> tuple[float, float, float, float]:
    """Quaternion turning +z onto the unit vector `n` (cylinders are built along z)."""
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, n)
    if np.linalg.norm(axis) < 1e-9:
        return (0.0, 0.0, 0.0, 1.0) if n[2] > 0 else (1.0, 0.0, 0.0, 0.0)
    angle = float(np.arccos(np.clip(np.dot(z, n), -1, 1)))
    return tuple(p.getQuaternionFromAxisAngle((axis / np.linalg.norm(axis)).tolist(), angle))


class ApplianceScene:
    """The pybullet twin of a HAG instance."""

    def __init__(self, hag: Hag, *, gui: bool = False) -> None:
        hag = auto_layout(hag)  # a v2 HAG written without a layout gets a plain panel (else unchanged)
        self.hag = hag
        self.appearance: Mapping[str, Any] = hag.appearance
        self.dims = g.body_dims(self.appearance)
        self.faces = g.faces(self.dims)
        self.color = hex_rgba(self.appearance.get("color"))
        self.client = p.connect(p.GUI if gui else p.DIRECT)  # GUI: a window for a person (`mage view --gui`)
        self.cavities = self._cavities()
        self.joints: dict[str, g.JointSpec] = {}
        self.parts: dict[str, Part] = {part.id: part for part in hag.parts if part.layout.get("face")}
        self.displays: dict[str, Part] = {pid: part for pid, part in self.parts.items() if part.is_display}
        self._initial_values = initial_values(hag)
        read = {c for d in self.displays.values() for c in (*d.shows, *d.lit)}
        # the variables a drawn display reads are drawn too, so they belong to the physical state
        self.shown_variables: tuple[str, ...] = tuple(v.id for v in hag.variables if v.id in read)
        self.values: dict[str, Any] = dict(self._initial_values)  # what the displays read, kept across set_state
        self.textures = DisplayTextures(self.client)
        self.display_text: dict[str, tuple[str, str]] = {}
        self._texture_size: dict[str, tuple[int, int]] = {}
        self.floor = self._floor()
        self.body = self._body()
        self.link_of: dict[str, int] = {pid: i for i, pid in enumerate(self.parts)}
        self.object_body: dict[str, int] = {o.id: self._object_body(o.id) for o in hag.objects}
        self.set_state(self.initial_state())

    # ----- building
    def _cavities(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Hollows behind doors and lids, and behind drawers that something sits behind or in."""
        behind = {part.layout.get("behind") for part in self.hag.parts}
        holding = {comp for loc in self.hag.locations if loc.inside for comp in loc.access}
        out = {}
        for part in self.hag.parts:
            face = self.faces.get(part.layout.get("face", ""))
            wanted = part.kind in g.HINGED_KINDS or (part.kind == "drawer" and part.id in behind | holding)
            if wanted and face is not None and not part.layout.get("behind"):
                out[part.id] = g.cavity_box(face, part.layout)
        return out

    def _floor(self) -> int:
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[3, 3, 0.005], rgbaColor=FLOOR_RGBA,
                                  physicsClientId=self.client)
        return p.createMultiBody(0, -1, vis, [0, 0, -0.005], physicsClientId=self.client)

    def _base_shapes(self) -> tuple[int, int]:
        """Visual and collision shapes of the body: a cylinder, or boxes around the cavities."""
        cid = self.client
        w, d, h = self.dims
        if g.is_round(self.appearance) and not self.cavities:
            vis = p.createVisualShape(p.GEOM_CYLINDER, radius=w / 2, length=h, rgbaColor=self.color,
                                      physicsClientId=cid)
            col = p.createCollisionShape(p.GEOM_CYLINDER, radius=w / 2, height=h, physicsClientId=cid)
            return vis, col
        boxes = g.solid_boxes(self.dims, list(self.cavities.values()))
        halves = [((hi - lo) / 2).tolist() for lo, hi in boxes]
        centres = [((hi + lo) / 2).tolist() for lo, hi in boxes]
        n = len(boxes)
        vis = p.createVisualShapeArray([p.GEOM_BOX] * n, halfExtents=halves, visualFramePositions=centres,
                                       rgbaColors=[self.color] * n, physicsClientId=cid)
        col = p.createCollisionShapeArray([p.GEOM_BOX] * n, halfExtents=halves, collisionFramePositions=centres,
                                          physicsClientId=cid)
        return vis, col

    def _face_for(self, part: Part) -> tuple[g.Face, float]:
        """The face a part is laid out on, and how far inside it the part sits.

        `inside` layouts are normalised to the opening of the part they sit behind (the fridge's
        crisper keeps its place whether the freezer is above or below), on the cavity's back wall.
        """
        behind = part.layout.get("behind")
        name = part.layout["face"]
        if name == "inside" or behind:
            cav = self.cavities.get(behind or "")
            owner = self.parts.get(behind or "")
            face = self.faces[owner.layout["face"]] if owner else self.faces["front"]
            if name == "inside" and cav is not None and owner is not None:
                depth = float(np.max(np.abs((cav[1] - cav[0]) * face.n)))
                return g.sub_face(face, owner.layout), depth - 0.002
            return self.faces.get(name, face), INSIDE_INSET
        if name not in self.faces:
            raise ValueError(f"part {part.id!r}: unknown layout face {name!r}")
        return self.faces[name], self._round_inset(part)

    def _round_inset(self, part: Part) -> float:
        """How far a front/side part sinks to sit on a cylindrical body's curved wall."""
        if not g.is_round(self.appearance) or self.cavities or part.layout["face"] == "top":
            return 0.0
        face, r = self.faces[part.layout["face"]], self.dims[0] / 2
        off = (part.layout["x"] + part.layout["w"] / 2 - 0.5) * face.su
        return float(r - np.sqrt(max(r * r - off * off, 0.0)))

    def _part_rgba(self, part: Part) -> tuple[float, float, float, float]:
        if part.kind in ("door", "lid", "drawer", "tray", "other", "handle"):
            return shade(self.color, -0.12)
        return contrast(self.color)

    def _display_shape(self, part: Part, spec: g.JointSpec, face: g.Face) -> int:
        """A flat quad on the face, texture coordinates upright (image top along -v, left along -u)."""
        hu, hv = part.layout["w"] * face.su / 2, part.layout["h"] * face.sv / 2
        front = spec.offset + face.n * float(np.max(spec.half * np.abs(face.n)))
        corners = [front - face.u * hu - face.v * hv, front + face.u * hu - face.v * hv,
                   front + face.u * hu + face.v * hv, front - face.u * hu + face.v * hv]
        # pybullet's v runs up the image: the top corners get v = 1
        uvs = [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]]
        facing = np.cross(corners[1] - corners[0], corners[2] - corners[0])
        indices = [0, 1, 2, 0, 2, 3] if np.dot(facing, face.n) > 0 else [0, 2, 1, 0, 3, 2]  # face outwards
        self._texture_size[part.id] = texture_size(2 * hu, 2 * hv)
        return p.createVisualShape(p.GEOM_MESH, vertices=[c.tolist() for c in corners], indices=indices,
                                   uvs=uvs, normals=[face.n.tolist()] * 4, rgbaColor=(1, 1, 1, 1),
                                   physicsClientId=self.client)

    def _link_shapes(self, part: Part, spec: g.JointSpec, face: g.Face) -> tuple[int, int]:
        """Visual and collision shapes of a part's link (knobs get a pointer so turning shows)."""
        cid, rgba = self.client, self._part_rgba(part)
        if part.is_display:
            vis = self._display_shape(part, spec, face)
        elif spec.kind == "revolute" and np.allclose(np.abs(spec.axis), np.abs(spec.normal)):
            normal = np.abs(spec.normal)
            r = float(np.max(spec.half * (1 - normal)))
            up = self._pointer_dir(spec)
            side = 1 - np.abs(up) - normal
            tip = spec.offset + up * r * 0.55 + spec.normal * 0.013
            vis = p.createVisualShapeArray(
                [p.GEOM_CYLINDER, p.GEOM_BOX], radii=[r, 0], lengths=[0.024, 0],
                halfExtents=[[0, 0, 0], (np.abs(up) * r * 0.4 + side * r * 0.12 + normal * 0.002).tolist()],
                visualFramePositions=[spec.offset.tolist(), tip.tolist()],
                visualFrameOrientations=[quat_z_to(spec.normal), (0, 0, 0, 1)],
                rgbaColors=[rgba, (0.85, 0.1, 0.1, 1.0)], physicsClientId=cid)
        else:
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=spec.half.tolist(), rgbaColor=rgba,
                                      visualFramePosition=spec.offset.tolist(), physicsClientId=cid)
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=spec.half.tolist(),
                                     collisionFramePosition=spec.offset.tolist(), physicsClientId=cid)
        return vis, col

    def _pointer_dir(self, spec: g.JointSpec) -> np.ndarray:
        """'Up' on the face of a rotary part: where its pointer shows at angle 0."""
        for face in self.faces.values():
            if np.allclose(face.n, spec.normal):
                return -face.v
        return np.array([0.0, 0.0, 1.0])

    def _body(self) -> int:
        """The articulated appliance: base plus one link per laid-out part."""
        vis, col = self._base_shapes()
        links: dict[str, list[Any]] = {k: [] for k in ("mass", "col", "vis", "pos", "type", "axis")}
        for part in self.parts.values():
            face, inset = self._face_for(part)
            spec = g.joint_for(part, face, self.hag.category, inset)
            self.joints[part.id] = spec
            lvis, lcol = self._link_shapes(part, spec, face)
            for key, value in zip(links, (0.1, lcol, lvis, spec.origin.tolist(), JOINT_TYPES[spec.kind],
                                          spec.axis.tolist())):
                links[key].append(value)
        n = len(self.parts)
        return p.createMultiBody(
            0, col, vis, [0, 0, self.dims[2] / 2],
            linkMasses=links["mass"], linkCollisionShapeIndices=links["col"], linkVisualShapeIndices=links["vis"],
            linkPositions=links["pos"], linkOrientations=[[0, 0, 0, 1]] * n,
            linkInertialFramePositions=[[0, 0, 0]] * n, linkInertialFrameOrientations=[[0, 0, 0, 1]] * n,
            linkParentIndices=[0] * n, linkJointTypes=links["type"], linkJointAxis=links["axis"],
            physicsClientId=self.client)

    def object_size(self) -> float:
        """Edge length of object cubes, scaled to the appliance."""
        return float(np.clip(0.25 * min(self.dims), 0.03, 0.1))

    def _object_body(self, obj_id: str) -> int:
        s = self.object_size() / 2
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[s, s, s], rgbaColor=object_rgba(obj_id),
                                  physicsClientId=self.client)
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[s, s, s], physicsClientId=self.client)
        return p.createMultiBody(0.1, col, vis, [0, 0, -1], physicsClientId=self.client)

    # ----- locations
    def location_pose(self, loc_id: str, obj_id: str) -> np.ndarray:
        """World position of `obj_id` resting at `loc_id` (objects get their own slot so none overlap)."""
        s = self.object_size()
        slot = [o.id for o in self.hag.objects].index(obj_id)
        w, d, h = self.dims
        loc = next((l for l in self.hag.locations if l.id == loc_id), None)
        cav = self._location_cavity(loc_id)
        zones = self.appearance.get("zones") or {}
        zone = loc_id.removeprefix("zone_")
        if cav is not None:
            lo, hi = cav
            centre = (lo + hi) / 2
            level, levels = self._rank_among(loc_id, lambda other: self._location_cavity(other) is cav)
            pos = np.array([centre[0] + (slot - 0.5 * (len(self.hag.objects) - 1)) * s * 0.3,
                            centre[1], lo[2] + s / 2 + (hi[2] - lo[2]) * level / levels])
        elif loc_id.startswith("zone_") and zone in zones:
            x, y = zones[zone]
            pos = self.faces["top"].point(x, y) + np.array([0, 0, s / 2])
        elif loc is not None and loc.inside:
            pos = np.array([0.0, 0.0, 0.01 * self._rank_among(loc_id, lambda o: True)[0]])  # hidden in the body
        else:
            rank = [l.id for l in self.hag.locations if not l.inside].index(loc_id) if loc else 0
            pos = np.array([w / 2 + 0.02 + s / 2 + rank * 2.0 * s, -d / 4 - slot * 1.5 * s, -h / 2 + s / 2])
        return pos + np.array([0, 0, h / 2])

    def _rank_among(self, loc_id: str, same: Any) -> tuple[int, int]:
        """Index of `loc_id` among the locations for which `same(other_id)` holds, and their count."""
        group = [l.id for l in self.hag.locations if l.id == loc_id or same(l.id)]
        return group.index(loc_id), len(group)

    def _location_cavity(self, loc_id: str) -> tuple[np.ndarray, np.ndarray] | None:
        """The hollow an inside location belongs to: that of a part its access needs (or that part's door)."""
        loc = next((l for l in self.hag.locations if l.id == loc_id), None)
        if loc is None or not loc.inside:
            return None
        for comp in loc.access:
            part = self.parts.get(comp)
            for key in (comp, part.layout.get("behind") if part else None):
                if key in self.cavities:
                    return self.cavities[key]
        return None

    def object_pose(self, obj_id: str, value: str) -> np.ndarray:
        """World position for an object value: a location id or `held:<location>`."""
        held = value.startswith("held:")
        pos = self.location_pose(value.removeprefix("held:"), obj_id)
        return pos + np.array([0, 0, HELD_LIFT]) if held else pos

    # ----- state
    def initial_state(self) -> dict[str, Any]:
        """The HAG's initial node of every stateful part, initial value of every variable a display
        shows, and initial location of every object: everything the scene draws."""
        parts = {pid: part.initial for pid, part in self.parts.items() if part.stateful}
        shown = {vid: self._initial_values[vid] for vid in self.shown_variables}
        return parts | shown | {obj.id: obj.initial for obj in self.hag.objects}

    def drawn_key(self, state: Mapping[str, Any]) -> dict[str, Any]:
        """What an image of `state` depends on, so that states drawn alike share one render: the joint
        position of every part (a momentary button looks the same whatever its HAG node), the text of
        every display (not the variables behind it), and each object's pose, or `hidden` while it sits
        in a cavity whose door, lid or drawer is shut. Missing components take their initial value."""
        full = self.initial_state()
        full.update({k: v for k, v in state.items() if k in full})
        values = dict(self._initial_values) | full
        key: dict[str, Any] = {}
        for pid, part in self.parts.items():
            if part.is_display:
                key[pid] = list(display_lines(self.hag, part, values))
            elif part.stateful:
                key[pid] = round(self._joint_target(pid, full.get(pid)), 6)
        shut = {owner for owner in self.cavities if owner in key and abs(key[owner]) < 1e-9}
        for obj in self.hag.objects:
            value = str(full[obj.id])
            owner = None if value.startswith("held:") else self._cavity_owner(value)  # held objects are in view
            key[obj.id] = "hidden" if owner in shut else [round(float(c), 6) for c in self.object_pose(obj.id, value)]
        return key

    def _joint_target(self, part_id: str, node_id: str | None) -> float:
        """The joint position `set_state` gives a part for a node (rest for momentary parts)."""
        spec, part = self.joints[part_id], self.parts[part_id]
        ids = [n.id for n in part.nodes]
        if node_id is not None and node_id not in ids:
            raise KeyError(f"part {part_id!r} has no node {node_id!r}")
        if not spec.positions or node_id is None:
            return 0.0
        return float(spec.positions[ids.index(node_id)])

    def _cavity_owner(self, loc_id: str) -> str | None:
        """The door, lid or drawer whose hollow an inside location lies in, if any."""
        cav = self._location_cavity(loc_id)
        return next((owner for owner, box in self.cavities.items() if box is cav), None)

    def set_state(self, state: Mapping[str, Any]) -> None:
        """Move joints and objects to the given HAG values and redraw the displays; components not in
        `state` stay put, momentary parts return to rest, variables no display shows are ignored."""
        self.values.update({k: v for k, v in state.items() if k in self.values})
        for pid, part in self.parts.items():
            if part.is_display:
                self._set_display(pid)
            elif pid in state or not part.stateful:
                self._set_joint(pid, state.get(pid))
        for obj in self.hag.objects:
            if obj.id in state:
                pos = self.object_pose(obj.id, state[obj.id])
                p.resetBasePositionAndOrientation(self.object_body[obj.id], pos.tolist(), [0, 0, 0, 1],
                                                  physicsClientId=self.client)

    def show(self, state: Mapping[str, Any]) -> None:
        """Redraw the displays for `state` without moving any joint or object (robot mode: physics owns them)."""
        self.values.update({k: v for k, v in state.items() if k in self.values})
        for pid in self.displays:
            self._set_display(pid)

    def _set_display(self, part_id: str) -> None:
        """Show the display's current lines; the texture changes only when its text does."""
        lines = display_lines(self.hag, self.displays[part_id], self.values)
        if self.display_text.get(part_id) == lines:
            return
        texture = self.textures.texture(*lines, self._texture_size[part_id])
        p.changeVisualShape(self.body, self.link_of[part_id], textureUniqueId=texture, physicsClientId=self.client)
        self.display_text[part_id] = lines

    def _set_joint(self, part_id: str, node_id: str | None) -> None:
        """Reset a part's joint to a node's position (rest for momentary parts)."""
        p.resetJointState(self.body, self.link_of[part_id], self._joint_target(part_id, node_id),
                          physicsClientId=self.client)

    def joint_position(self, part_id: str) -> float:
        """Current joint position of a part's link."""
        return float(p.getJointState(self.body, self.link_of[part_id], physicsClientId=self.client)[0])

    def read_state(self) -> dict[str, Any]:
        """Stateful parts -> nearest node (detent) of their joint; objects -> nearest location value."""
        out: dict[str, Any] = {}
        for pid, part in self.parts.items():
            spec = self.joints[pid]
            if part.stateful and spec.positions:
                q = self.joint_position(pid)
                out[pid] = part.nodes[int(np.argmin([abs(q - t) for t in spec.positions]))].id
        for obj in self.hag.objects:
            pos = np.array(p.getBasePositionAndOrientation(self.object_body[obj.id], physicsClientId=self.client)[0])
            values = [v for loc in obj.locations for v in (loc, f"held:{loc}")]
            out[obj.id] = min(values, key=lambda v: float(np.linalg.norm(self.object_pose(obj.id, v) - pos)))
        return out

    def close(self) -> None:
        """Disconnect this scene's client."""
        if self.client is not None and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = None  # type: ignore[assignment]
        self.textures.close()

    def __enter__(self) -> "ApplianceScene":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
