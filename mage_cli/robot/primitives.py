"""Motion primitives of the Panda: press, hold, manipulate a part through its joint, pick, place.

Every primitive only commands the arm; what it did to the appliance is read afterwards from the
joints (`JointBank` press events, detent positions) by the backend. A primitive returns a `Motion`:
whether the arm did what it was asked, and if not, why (a `FailureKind`).

- press / hold: fingers shut, approach along the part's axis to a point 6 cm out, push in until the
  key's joint passes 90 % of its travel or the push depth is used up, (hold), retract.
- manipulate: fingers open, approach, close on the part; where both fingers touch it a constraint
  grasp is made and the gripper drives the part's joint to the target (a knob turned about its axis,
  a door or lid along its hinge arc, a slider, lever or drawer along its slide); release, retract.
- pick / place / move: objects are grasped the same way; an object left somewhere is held there by a
  world constraint (it rests where it was put).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np
import pybullet as p

from mage_cli.robot.arm import FINGER_OPEN as A_FINGER_OPEN
from mage_cli.robot.noise import NoiseSource
from mage_cli.robot.placement import (PRE_CONTACT, ROLLS, Touch, approach_directions, approach_orientation,
                                      body_position)
from mage_cli.robot.world import RobotWorld
from mage_cli.sim.bullet import geometry as g

PUSH_SPEED = 0.04  # m/s along a key's axis
TRANSIT_SPEED = 0.3
GRASP_SPEED = 0.08
PUSH_EXTRA = 0.004  # metres past the key's full travel the push may go
JOINT_STEP_ANGLE = np.radians(3.0)
JOINT_STEP_SLIDE = 0.004
PIVOTED = ("hinge",)  # taken with a point grasp: the panel turns in the fingers as it swings
HINGE_SHARE = 0.95  # of a door's or lid's swing the gripper leads it through; the detent does the rest
HINGE_GRASPS = (0.9, 0.7, 0.5, 0.35)  # where along a panel (from the hinge) the gripper may take it
HINGE_TURN = 0.5  # of the panel's turn the gripper's own orientation follows (the grasp pivots)
REGRASP_ANGLE = np.radians(120.0)  # a turn longer than this is done in several grasps
SHELL_CLEARANCE = 0.05  # metres off the appliance's outermost point that transits keep
FRONT_CLEARANCE = 0.08  # metres in front of the appliance (and its open doors) that carried objects pass
REACHED = 0.015  # metres: a pose the arm ends farther from was blocked


class FailureKind(str, Enum):
    """Why a primitive or an action failed."""

    OUT_OF_REACH = "out_of_reach"
    MISSED = "missed"
    SLIPPED = "slipped"
    BLOCKED = "blocked"
    WRONG_PART = "wrong_part"
    NO_EFFECT = "no_effect"
    REFUSED = "refused_by_appliance"
    UNKNOWN_TARGET = "unknown_target"
    UNSUPPORTED = "unsupported"


@dataclass
class Motion:
    """What the arm did: ok, or the failure and a sentence about it."""

    ok: bool = True
    failure: FailureKind | None = None
    detail: str = ""

    @classmethod
    def failed(cls, failure: FailureKind, detail: str) -> "Motion":
        """A failed motion."""
        return cls(False, failure, detail)


class Primitives:
    """The primitives of one world, with its noise."""

    def __init__(self, world: RobotWorld, noise: NoiseSource) -> None:
        self.world = world
        self.noise = noise
        self.object_anchor: dict[str, int] = {}
        self._opened = 0.0  # the finger opening of the last grasp's approach
        self.anchor_objects()

    def anchor_objects(self) -> None:
        """Hold every object where it stands now (after a reset put them at their locations)."""
        for obj_id in list(self.object_anchor):
            self._unanchor(obj_id)
        for obj_id, body in self.world.scene.object_body.items():
            self._anchor(obj_id, body)

    # ----- geometry helpers
    def _direction(self, part_id: str) -> np.ndarray:
        return self.world.reach[part_id].direction

    def _orientation(self, part_id: str, direction: np.ndarray) -> tuple[float, ...]:
        """The gripper along `direction` at the roll the reach check chose for the part."""
        reach = self.world.reach.get(part_id)
        return approach_orientation(direction, reach.roll if reach is not None else 0.0)

    def _point(self, touch: Touch, offset: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
        """The touch point where the part is now, shifted in the face plane by `offset`."""
        point = self.world.link_point(touch.link, touch.local)
        n = touch.normal
        u = np.cross(n, [0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        u /= np.linalg.norm(u)
        v = np.cross(n, u)
        return point + u * offset[0] + v * offset[1]

    def _transit(self, target: np.ndarray, orn: tuple[float, ...], normal: np.ndarray | None = None) -> Motion:
        """Back out from where the gripper is, then over to `target` (a pre-contact pose whose outward
        direction is `normal`) through the free space off that side of the appliance: out past the body and
        everything standing out of it now (open doors, pulled drawers), across, and in."""
        w = self.world
        here, here_orn = w.ee_pose()
        back = here - _z_axis(here_orn) * 0.06
        w.move_line(back, here_orn, speed=TRANSIT_SPEED)
        if normal is not None:
            shell = self._outer_extent(normal) + SHELL_CLEARANCE
            lifted = [point + normal * (shell - float(np.dot(point, normal))) for point in (back, target)]
            if float(np.dot(back, normal)) < shell - 0.01:
                w.move_line(lifted[0], p.getQuaternionSlerp(here_orn, orn, 0.5), speed=TRANSIT_SPEED)
            if float(np.dot(target, normal)) < shell - 0.01:
                w.move_line(lifted[1], orn, speed=TRANSIT_SPEED)
        if not w.move_line(target, orn, speed=TRANSIT_SPEED):
            # no straight path the seeded IK can follow: a joint-space move to the target's solution
            sol = w.solve(target, orn)
            if not sol.reachable:
                return Motion.failed(FailureKind.OUT_OF_REACH, "the path to the part leaves the arm's reach")
            w.move_joints(sol.joints)
        if not w.settle_at(target, REACHED / 3):
            return Motion.failed(FailureKind.BLOCKED, "the arm was stopped on its way to the part")
        return Motion()

    def _outer_extent(self, normal: np.ndarray) -> float:
        """How far along `normal` the appliance reaches now: its body and every moving part's link, and the
        objects resting on or beside it (not the one in hand)."""
        w = self.world
        c = w.client
        boxes = [p.getAABB(w.scene.body, -1, physicsClientId=c)]
        boxes += [p.getAABB(w.scene.body, t.link, physicsClientId=c) for t in w.touches.values()]
        held = w.holding.body if w.holding is not None else None
        boxes += [p.getAABB(b, -1, physicsClientId=c) for b in w.scene.object_body.values() if b != held]
        return max(float(max(np.dot(lo, normal), np.dot(hi, normal))) for lo, hi in boxes)

    def _reachable(self, part_id: str) -> Motion:
        r = self.world.reach.get(part_id)
        if r is None:
            return Motion.failed(FailureKind.UNSUPPORTED, f"{part_id} has no moving joint to operate")
        if not r.ok:
            return Motion.failed(FailureKind.OUT_OF_REACH,
                                 f"{part_id} is out of the arm's reach (IK misses it by {r.error * 1000:.0f} mm)")
        return Motion()

    # ----- press and hold
    def press(self, part_id: str, count: int = 1, hold: float = 0.0) -> Motion:
        """Push a key `count` times (holding it `hold` seconds each time)."""
        check = self._reachable(part_id)
        if not check.ok:
            return check
        w, touch = self.world, self.world.touches[part_id]
        d, orn = self._approach_now(part_id, self._point(touch), self._direction(part_id))
        w.set_fingers(0.0, 0.1)
        for k in range(count):
            aim = self._point(touch, self.noise.offset())
            pre = aim + d * (PRE_CONTACT if k == 0 else 0.015)
            moved = self._transit(pre, orn, d) if k == 0 else Motion(w.move_line(pre, orn, speed=GRASP_SPEED))
            if not moved.ok:
                return moved
            depth = (g.BUTTON_TRAVEL + PUSH_EXTRA) * self.noise.factor("depth") / max(float(np.dot(d, touch.normal)), 0.3)
            joint = w.bank.joints[part_id]
            w.move_line(aim - d * depth, orn, speed=PUSH_SPEED,
                        stop=lambda: w.bank.positions()[part_id] >= joint.lo + 0.9 * (joint.hi - joint.lo))
            w.settle(max(hold, 0.05))
            w.move_line(aim + d * 0.015, orn, speed=PUSH_SPEED * 2)
            w.settle(0.05)
        w.move_line(self._point(touch) + d * PRE_CONTACT, orn, speed=GRASP_SPEED)
        return Motion()

    # ----- grasped motions
    def _approach_now(self, part_id: str, point: np.ndarray, direction: np.ndarray) -> tuple[np.ndarray, tuple[float, ...]]:
        """The approach to `point` as things stand now: the part's chosen one when its pre-contact and
        contact poses are in reach and clear of the appliance, else the first such lean and roll (a drawer
        pulled out, a lid raised), else the chosen one."""
        w = self.world
        link = w.touches[part_id].link if part_id in w.touches else -2
        candidates = [(direction, self._orientation(part_id, direction))]
        lean = Touch(part_id, -1, "object", np.zeros(3), direction, direction, point)
        leans = approach_directions(lean, w.placement.base, w.scene, point)
        up = np.array([0.0, 0.0, 1.0])
        if abs(float(np.dot(direction, up))) < 0.9:  # also from above: over the top of what stands below it
            leans += [(direction * np.cos(t) + up * np.sin(t)) / np.linalg.norm(direction * np.cos(t) + up * np.sin(t))
                      for t in np.radians((35.0, 60.0))]
        candidates += [(d, approach_orientation(d, roll)) for d in leans for roll in ROLLS]
        for d, orn in candidates:
            pre = w.solve(point + d * PRE_CONTACT, orn)
            if not (pre.reachable and w.clear(pre.joints)):
                continue
            at = w.solve(point, orn, pre.joints)
            if at.reachable and w.clear(at.joints, (link,)):
                return d, orn
        return candidates[0]

    def _grasp(self, touch: Touch, body: int, link: int, what: str, direction: np.ndarray, depth: float) -> Motion:
        """Approach with open fingers, go in `depth` past the touch point, close; a constraint where touched."""
        w = self.world
        point = self._point(touch, self.noise.offset())
        direction, orn = self._approach_now(touch.part_id, point, direction)
        self._opened = self._opening(touch.part_id, direction)
        w.set_fingers(self._opened, 0.1)
        moved = self._transit(point + direction * PRE_CONTACT, orn, direction)
        if not moved.ok:
            return moved
        w.move_line(point - direction * depth, orn, speed=GRASP_SPEED,
                    stop=lambda: w.touching(body, link if link >= 0 else None))
        w.set_fingers(0.0, 0.25)
        if not w.touching(body, link if link >= 0 else None):
            w.set_fingers(0.04, 0.1)
            return Motion.failed(FailureKind.MISSED, f"the gripper closed without touching {what}")
        w.attach(body, link, what, pivot=touch.kind in PIVOTED)
        return Motion()

    def _opening(self, part_id: str, direction: np.ndarray) -> float:
        """Per finger: just wider than the part across the fingers' closing axis, so open fingers do not
        sweep its neighbours. Doors, lids, drawers and trays sit flush with the body: they are taken by
        their face with shut fingers (the constraint stands for their handle)."""
        w = self.world
        if w.touches[part_id].kind in ("hinge", "pull"):
            return 0.0
        spec = w.scene.joints[part_id]
        closing = np.array(p.getMatrixFromQuaternion(self._orientation(part_id, direction))).reshape(3, 3)[:, 1]
        across = float(np.dot(spec.half, np.abs(closing)))
        return float(np.clip(across + 0.006, 0.008, 0.04))

    def _let_go(self, direction: np.ndarray) -> None:
        w = self.world
        w.release()
        w.set_fingers(min(self._opened + 0.008, 0.04), 0.15)  # wider than on the way in: nothing is dragged back
        here, orn = w.ee_pose()
        w.move_line(here + direction * PRE_CONTACT, orn, speed=GRASP_SPEED)

    def manipulate(self, part_id: str, target: float, *, relative: bool = False) -> Motion:
        """Grasp a part and drive its joint to `target` (or by `target`, when `relative`), in regrasps of at
        most 120 degrees for turns."""
        check = self._reachable(part_id)
        if not check.ok:
            return check
        w, rest_touch = self.world, self.world.touches[part_id]
        touch = rest_touch
        start = w.bank.positions()[part_id]
        goal = start + target if relative else target
        goal = start + (goal - start) * self.noise.factor("turn")
        revolute = w.scene.joints[part_id].kind == "revolute"
        chunk = REGRASP_ANGLE if touch.kind == "rotate" else float("inf")
        attempts = 0
        while abs(goal - w.bank.positions()[part_id]) > (np.radians(2) if revolute else 0.002):
            q0 = w.bank.positions()[part_id]
            q1 = q0 + float(np.clip(goal - q0, -chunk, chunk))
            d = self._direction(part_id) if touch.kind == "rotate" else self._moved_direction(touch, q0)
            depth = 0.012 if touch.kind == "rotate" else 0.004
            if touch.kind == "hinge":
                touch, d = self._hinge_touch(rest_touch, d)
            grabbed = self._grasp(touch, w.scene.body, touch.link, part_id, d, depth)
            if not grabbed.ok:
                return grabbed
            w.bank.held.add(part_id)
            if touch.kind == "hinge":  # past its balance point a door or lid swings on into its detent
                q1 = q0 + (q1 - q0) * HINGE_SHARE
            motion = self._follow(part_id, q0, q1)
            self._let_go(d)
            if not motion.ok:
                return motion
            attempts += 1
            if touch.kind == "hinge" and attempts < 2:
                here = w.bank.positions()[part_id]
                if w.bank.nearest_detent(part_id, here) != w.bank.nearest_detent(part_id, goal):
                    continue  # a panel that did not pass its balance point: take it again from where it stands
                break
            if touch.kind != "rotate" or abs(w.bank.positions()[part_id] - q0) < 0.2 * abs(q1 - q0):
                break  # one grasp for a slide; a knob that did not follow is left to the read-back
        w.settle(0.3)
        return Motion()

    def _hinge_touch(self, touch: Touch, d: np.ndarray) -> tuple[Touch, np.ndarray]:
        """The touch of a door or lid, and its approach: on the panel's face towards the robot (an open
        lid shows the robot its inside), at the first point from the free edge towards the hinge whose
        pre-contact pose is in reach (an open lid's edge can stand too high)."""
        w = self.world
        n = touch.normal
        edge = (touch.local - n * g.PANEL_T) / 1.8  # hinge -> middle of the panel
        first = w.link_point(touch.link, edge * 2 * HINGE_GRASPS[0])
        flat = np.array([d[0], d[1], 0.0])  # whether the face looks away from the robot, seen from above
        inside = float(np.dot(flat, w.placement.base - first)) < -0.05 * float(np.linalg.norm(w.placement.base - first))
        if inside:
            d = -d
        for share in HINGE_GRASPS:
            local = edge * 2 * share + (np.zeros(3) if inside else n * g.PANEL_T)
            point = w.link_point(touch.link, local)
            pre = w.solve(point + d * PRE_CONTACT, self._orientation(touch.part_id, d))
            if pre.reachable and w.clear(pre.joints):
                return Touch(touch.part_id, touch.link, touch.kind, local, touch.normal, touch.axis, touch.origin), d
        return touch, d

    def _moved_direction(self, touch: Touch, q: float) -> np.ndarray:
        """The approach direction of a part whose joint stands at `q` (a half-open door faces elsewhere)."""
        d = self.world.reach[touch.part_id].direction
        if self.world.scene.joints[touch.part_id].kind != "revolute" or abs(q) < 1e-3:
            return d
        rot = np.array(p.getMatrixFromQuaternion(p.getQuaternionFromAxisAngle(touch.axis.tolist(), q))).reshape(3, 3)
        return rot @ d

    def _follow(self, part_id: str, q0: float, q1: float) -> Motion:
        """With the part grasped, move the gripper as the part's link moves from q0 to q1."""
        w = self.world
        spec = w.scene.joints[part_id]
        link_origin = body_position(w.scene) + spec.origin
        axis = spec.axis / np.linalg.norm(spec.axis)
        ee_pos, ee_orn = w.ee_pose()
        link_pos, link_orn = self._link_frame(link_origin, axis, spec.kind, q0)
        inv = p.invertTransform(link_pos, link_orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv[0], inv[1], ee_pos.tolist(), ee_orn)
        step = JOINT_STEP_ANGLE if spec.kind == "revolute" else JOINT_STEP_SLIDE
        n = max(1, int(np.ceil(abs(q1 - q0) / step)))
        slip_at = self.noise.slips()
        pivots = w.touches[part_id].kind in PIVOTED
        for k in range(1, n + 1):
            q = q0 + (q1 - q0) * k / n
            lp, lo = self._link_frame(link_origin, axis, spec.kind, q)
            pos, _ = p.multiplyTransforms(lp, lo, rel_pos, rel_orn)
            turn = q0 + (q - q0) * HINGE_TURN if pivots else q
            _, orn = p.multiplyTransforms(*self._link_frame(link_origin, axis, spec.kind, turn), rel_pos, rel_orn)
            sol = w.solve(np.array(pos), orn, tolerance=0.001, restarts=False)
            if w.touches[part_id].kind != "rotate" and (sol.error > 0.02 or sol.angle_error > 0.2):
                # a pivot grasp lets the panel turn freely; a slide or switch is guided by its own joint
                sol = w.solve(np.array(pos), None, tolerance=0.001, restarts=False)
            if sol.error > 0.02 or sol.angle_error > 0.2:
                done = abs(q - q0) / abs(q1 - q0)
                if pivots and done * HINGE_SHARE > 0.55:
                    break  # far enough: the panel swings on once let go
                return Motion.failed(FailureKind.OUT_OF_REACH, f"{part_id}'s motion leaves the arm's reach "
                                                              f"after {done:.0%} of it")
            w.q = sol.joints
            w.drive()
            w.step(3)
            if slip_at is not None and k / n >= slip_at:
                return Motion.failed(FailureKind.SLIPPED, f"the grasp on {part_id} slipped")
        tolerance = 0.15 * abs(q1 - q0)
        for _ in range(30):  # the part trails the gripper: hold the last pose until it has caught up
            if abs(w.bank.positions()[part_id] - q1) <= tolerance:
                break
            w.step(4)
        w.settle(0.1)
        return Motion()

    @staticmethod
    def _link_frame(origin: np.ndarray, axis: np.ndarray, kind: str, q: float) -> tuple[list[float], tuple]:
        if kind == "revolute":
            return origin.tolist(), p.getQuaternionFromAxisAngle(axis.tolist(), q)
        return (origin + axis * q).tolist(), (0.0, 0.0, 0.0, 1.0)

    # ----- objects
    def _anchor(self, obj_id: str, body: int) -> None:
        """Hold an object where it is (it rests where it was put)."""
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=self.world.client)
        cid = p.createConstraint(body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], pos, childFrameOrientation=orn,
                                 physicsClientId=self.world.client)
        self.object_anchor[obj_id] = cid

    def _unanchor(self, obj_id: str) -> None:
        cid = self.object_anchor.pop(obj_id, None)
        if cid is not None:
            p.removeConstraint(cid, physicsClientId=self.world.client)

    def _object_direction(self, location: str) -> np.ndarray:
        """Objects are reached from above, or through the opening of the hollow they sit in (from above
        when that hollow is a drawer's, pulled out)."""
        scene = self.world.scene
        owner = scene._cavity_owner(location)
        if owner is not None and owner in scene.parts:
            if scene.joints[owner].kind == "prismatic":
                return np.array([0.0, 0.0, 1.0])
            return scene.joints[owner].normal / np.linalg.norm(scene.joints[owner].normal)
        if location.startswith("zone_") or self._drop_in(location):
            return np.array([0.0, 0.0, 1.0])  # on the appliance's top
        # beside the appliance, on the floor: from the robot's side, so the forearm stays off the body
        return np.array([0.0, -1.0, 0.0])

    def _object_approach(self, location: str, centre: np.ndarray) -> np.ndarray | None:
        """The first approach to an object at `centre` (its way in, then leaning towards the robot) whose
        pre-contact and contact poses the arm reaches; None when none is."""
        w = self.world
        first = self._object_direction(location)
        touch = Touch("object", -1, "object", np.zeros(3), first, first, centre)
        for direction in approach_directions(touch, w.placement.base, w.scene, centre):
            orn = approach_orientation(direction)
            pre = w.solve(centre + direction * (PRE_CONTACT + w.scene.object_size() / 2), orn)
            if pre.reachable and w.solve(centre, orn, pre.joints).reachable:
                return direction
        return None

    def location_pose(self, location: str, obj_id: str) -> np.ndarray:
        """Where an object rests at `location` in robot mode: the scene's pose, except for a place inside
        the body that the scene gives no hollow (a toaster's slot, a kettle's spout): that is entered from
        the top, so the object rests on the top face, over the opening."""
        scene = self.world.scene
        if self._drop_in(location):
            s = scene.object_size()
            slot = [o.id for o in scene.hag.objects].index(obj_id)
            rank = [l.id for l in scene.hag.locations if self._drop_in(l.id)].index(location)
            x = (rank - 0.5 * (len(scene.hag.objects) - 1) + slot * 0.5) * s * 1.2
            return np.array([x, 0.0, scene.dims[2] + s / 2 + 0.002])
        pose = scene.location_pose(location, obj_id)
        owner = scene._cavity_owner(location)
        if owner is not None and owner in self.world.bank.joints and scene.joints[owner].kind == "prismatic":
            spec = scene.joints[owner]  # a drawer's hollow goes where the drawer goes
            pose = pose + spec.axis / np.linalg.norm(spec.axis) * self.world.bank.positions()[owner]
        return pose

    def _drop_in(self, location: str) -> bool:
        scene = self.world.scene
        loc = next((l for l in scene.hag.locations if l.id == location), None)
        return bool(loc is not None and loc.inside and scene._location_cavity(location) is None)

    def read_objects(self) -> dict[str, str]:
        """Each object's value read from where it is: the nearest location (robot-mode poses), held while
        the hand holds it."""
        w = self.world
        out = {}
        for obj in w.scene.hag.objects:
            pos = np.array(p.getBasePositionAndOrientation(w.scene.object_body[obj.id], physicsClientId=w.client)[0])
            nearest = min(obj.locations, key=lambda loc: float(np.linalg.norm(self.location_pose(loc, obj.id) - pos)))
            held = w.holding is not None and w.holding.what == obj.id
            out[obj.id] = f"held:{nearest}" if held else nearest
        return out

    def pick(self, obj_id: str, location: str) -> Motion:
        """Grasp an object where it is and lift it to the held pose."""
        w = self.world
        body = w.scene.object_body[obj_id]
        centre = np.array(p.getBasePositionAndOrientation(body, physicsClientId=w.client)[0])
        d = self._object_approach(location, centre)
        if d is None:
            return Motion.failed(FailureKind.OUT_OF_REACH, f"{obj_id} is out of the arm's reach")
        touch = _object_touch(obj_id, centre, d)
        self._unanchor(obj_id)
        grabbed = self._grasp_object(touch, body, obj_id, d)
        if not grabbed.ok:
            self._anchor(obj_id, body)
            return grabbed
        ee, orn = w.ee_pose()
        w.move_line(ee + d * 0.03 + np.array([0.0, 0.0, 0.04]), orn, speed=GRASP_SPEED)  # off its support, and up
        w.settle(0.1)
        return Motion()

    def _grasp_object(self, touch: Touch, body: int, obj_id: str, d: np.ndarray) -> Motion:
        """Fingers around the object and shut; an object wider than the open fingers (8 cm) is taken by
        contact with shut fingers instead. Either way a constraint holds it where the fingers touch it."""
        w = self.world
        orn = approach_orientation(d)
        wide = w.scene.object_size() > 2 * A_FINGER_OPEN - 0.005
        w.set_fingers(0.0 if wide else A_FINGER_OPEN, 0.1)
        moved = self._transit(touch.origin + d * (PRE_CONTACT + w.scene.object_size() / 2), orn, d)
        if not moved.ok:
            return moved
        # open fingers go on round it (a first touch is only a fingertip); shut ones stop at the touch
        w.move_line(touch.origin, orn, speed=GRASP_SPEED, stop=(lambda: w.touching(body)) if wide else None)
        if not wide:
            w.set_fingers(0.0, 0.25)
        centre = np.array(p.getBasePositionAndOrientation(body, physicsClientId=w.client)[0])
        between = float(np.linalg.norm(centre - w.ee_pose()[0])) <= w.scene.object_size() / 2 + 0.01
        if not (w.touching(body) or between):  # shut fingers with the object between them hold it
            w.set_fingers(A_FINGER_OPEN, 0.1)
            return Motion.failed(FailureKind.MISSED, f"the gripper closed without touching {obj_id}")
        w.attach(body, -1, obj_id, seat=w.scene.object_size() / 2 + 0.01)
        w.settle(0.2)
        return Motion()

    def _carry_to(self, target: np.ndarray) -> Motion:
        """Move the held object's centre to `target`: up a little, out in front of the appliance, across,
        and in (so it never cuts through the body or a door)."""
        w = self.world
        if w.holding is None:
            return Motion.failed(FailureKind.SLIPPED, "nothing is held")
        body = w.holding.body
        centre = np.array(p.getBasePositionAndOrientation(body, physicsClientId=w.client)[0])
        ee, orn = w.ee_pose()
        offset = ee - centre
        front = self._front_line() - FRONT_CLEARANCE
        route = [centre + np.array([0.0, 0.0, 0.03]),
                 np.array([centre[0], min(centre[1], front), centre[2] + 0.03]),
                 np.array([target[0], min(target[1], front), max(target[2], 0.0) + 0.03]),
                 target]
        for k, point in enumerate(route):
            if k < len(route) - 1 and np.linalg.norm(point - (w.ee_pose()[0] - offset)) < 0.01:
                continue
            if not w.move_line(point + offset, orn, speed=GRASP_SPEED * 2):
                return Motion.failed(FailureKind.OUT_OF_REACH, "the destination is out of the arm's reach")
        w.settle(0.3)
        centre = np.array(p.getBasePositionAndOrientation(body, physicsClientId=w.client)[0])
        if np.linalg.norm(centre - target) > 0.03:
            return Motion.failed(FailureKind.BLOCKED, "the arm was stopped on its way there")
        return Motion()

    def _front_line(self) -> float:
        """The y in front of the appliance and of every door or lid standing open now."""
        w = self.world
        front = -w.scene.dims[1] / 2
        for pid, touch in w.touches.items():
            if touch.kind == "hinge" and abs(w.bank.positions().get(pid, 0.0)) > 0.1:
                front = min(front, p.getAABB(w.scene.body, touch.link, physicsClientId=w.client)[0][1])
        return front

    def move(self, obj_id: str, destination: str) -> Motion:
        """Carry the held object to the held pose above `destination`."""
        w = self.world
        if w.holding is None or w.holding.what != obj_id:
            return Motion.failed(FailureKind.MISSED, f"the gripper does not hold {obj_id}")
        return self._carry_to(self.location_pose(destination, obj_id) + np.array([0, 0, 0.08]))

    def place(self, obj_id: str, location: str) -> Motion:
        """Put the held object down at `location` and let go."""
        w = self.world
        if w.holding is None or w.holding.what != obj_id:
            return Motion.failed(FailureKind.MISSED, f"the gripper does not hold {obj_id}")
        target = self.location_pose(location, obj_id)
        d = self._object_direction(location)
        carried = self._carry_to(target + d * 0.02)
        body = w.holding.body
        if carried.ok:
            carried = self._carry_to(target)
        w.drop()
        self._anchor(obj_id, body)
        w.set_fingers(0.04, 0.15)
        here, orn = w.ee_pose()
        w.move_line(here + d * PRE_CONTACT, orn, speed=GRASP_SPEED)
        return carried

    def wait(self, seconds: float) -> Motion:
        """The arm stays still while the appliance's time runs (simulated for at most a second)."""
        self.world.settle(min(seconds, 1.0))
        return Motion()


def _z_axis(orn: tuple[float, ...]) -> np.ndarray:
    return np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]


def _object_touch(obj_id: str, centre: np.ndarray, d: np.ndarray) -> Touch:
    """A touch at an object's centre (its `origin`), approached along `d`."""
    return Touch(obj_id, -1, "object", np.zeros(3), d, d, centre)
