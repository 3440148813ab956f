"""Where each part is touched, and where the Panda stands so that the parts are in reach.

A part is touched on its outer surface, approached along its face's inward normal: buttons, keys,
knobs, switches and slides at their centre; doors and lids near their free edge (there is no handle
geometry, so the grasp is on the panel). The base is chosen among a few poses in front of the face
that holds most operable parts (distance 0.35-0.55 m out, 0.45-0.6 m below the parts' mean height,
from the probe in docs/robot-design.md) as the one reaching the most parts, then with the least IK
error. A part whose pre-contact or contact pose the IK misses by more than 5 mm is out of reach.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

from mage_cli.robot import arm as A
from mage_cli.sim.bullet import geometry as g
from mage_cli.sim.bullet.scene import ApplianceScene

PRE_CONTACT = 0.06  # metres out along the normal where every approach starts
DISTANCES = (0.3, 0.4, 0.5, 0.6)
DROPS = (0.6, 0.5, 0.7, 0.4)
ROTARY_KINDS = ("knob", "dial")
SLIDE_KINDS = ("slider", "lever")


@dataclass(frozen=True)
class Touch:
    """How the gripper meets one part: a point on its link, the outward normal, the motion kind."""

    part_id: str
    link: int
    kind: str  # press | rotate | hinge | slide | switch | pull
    local: np.ndarray  # the contact point in the link's frame (body axes at joint zero)
    normal: np.ndarray  # outward normal of the part's face, world axes
    axis: np.ndarray  # the joint axis, world axes
    origin: np.ndarray  # the joint origin relative to the body centre


def touch_kind(part_kind: str, spec: g.JointSpec) -> str:
    """The motion family of a part: how the gripper operates it."""
    if part_kind in g.HINGED_KINDS:
        return "hinge"
    if spec.kind == "revolute" and np.allclose(np.abs(spec.axis), np.abs(spec.normal)):
        return "rotate"
    if part_kind == "switch":
        return "switch"
    if part_kind in ("button", "key"):
        return "press"
    if part_kind in SLIDE_KINDS:
        return "slide"
    return "pull"  # drawers, trays, handles, removable parts: out along the normal


def touches(scene: ApplianceScene) -> dict[str, Touch]:
    """The touch of every part the robot can operate (displays and fixed parts have none)."""
    out: dict[str, Touch] = {}
    for pid, part in scene.parts.items():
        spec = scene.joints[pid]
        if part.is_display or spec.kind == "fixed":
            continue
        n = spec.normal / np.linalg.norm(spec.normal)
        depth = float(np.max(np.abs(spec.half * n)))
        kind = touch_kind(part.kind, spec)
        if kind == "hinge":
            edge = spec.offset - n * g.PANEL_T / 2  # hinge -> middle of the panel
            local = edge * 1.8 + n * g.PANEL_T
        else:
            local = spec.offset + n * depth
        out[pid] = Touch(pid, scene.link_of[pid], kind, local, n, spec.axis / np.linalg.norm(spec.axis), spec.origin)
    return out


def body_position(scene: ApplianceScene) -> np.ndarray:
    """Where the appliance's body centre stands in the world."""
    return np.array([0.0, 0.0, scene.dims[2] / 2])


def touch_point(scene: ApplianceScene, touch: Touch) -> np.ndarray:
    """The world contact point of a part at rest."""
    return body_position(scene) + touch.origin + touch.local


def main_face(scene: ApplianceScene, parts: dict[str, Touch]) -> str:
    """The face most operable parts are on; the top counts as the front (reached over)."""
    faces = Counter("side" if scene.parts[pid].layout.get("face") == "side" else "front" for pid in parts)
    return faces.most_common(1)[0][0] if faces else "front"


def candidate_bases(scene: ApplianceScene, parts: dict[str, Touch]) -> list[tuple[np.ndarray, float, str]]:
    """Base poses to try: (position, yaw, face), nearest first."""
    face = main_face(scene, parts)
    points = np.array([touch_point(scene, t) for t in parts.values()]) if parts else np.zeros((1, 3))
    mean = points.mean(axis=0)
    w, d, _ = scene.dims
    out = []
    for dist in DISTANCES:
        for drop in DROPS:
            if face == "side":
                base, yaw = np.array([w / 2 + dist, mean[1], mean[2] - drop]), np.pi
            else:
                base, yaw = np.array([mean[0], -d / 2 - dist, mean[2] - drop]), np.pi / 2
            out.append((base, yaw, face))
    return out


TILTS = (0.0, 35.0, 60.0)
ROLLS = (0.0, np.pi / 2, -np.pi / 2)  # turns of the gripper about its approach axis (the wrist's range)  # degrees an approach may lean from the normal towards the robot


