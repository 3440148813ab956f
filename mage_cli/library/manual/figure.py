"""The appliance drawing as renderer-neutral vector shapes, with numbered callouts.

The body is drawn in an oblique (cabinet) projection from `appearance` (shape, size [w, d, h],
colour); each part is drawn on its face (front, top, side, or an 'inside' inset) from its
normalised `layout`. Callouts are circled numbers in columns left and right of the body, joined
to their parts by leader lines, ordered so that the lines do not cross needlessly.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any, Callable, Union

Point = tuple[float, float]


@dataclass(frozen=True)
class Poly:
    """A closed polygon."""

    points: tuple[Point, ...]
    fill: int | None = None
    outline: int | None = 0
    width: float = 1.0


@dataclass(frozen=True)
class Ellipse:
    """An axis-aligned ellipse."""

    cx: float
    cy: float
    rx: float
    ry: float
    fill: int | None = None
    outline: int | None = 0
    width: float = 1.0


@dataclass(frozen=True)
class Line:
    """An open polyline."""

    points: tuple[Point, ...]
    gray: int = 0
    width: float = 1.0


@dataclass(frozen=True)
class Label:
    """Text centred on (x, y)."""

    x: float
    y: float
    text: str
    size: float
    gray: int = 0
    bold: bool = True


Shape = Union[Poly, Ellipse, Line, Label]
FaceMap = Callable[[float, float], Point]
DEPTH = 0.5
ANGLE = math.radians(35)


def body_gray(colour: str) -> int:
    """Gray level of the body for a '#rrggbb' colour, kept light enough for black line work."""
    text = str(colour or "").lstrip("#")
    try:
        r, g, b = (int(text[k:k + 2], 16) for k in (0, 2, 4))
    except (ValueError, IndexError):
        return 215
    lum = 0.299 * r + 0.587 * g + 0.114 * b
    return int(150 + lum / 255 * 90)


def rect_points(x0: float, y0: float, x1: float, y1: float, cut: float = 0.0) -> tuple[Point, ...]:
    """Rectangle corners, optionally with cut (chamfered) corners."""
    if cut <= 0:
        return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))
    c = min(cut, (x1 - x0) / 2, (y1 - y0) / 2)
    return ((x0 + c, y0), (x1 - c, y0), (x1, y0 + c), (x1, y1 - c), (x1 - c, y1), (x0 + c, y1), (x0, y1 - c),
            (x0, y0 + c))


def _num(value: Any, default: float) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return default


class _Drawing:
    def __init__(self, hag: dict[str, Any], width: float, height: float, callouts: bool) -> None:
        self.hag = hag
        self.w = width
        self.h = height
        self.u = width / 500.0
        self.callouts = callouts
        self.shapes: list[Shape] = []
        self.anchors: list[tuple[int, Point]] = []
        appearance = hag.get("appearance") or {}
        size = appearance.get("size") or [0.5, 0.4, 0.4]
        self.W, self.D, self.H = (max(_num(v, 0.4), 0.05) for v in (list(size) + [0.4, 0.4, 0.4])[:3])
        shape = str(appearance.get("shape", "box")).lower()
        self.round = any(word in shape for word in ("cyl", "round", "jug", "pot", "drum", "tower"))
        self.gray = body_gray(str(appearance.get("color", "#d0d0d0")))
        self.parts = list(hag.get("parts", []) or [])
        self.faces = {str((p.get("layout") or {}).get("face", "front")) for p in self.parts}

    # geometry --------------------------------------------------------------------------------------

    def build(self) -> list[Shape]:
        """All shapes: body, parts and callouts."""
        u = self.u
        col = 34 * u if self.callouts else 0.0
        left, right = col + 6 * u, self.w - col - 6 * u
        top, bottom = 8 * u, self.h - 8 * u
        inset = None
        if "inside" in self.faces:
            split = left + (right - left) * 0.68
            inset = (split + 10 * u, top + (bottom - top) * 0.2, right, bottom - (bottom - top) * 0.1)
            right = split
        self.plan = self.is_plan()
        if self.plan:
            strip = max(self.H, 0.06 * self.D)
            sc = min((right - left) / self.W, (bottom - top) / (self.D + strip))
            self.px = left + ((right - left) - self.W * sc) / 2
            self.py = top + ((bottom - top) - (self.D + strip) * sc) / 2
            self.pw, self.pd, self.ph = self.W * sc, self.D * sc, strip * sc
            self.fx, self.fy, self.fw, self.fh = self.px, self.py + self.pd, self.pw, self.ph
            self.dx = self.dy = 0.0
            self.plan_body()
            maps: dict[str, FaceMap] = {"front": self.front_map, "top": self.plan_map, "side": self.side_strip_map}
        else:
            dx = self.D * DEPTH * math.cos(ANGLE)
            dy = self.D * DEPTH * math.sin(ANGLE)
            sc = min((right - left) / (self.W + dx), (bottom - top) / (self.H + dy))
            total_w, total_h = (self.W + dx) * sc, (self.H + dy) * sc
            fx = left + ((right - left) - total_w) / 2
            fy = top + ((bottom - top) - total_h) / 2 + dy * sc
            self.fx, self.fy, self.fw, self.fh = fx, fy, self.W * sc, self.H * sc
            self.dx, self.dy = dx * sc, dy * sc
            self.body()
            maps = {"front": self.front_map, "top": self.top_map, "side": self.side_map}
        if inset:
            self.inset_box(*inset)
            x0, y0, x1, y1 = inset
            maps["inside"] = lambda x, y: (x0 + x * (x1 - x0), y0 + y * (y1 - y0))
        order = sorted(range(len(self.parts)), key=lambda k: -_area(self.parts[k]))
        for k in order:
            part = self.parts[k]
            layout = part.get("layout") or {}
            face = str(layout.get("face", "front"))
            fmap = maps.get(face, self.front_map)
            self.part(k + 1, part, fmap, face)
        if self.callouts:
            self.place_callouts(col)
        return self.shapes

    def is_plan(self) -> bool:
        """Draw a plan (top) view: flat appliances whose controls are mostly on the top."""
        top = sum(1 for p in self.parts if str((p.get("layout") or {}).get("face")) == "top")
        front = sum(1 for p in self.parts if str((p.get("layout") or {}).get("face", "front")) == "front")
        shape = str((self.hag.get("appearance") or {}).get("shape", ""))
        return top > 0 and top >= front and (self.H < 0.35 * self.D or shape in ("slab", "flat", "hob"))

    def plan_map(self, x: float, y: float) -> Point:
        """Top-face point in the plan view."""
        return (self.px + x * self.pw, self.py + y * self.pd)

    def side_strip_map(self, x: float, y: float) -> Point:
        """Side-face point in the plan view (a strip at the front right)."""
        return (self.px + self.pw * (0.9 + 0.1 * x), self.py + self.pd + y * self.ph)

    def plan_body(self) -> None:
        """The plan-view body, with cooking zones if the appearance lists them."""
        u = self.u
        g = self.gray
        x0, y0, x1, y1 = self.px, self.py, self.px + self.pw, self.py + self.pd
        self.shapes.append(Poly(rect_points(x0, y0, x1, y1, 0.02 * self.pw), g, 0, 1.4 * u))
        self.shapes.append(Poly(rect_points(x0, y1, x1, y1 + self.ph), max(g - 25, 100), 0, 1.2 * u))
        zones = (self.hag.get("appearance") or {}).get("zones")
        points = list(zones.values()) if isinstance(zones, dict) else list(zones) if isinstance(zones, list) else []
        r = 0.17 * min(self.pw, self.pd)
        for point in points:
            if isinstance(point, (list, tuple)) and len(point) >= 2:
                cx, cy = self.plan_map(_num(point[0], 0.5), _num(point[1], 0.5))
                self.shapes.append(Ellipse(cx, cy, r, r, None, 245 if g < 140 else 40, 1.6 * u))
                self.shapes.append(Ellipse(cx, cy, r * 0.7, r * 0.7, None, 245 if g < 140 else 40, 0.8 * u))

    def front_map(self, x: float, y: float) -> Point:
        """Front-face point."""
        return (self.fx + x * self.fw, self.fy + y * self.fh)

    def top_map(self, x: float, y: float) -> Point:
        """Top-face point in the oblique view (y = 0 at the back edge)."""
        back = 1.0 - y  # y = 0 is the back edge, y = 1 the front edge
        if self.round:
            return (self.fx + x * self.fw, self.fy - self.dy + y * 2 * self.dy * 0.9)
        return (self.fx + x * self.fw + back * self.dx, self.fy - back * self.dy)

    def side_map(self, x: float, y: float) -> Point:
        """Right-side point in the oblique view (x = 0 at the front edge)."""
        if self.round:
            return (self.fx + self.fw * (0.72 + 0.26 * x), self.fy + y * self.fh)
        return (self.fx + self.fw + x * self.dx, self.fy - x * self.dy + y * self.fh)

    def body(self) -> None:
        """The oblique body: top, side, front, panel line and feet."""
        u = self.u
        fx, fy, fw, fh, dx, dy = self.fx, self.fy, self.fw, self.fh, self.dx, self.dy
        g = self.gray
        if self.round:
            cx = fx + fw / 2
            arc = [(cx + fw / 2 * math.cos(t), fy + fh + dy * math.sin(t))
                   for t in (math.pi * k / 16 for k in range(17))]
            outline = ((fx + fw, fy), *arc, (fx, fy))
            self.shapes.append(Poly(tuple(outline), g, 0, 1.4 * u))
            self.shapes.append(Ellipse(cx, fy, fw / 2, dy, min(g + 18, 250), 0, 1.2 * u))
            return
        self.shapes.append(Poly(((fx, fy), (fx + dx, fy - dy), (fx + fw + dx, fy - dy), (fx + fw, fy)),
                                min(g + 18, 250), 0, 1.2 * u))
        self.shapes.append(Poly(((fx + fw, fy), (fx + fw + dx, fy - dy), (fx + fw + dx, fy + fh - dy),
                                 (fx + fw, fy + fh)), max(g - 28, 100), 0, 1.2 * u))
        self.shapes.append(Poly(rect_points(fx, fy, fx + fw, fy + fh), g, 0, 1.4 * u))
        panel = str((self.hag.get("appearance") or {}).get("panel", "") or "")
        edge = self.panel_edge(panel)
        if edge is not None:
            if panel in ("right", "left"):
                x = fx + edge * fw
                self.shapes.append(Line(((x, fy + 2 * u), (x, fy + fh - 2 * u)), 60, 0.8 * u))
            else:
                y = fy + edge * fh
                self.shapes.append(Line(((fx + 2 * u, y), (fx + fw - 2 * u, y)), 60, 0.8 * u))
        foot = 0.06 * fw
        for x in (fx + foot, fx + fw - 2 * foot):
            self.shapes.append(Poly(rect_points(x, fy + fh, x + foot, fy + fh + 3 * u), 60, 0, 0.6 * u))

    def panel_edge(self, panel: str) -> float | None:
        """Where the control panel begins, as a fraction of the front (None if unknown)."""
        boxes = [(p.get("layout") or {}) for p in self.parts
                 if str((p.get("layout") or {}).get("face", "front")) == "front"
                 and p.get("kind") not in ("door", "lid", "drawer")]
        if not boxes:
            return None
        if panel == "right":
            xs = [_num(b.get("x"), 1) for b in boxes if _num(b.get("x"), 0) > 0.5]
            return max(0.5, min(xs) - 0.03) if xs else None
        if panel == "left":
            xs = [_num(b.get("x"), 0) + _num(b.get("w"), 0) for b in boxes if _num(b.get("x"), 1) < 0.5]
            return min(0.5, max(xs) + 0.03) if xs else None
        if panel == "top":
            ys = [_num(b.get("y"), 0) + _num(b.get("h"), 0) for b in boxes if _num(b.get("y"), 1) < 0.5]
            return min(0.5, max(ys) + 0.03) if ys else None
        if panel == "bottom":
            ys = [_num(b.get("y"), 1) for b in boxes if _num(b.get("y"), 0) > 0.5]
            return max(0.5, min(ys) - 0.03) if ys else None
        return None

    def inset_box(self, x0: float, y0: float, x1: float, y1: float) -> None:
        """The 'inside' inset frame and its label."""
        u = self.u
        self.shapes.append(Poly(rect_points(x0, y0, x1, y1), 245, 0, 1.0 * u))
        self.shapes.append(Label((x0 + x1) / 2, y0 - 8 * u, "inside", 9 * u, 40, False))

    # parts -----------------------------------------------------------------------------------------

    def part(self, number: int, part: dict[str, Any], fmap: FaceMap, face: str) -> None:
        """One part's shape on its face, and its callout anchor."""
        u = self.u
        lay = part.get("layout") or {}
        x, y = _num(lay.get("x"), 0.4), _num(lay.get("y"), 0.4)
        w, h = _num(lay.get("w"), 0.1), _num(lay.get("h"), 0.1)
        kind = str(part.get("kind", "other"))
        corners = (fmap(x, y), fmap(x + w, y), fmap(x + w, y + h), fmap(x, y + h))
        centre = fmap(x + w / 2, y + h / 2)
        flat = face in ("front", "inside")
        (ax, ay), (bx, by) = corners[0], corners[2]
        width = 1.0 * u
        if kind in ("knob", "dial"):
            if flat:
                r = min(abs(bx - ax), abs(by - ay)) / 2
                cx, cy = centre
                self.shapes.append(Ellipse(cx, cy, r, r, 250, 0, 1.2 * u))
                self.shapes.append(Ellipse(cx, cy, r * 0.62, r * 0.62, 228, 0, 0.8 * u))
                if kind == "dial":
                    for k in range(12):
                        t = 2 * math.pi * k / 12
                        self.shapes.append(Line(((cx + 0.75 * r * math.sin(t), cy - 0.75 * r * math.cos(t)),
                                                 (cx + 0.92 * r * math.sin(t), cy - 0.92 * r * math.cos(t))),
                                                60, 0.6 * u))
                angle = math.radians(self.initial_angle(part))
                self.shapes.append(Line(((cx, cy), (cx + 0.58 * r * math.sin(angle), cy - 0.58 * r * math.cos(angle))),
                                        0, 1.6 * u))
            else:
                pts = tuple(fmap(x + w / 2 + w / 2 * math.cos(t), y + h / 2 + h / 2 * math.sin(t))
                            for t in (2 * math.pi * k / 20 for k in range(20)))
                self.shapes.append(Poly(pts, 250, 0, 1.2 * u))
        elif kind == "door":
            self.shapes.append(Poly(corners, min(self.gray + 12, 248), 0, 1.4 * u))
            round_door = "round" in str((self.hag.get("appearance") or {}).get("door_shape", ""))
            if round_door and flat:
                r = min(abs(bx - ax), abs(by - ay)) * 0.4
                self.shapes.append(Ellipse(centre[0], centre[1], r, r, 200, 0, 2.0 * u))
                self.shapes.append(Ellipse(centre[0], centre[1], r * 0.78, r * 0.78, 95, 30, 1.0 * u))
            else:
                self.shapes.append(Poly(self.sub(fmap, x, y, w, h, 0.1, 0.14, 0.22 if x + w / 2 < 0.5 else 0.1,
                                                 0.14), 95, 30, 0.8 * u))
            if not (round_door and flat):
                hx = x + w * (0.9 if x + w / 2 < 0.5 else 0.04)
                self.shapes.append(Poly(self.sub(fmap, hx, y, w * 0.06, h, 0, 0.25, 0, 0.25), 70, 0, 0.8 * u))
        elif kind == "lid" and face == "top" and self.round:
            pts = tuple(fmap(x + w / 2 + w / 2 * math.cos(t), y + h / 2 + h / 2 * math.sin(t))
                        for t in (2 * math.pi * k / 24 for k in range(24)))
            self.shapes.append(Poly(pts, min(self.gray + 14, 248), 0, 1.3 * u))
            knob = fmap(x + w / 2, y + h / 2)
            self.shapes.append(Ellipse(knob[0], knob[1], 0.08 * abs(bx - ax) + u, 0.05 * abs(bx - ax) + u, 70, 0, u))
        elif kind in ("lid", "drawer"):
            self.shapes.append(Poly(corners, min(self.gray + 14, 248), 0, 1.3 * u))
            self.shapes.append(Poly(self.sub(fmap, x, y, w, h, 0.35, 0.12 if kind == "drawer" else 0.78,
                                             0.35, 0.72 if kind == "drawer" else 0.08), 70, 0, 0.8 * u))
        elif kind == "handle":
            self.shapes.append(Poly(corners, 70, 0, width))
        elif kind == "display":
            self.shapes.append(Poly(corners, 45, 0, width))
            self.shapes.append(Poly(self.sub(fmap, x, y, w, h, 0.15, 0.3, 0.15, 0.3), 110, None, width))
        elif kind == "switch":
            self.shapes.append(Poly(corners, 240, 0, width))
            self.shapes.append(Poly(self.sub(fmap, x, y, w, h, 0.12, 0.12, 0.12, 0.5), 150, 0, 0.6 * u))
        elif kind == "slider":
            horizontal = abs(bx - ax) >= abs(by - ay)
            if horizontal:
                track = (fmap(x, y + h / 2), fmap(x + w, y + h / 2))
                thumb = self.sub(fmap, x, y, w, h, 0.1, 0.05, 0.7, 0.05)
            else:
                track = (fmap(x + w / 2, y), fmap(x + w / 2, y + h))
                thumb = self.sub(fmap, x, y, w, h, 0.05, 0.1, 0.05, 0.7)
            self.shapes.append(Line(track, 40, 2.2 * u))
            self.shapes.append(Poly(thumb, 235, 0, width))
        elif kind == "lever":
            self.shapes.append(Poly(self.sub(fmap, x, y, w, h, 0.4, 0.0, 0.4, 0.0), 80, 0, 0.6 * u))
            top_c = fmap(x + w / 2, y + h * 0.2)
            r = max(min(abs(bx - ax), abs(by - ay)) * 0.3, 2 * u)
            self.shapes.append(Ellipse(top_c[0], top_c[1], r, r, 240, 0, width))
        elif kind in ("button", "key"):
            if flat:
                self.shapes.append(Poly(rect_points(ax, ay, bx, by, min(abs(bx - ax), abs(by - ay)) * 0.22),
                                        248, 0, width))
            else:
                self.shapes.append(Poly(corners, 248, 0, width))
            digit = re.search(r"(?<![\w])(\d)(?![\w])", str(part.get("name", "")))
            if kind == "key" and digit and flat:
                self.shapes.append(Label(centre[0], centre[1], digit.group(1), abs(by - ay) * 0.62, 20, False))
        else:
            self.shapes.append(Poly(corners, 236, 0, width))
        anchor = centre
        if kind in ("door", "lid", "drawer") and _area(part) > 0.2:
            anchor = fmap(x + w * 0.3, y + h * 0.3)
        elif kind == "key":
            anchor = fmap(x + w * (0.2 if x + w / 2 < 0.5 else 0.8), y + h * 0.5)
        self.anchors.append((number, anchor))

    def sub(self, fmap: FaceMap, x: float, y: float, w: float, h: float, l: float, t: float, r: float,
            b: float) -> tuple[Point, ...]:
        """The face-mapped corners of a rectangle inset by fractions (left, top, right, bottom)."""
        x0, y0, x1, y1 = x + l * w, y + t * h, x + w - r * w, y + h - b * h
        return (fmap(x0, y0), fmap(x1, y0), fmap(x1, y1), fmap(x0, y1))

    def initial_angle(self, part: dict[str, Any]) -> float:
        """The angle of the part's initial detent (for the knob pointer)."""
        states = part.get("states") or {}
        for node in states.get("nodes", []) or []:
            if str(node.get("id")) == str(states.get("initial")):
                return _num(node.get("angle"), 0.0)
        return 0.0

    # callouts --------------------------------------------------------------------------------------

    def place_callouts(self, col: float) -> None:
        """Numbered circles in two columns, joined to their parts."""
        u = self.u
        centre_x = self.fx + self.fw / 2
        left = [a for a in self.anchors if a[1][0] < centre_x]
        right = [a for a in self.anchors if a[1][0] >= centre_x]
        top, bottom = 4 * u, self.h - 4 * u
        capacity = max(1, int((bottom - top) // (20 * u)))
        while len(right) > capacity and len(right) > len(left) + 1:
            right.sort(key=lambda a: a[1][0])
            left.append(right.pop(0))
        while len(left) > capacity and len(left) > len(right) + 1:
            left.sort(key=lambda a: -a[1][0])
            right.append(left.pop(0))
        most = max(len(left), len(right), 1)
        pitch = min(20 * u, (bottom - top) / most)
        r = max(min(8.5 * u, pitch / 2 - 0.8 * u), 3 * u)
        for column, x, sign in ((left, col / 2 + 2 * u, 1), (right, self.w - col / 2 - 2 * u, -1)):
            column.sort(key=lambda a: (a[1][1], sign * -a[1][0]))
            ys = [a[1][1] for a in column]
            for k in range(len(ys)):
                lo = top + r if k == 0 else ys[k - 1] + pitch
                ys[k] = max(ys[k], lo)
            for k in range(len(ys) - 1, -1, -1):
                hi = bottom - r if k == len(ys) - 1 else ys[k + 1] - pitch
                ys[k] = min(ys[k], hi)
            for (number, (ax, ay)), cy in zip(column, ys):
                dist = math.hypot(ax - x, ay - cy) or 1.0
                sx, sy = x + (ax - x) * r / dist, cy + (ay - cy) * r / dist
                self.shapes.append(Line(((sx, sy), (ax, ay)), 0, 0.7 * u))
                self.shapes.append(Ellipse(ax, ay, 1.6 * u, 1.6 * u, 0, 0, 0.5 * u))
                self.shapes.append(Ellipse(x, cy, r, r, 255, 0, 1.0 * u))
                self.shapes.append(Label(x, cy, str(number), r * 1.05 if number < 10 else r * 0.92, 0, True))


def _area(part: dict[str, Any]) -> float:
    lay = part.get("layout") or {}
    return _num(lay.get("w"), 0.1) * _num(lay.get("h"), 0.1)


def appliance_figure(hag: dict[str, Any], width: float, height: float, callouts: bool = True) -> list[Shape]:
    """The shapes of the appliance drawing in a `width` x `height` box (origin top-left)."""
    return _Drawing(hag, width, height, callouts).build()
