"""Pure geometry for the pybullet appliance scene: faces, part frames, joints and the hollow body.

The body frame has its origin at the body centre, x to the right, y to the back (the front face
looks along -y) and z up. Layout rectangles are normalised like an image of the face: `x` grows
along the face's `u` direction and `y` along its `v` (downwards) direction:

- front: u = +x, v = -z;  top: u = +x, v = -y (back edge at y = 0, front edge at y = 1);
- side (the right-hand side): u = +y (front edge at x = 0), v = -z;
- inside: relative to the opening of the part named by `behind`, on the back wall of its cavity.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

Vec = np.ndarray

ROUND_SHAPES = {"cylinder", "round", "round_pot", "oval", "tower", "pedestal"}
BOTTOM_HINGED = {"oven", "dishwasher"}  # drop-down doors
HINGED_KINDS = {"door", "lid"}
PANEL_T = 0.012  # door/lid thickness, metres
BUTTON_TRAVEL = 0.005
CAVITY_MARGIN = 0.06  # fraction of the door rectangle kept as wall on each side
CAVITY_DEPTH = 0.8  # fraction of the body extent along the face normal


@dataclass(frozen=True)
class Face:
    """A face of the body: outward normal `n`, in-plane axes `u` (right) and `v` (down)."""

    center: Vec
    n: Vec
    u: Vec
    v: Vec
    su: float  # extent along u
    sv: float  # extent along v
    depth: float  # body extent along n

    def point(self, x: float, y: float, inset: float = 0.0) -> Vec:
        """The point at normalised face coordinates (x, y), `inset` metres inside the face."""
        return self.center + self.u * (x - 0.5) * self.su + self.v * (y - 0.5) * self.sv - self.n * inset


@dataclass(frozen=True)
class JointSpec:
    """How one part moves: a joint frame, its axis and the joint position of every node."""

    kind: str  # revolute | prismatic | fixed
    origin: Vec  # joint position in the body frame
    axis: Vec
    offset: Vec  # visual centre relative to the joint
    half: Vec  # visual half extents (x, y, z) in the body frame
    positions: tuple[float, ...]  # one per node, in node order; () for momentary/fixed
    normal: Vec


def body_dims(appearance: Mapping[str, Any]) -> tuple[float, float, float]:
    """Width, depth, height in metres; round bodies get a circular footprint."""
    w, d, h = (float(s) for s in appearance.get("size", (0.4, 0.4, 0.4)))
    if is_round(appearance):
        w = d = min(w, d)
    return w, d, h


def is_round(appearance: Mapping[str, Any]) -> bool:
    """Whether the body is drawn as a cylinder."""
    return appearance.get("shape", "box") in ROUND_SHAPES


def faces(dims: tuple[float, float, float]) -> dict[str, Face]:
    """The front, top and (right) side faces of a body of these dimensions."""
    w, d, h = dims
    ex, ey, ez = np.eye(3)
    return {
        "front": Face(np.array([0, -d / 2, 0]), -ey, ex, -ez, w, h, d),
        "top": Face(np.array([0, 0, h / 2]), ez, ex, -ey, w, d, h),
        "side": Face(np.array([w / 2, 0, 0]), ex, ey, -ez, d, h, w),
    }


def sub_face(face: Face, layout: Mapping[str, Any]) -> Face:
    """The face of a layout rectangle (e.g. a door's opening): layouts on `inside` are relative to it."""
    centre = face.point(layout["x"] + layout["w"] / 2, layout["y"] + layout["h"] / 2)
    return Face(centre, face.n, face.u, face.v, layout["w"] * face.su, layout["h"] * face.sv, face.depth)


def abs_half(face: Face, hu: float, hv: float, hn: float) -> Vec:
    """Half extents in body axes of a box with half sizes along the face's u, v and n."""
    return np.abs(face.u) * hu + np.abs(face.v) * hv + np.abs(face.n) * hn


def cavity_box(face: Face, layout: Mapping[str, Any]) -> tuple[Vec, Vec]:
    """(low, high) corners of the hollow behind a door or lid."""
    mx, my = layout["w"] * CAVITY_MARGIN, layout["h"] * CAVITY_MARGIN
    a = face.point(layout["x"] + mx, layout["y"] + my)
    b = face.point(layout["x"] + layout["w"] - mx, layout["y"] + layout["h"] - my, face.depth * CAVITY_DEPTH)
    return np.minimum(a, b), np.maximum(a, b)


def solid_boxes(dims: tuple[float, float, float], holes: list[tuple[Vec, Vec]]) -> list[tuple[Vec, Vec]]:
    """The body box minus axis-aligned holes, as a list of (low, high) boxes (grid decomposition)."""
    half = np.array(dims) / 2
    if not holes:
        return [(-half, half)]
    cuts = [sorted({-half[i], half[i], *(float(c[i]) for lo, hi in holes for c in (lo, hi))}) for i in range(3)]
    kept = []
    for i in range(len(cuts[0]) - 1):
        for j in range(len(cuts[1]) - 1):
            runs: list[list[float]] = []
            for k in range(len(cuts[2]) - 1):
                lo = np.array([cuts[0][i], cuts[1][j], cuts[2][k]])
                hi = np.array([cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]])
                mid = (lo + hi) / 2
                if any(np.all(mid > a) and np.all(mid < b) for a, b in holes):
                    continue
                if runs and abs(runs[-1][1] - lo[2]) < 1e-9:
                    runs[-1][1] = hi[2]  # merge vertical neighbours
                else:
                    runs.append([lo[2], hi[2]])
            kept += [(np.array([cuts[0][i], cuts[1][j], z0]), np.array([cuts[0][i + 1], cuts[1][j + 1], z1]))
                     for z0, z1 in runs]
    return kept