def approach_directions(touch: Touch, base: np.ndarray, scene: ApplianceScene,
                        point: np.ndarray | None = None) -> list[np.ndarray]:
    """Outward approach directions to try: the face normal, then leaning towards the robot's base."""
    towards = base - (touch_point(scene, touch) if point is None else point)
    towards -= touch.normal * float(np.dot(towards, touch.normal))
    if np.linalg.norm(towards) < 1e-6:
        return [touch.normal]
    towards /= np.linalg.norm(towards)
    out = []
    for tilt in np.radians(TILTS):
        d = touch.normal * np.cos(tilt) + towards * np.sin(tilt)
        out.append(d / np.linalg.norm(d))
    return out


def approach_orientation(direction: np.ndarray, roll: float = 0.0) -> tuple[float, ...]:
    """The gripper pointing along -`direction` (into the part), turned `roll` about that axis."""
    return A.look_along(-direction, roll)


@dataclass(frozen=True)
class Reach:
    """How a part is approached from a base: the outward direction and the IK error (metres)."""

    direction: np.ndarray
    error: float
    tilt: float = 0.0  # degrees the approach leans from the face normal
    roll: float = 0.0  # radians the gripper is turned about its approach axis

    @property
    def ok(self) -> bool:
        """Within the IK tolerance."""
        return self.error <= A.IK_TOLERANCE


def reach(ik: A.ShadowIk, scene: ApplianceScene, parts: dict[str, Touch], base: np.ndarray,
          quick: bool = False) -> dict[str, Reach]:
    """Per part, the first approach direction (and gripper roll) whose pre-contact and contact poses the
    IK reaches (or the best one), with the larger IK error of the poses. `quick` tries one roll and three
    IK starting poses: enough to rank placements, which are then checked in full."""
    rolls, starts = (ROLLS[:1], 2) if quick else (ROLLS, None)
    out = {}
    for pid, touch in parts.items():
        point = touch_point(scene, touch)
        # a drawer or tray is also taken where it stands pulled out (nearer the robot)
        spec = scene.joints[pid]
        out_point = point + touch.axis * max(spec.positions) if touch.kind == "pull" and spec.positions else None
        best: Reach | None = None
        for tilt, direction in zip(TILTS, approach_directions(touch, base, scene)):
            for roll in rolls:
                orn = approach_orientation(direction, roll)
                pre = ik.solve(point + direction * PRE_CONTACT, orn, starts=starts)
                at = ik.solve(point, orn, pre.joints, starts=starts)
                poses = [pre, at]
                if out_point is not None:
                    poses.append(ik.solve(out_point + direction * PRE_CONTACT, orn, pre.joints, starts=starts))
                error = max(s.error for s in poses) + (0.0 if max(s.angle_error for s in poses) <= 0.1 else 1.0)
                if best is None or error < best.error:
                    best = Reach(direction, error, tilt, roll)
                if best.ok:
                    break
            if best is not None and best.ok:
                break
        assert best is not None
        out[pid] = best
    return out


def _score(found: dict[str, Reach]) -> tuple[int, int, float]:
    straight = sum(r.ok and r.tilt == 0.0 for r in found.values())
    return sum(r.ok for r in found.values()), straight, -sum(min(r.error, 0.5) for r in found.values())


FINALISTS = 2  # placements ranked by the quick check that get the full one


_CHOSEN: dict[str, tuple] = {}  # scene geometry -> (placement, reach): the search is pure and costs seconds


def _geometry_key(scene: ApplianceScene) -> str:
    """What the placement depends on: the body and every part's layout."""
    parts = [(p.id, p.kind, sorted(p.layout.items()), len(p.nodes)) for p in scene.hag.parts]
    return repr((scene.hag.category, scene.dims, sorted(scene.appearance.items(), key=str), parts))


def choose_placement(scene: ApplianceScene):  # -> (world.Placement, reach) (world imports this module)
    """The candidate base reaching the most parts (then the most straight on, then with the smallest
    summed IK error): all candidates ranked by the quick reach check, the best few checked in full.
    Returns the placement and its full reach per part (remembered per scene geometry in this process)."""
    key = _geometry_key(scene)
    if key not in _CHOSEN:
        _CHOSEN[key] = _search_placement(scene)
    return _CHOSEN[key]


def _search_placement(scene: ApplianceScene):
    from mage_cli.robot.world import Placement

    parts = touches(scene)
    candidates = candidate_bases(scene, parts)
    ik = A.ShadowIk(*candidates[0][:2])
    try:
        ranked = []
        for k, (base, yaw, face) in enumerate(candidates):
            ik.move_base(base, yaw)
            ranked.append((_score(reach(ik, scene, parts, base, quick=True)), -k, base, yaw, face))
        ranked.sort(key=lambda item: item[:2], reverse=True)
        best = None
        for _, _, base, yaw, face in ranked[:FINALISTS]:
            ik.move_base(base, yaw)
            found = reach(ik, scene, parts, base)
            if best is None or _score(found) > best[0]:
                best = (_score(found), Placement(base, yaw, face), found)
    finally:
        ik.close()
    assert best is not None
    return best[1], best[2]