def even(n: int, travel: float) -> tuple[float, ...]:
    """`n` evenly spaced joint positions over `travel`."""
    return tuple(float(x) for x in np.linspace(0.0, travel, n)) if n > 1 else (0.0,) * n


def node_positions(part: Any, travel: float, rotary: bool) -> tuple[float, ...]:
    """Joint targets per node: node angles (degrees -> radians) for rotary parts, else evenly spaced."""
    if not part.nodes:
        return ()
    if rotary and all(n.angle is not None for n in part.nodes):
        return tuple(float(np.radians(n.angle)) for n in part.nodes)
    return even(len(part.nodes), travel)


def joint_for(part: Any, face: Face, category: str, inset: float) -> JointSpec:
    """The joint, visual box and node positions of a part placed on `face`."""
    lay = part.layout
    hu, hv = lay["w"] * face.su / 2, lay["h"] * face.sv / 2
    center = face.point(lay["x"] + lay["w"] / 2, lay["y"] + lay["h"] / 2, inset)
    kind = part.kind
    if kind in HINGED_KINDS:
        e, span = (face.v, hv) if kind == "lid" else (face.u, hu)
        if kind == "door" and category in BOTTOM_HINGED:
            e, span = -face.v, hv
        half = abs_half(face, hu, hv, PANEL_T / 2)
        origin = center - e * span
        return JointSpec("revolute", origin, np.cross(e, face.n), e * span + face.n * PANEL_T / 2, half,
                         even(len(part.nodes), np.pi / 2), face.n)
    if kind in ("knob", "dial") or (part.nodes and all(n.angle is not None for n in part.nodes)):
        r = min(hu, hv)
        half = abs_half(face, r, r, 0.012)
        return JointSpec("revolute", center, -face.n, face.n * 0.012, half,
                         node_positions(part, np.radians(270), True), face.n)
    if kind == "switch":
        half = abs_half(face, hu, hv, 0.006)
        return JointSpec("revolute", center, face.u, face.n * 0.006, half,
                         even(len(part.nodes), np.radians(30)), face.n)
    if kind == "slider":
        thumb = hu * 0.2
        origin = center - face.u * (hu - thumb)
        return JointSpec("prismatic", origin, face.u, face.n * 0.004, abs_half(face, thumb, hv, 0.004),
                         even(len(part.nodes), 2 * (hu - thumb)), face.n)
    if kind == "lever":
        return JointSpec("prismatic", center, face.v, face.n * 0.01, abs_half(face, hu, hv, 0.01),
                         even(len(part.nodes), max(2 * hv, 0.03)), face.n)
    if kind in ("button", "key"):
        return JointSpec("prismatic", center, -face.n, face.n * 0.004, abs_half(face, hu, hv, 0.004),
                         even(len(part.nodes), BUTTON_TRAVEL), face.n)
    if kind == "display" or not part.nodes:
        return JointSpec("fixed", center, face.n, face.n * 0.002, abs_half(face, hu, hv, 0.002), (), face.n)
    # drawers, trays, handles and removable parts slide out along the normal
    thick = min(0.5 * face.depth, 0.25) if kind == "drawer" else 0.015
    return JointSpec("prismatic", center, face.n, face.n * 0.008 - face.n * thick / 2,
                     abs_half(face, hu, hv, thick / 2), even(len(part.nodes), max(0.4 * face.depth, 0.05)), face.n)
