"""`RobotBackend`: what a robot offers the closed loop, and the pybullet Panda that implements it.

The contract is small on purpose (reset, execute an atomic action, close), so a real arm fits the same
seam: `execute` must run the action on the hardware and report what the appliance now *is*, read from
sensors, never from the command sent. See docs/robot.md for a worked outline of a real-arm backend.

`PandaBackend` splits the work in two. Physics decides what the arm did to the appliance (which key's
joint passed its press threshold, which detent a knob or door settled in); the symbolic `Simulator`
decides what the appliance makes of it (rules, displays, programs, time). Each press event becomes
`press(key, 1)` (or `hold(key, s)` for a held key), and each part found in another detent becomes
the HAG move to that node. Parts the appliance moves itself (a lever popping up) are then driven to
the simulator's node by their detent motors, and a move the appliance refuses springs back.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Mapping, Protocol, runtime_checkable

import numpy as np

from mage_cli.hag.model import Hag, Part
from mage_cli.plan.action import Action
from mage_cli.plan.values import Rotation
from mage_cli.robot.camera import planner_image
from mage_cli.robot.noise import Noise, NoiseSource
from mage_cli.robot.primitives import FailureKind, Motion, Primitives
from mage_cli.robot.world import FrameRecorder, Placement, RobotWorld
from mage_cli.sim.symbolic.engine import GUARD_VIOLATED, HELD, Simulator, State

MOVE_VERBS = ("open", "close", "push", "pull", "lift", "lower", "toggle", "set")
OPENING = {"open": "max", "pull": "max", "lift": "max", "close": "min", "push": "min", "lower": "min"}


@dataclass
class ActionResult:
    """One executed action: what was asked, what the arm did, what the appliance registered."""

    action: str
    ok: bool
    failure: str | None
    detail: str
    registered: list[str]  # the HAG actions read back from the joints, in order
    state: dict[str, Any]
    expected: dict[str, Any] | None  # the state the action would give in the symbolic simulator
    sim_seconds: float
    wall_seconds: float
    kind: str  # the primitive family: press | hold | rotate | hinge | slide | switch | pull | object | wait
    image: np.ndarray | None = field(default=None, repr=False)

    def to_json(self, timings: bool = True) -> dict[str, Any]:
        """A JSON-ready record (the image is written separately); without `timings`, no wall-clock time,
        so that two runs of one seed write the same bytes."""
        out = {"action": self.action, "primitive": self.kind, "ok": self.ok, "failure": self.failure,
               "detail": self.detail, "registered": self.registered, "state": self.state,
               "expected": self.expected, "sim_seconds": round(self.sim_seconds, 3)}
        return out | ({"wall_seconds": round(self.wall_seconds, 3)} if timings else {})


@runtime_checkable
class RobotBackend(Protocol):
    """A robot that runs atomic actions on an appliance and reports the appliance's state."""

    name: str

    def reset(self, initial: Mapping[str, Any]) -> tuple[dict[str, Any], np.ndarray | None]:
        """Put the appliance in `initial` and the arm at home: (state, observation image)."""
        ...

    def execute(self, action: Action) -> ActionResult:
        """Run one atomic action and report its result and the state it left."""
        ...

    def close(self) -> None:
        """Release the robot and its simulator or hardware."""
        ...


def pybullet_reset_object(world: RobotWorld, obj_id: str, pos: np.ndarray) -> None:
    """Put an object at `pos`, at rest (episode start only)."""
    import pybullet as p

    body = world.scene.object_body[obj_id]
    p.resetBasePositionAndOrientation(body, pos.tolist(), [0, 0, 0, 1], physicsClientId=world.client)
    p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=world.client)


class PandaBackend:
    """A Franka Panda in the pybullet scene of one HAG appliance."""

    name = "pybullet-panda"

    def __init__(self, hag: Hag, *, noise: Noise = Noise(), seed: int = 0, gui: bool = False,
                 frame_every: int = 0, frame_size: int = 160, image_size: int = 224,
                 observe: bool = True, placement: Placement | None = None) -> None:
        self.hag = hag
        self.sim = Simulator(hag)
        self.world = RobotWorld(hag, placement, gui=gui, recorder=FrameRecorder(frame_every, frame_size))
        self.noise = NoiseSource(noise, seed)
        self.primitives = Primitives(self.world, self.noise)
        self.image_size = image_size
        self.observe = observe
        self.state: State = self.sim.initial_state()
        self.parts: dict[str, Part] = {part.id: part for part in hag.parts}

    # ----- contract
    def reset(self, initial: Mapping[str, Any]) -> tuple[dict[str, Any], np.ndarray | None]:
        """Appliance to `initial` (joints set, as an appliance is found), arm at home."""
        self.state = self.sim.from_dict(dict(initial))
        scene = self.world.scene
        scene.set_state(scene.initial_state() | self.sim.to_dict(self.state))
        self.world.release()
        self.world.drop()
        self.world.home()
        values = self.sim.to_dict(self.state)
        for obj in self.hag.objects:  # where robot mode keeps them (a slot's object waits on top, over it)
            where = str(values[obj.id]).removeprefix(HELD)
            pybullet_reset_object(self.world, obj.id, self.primitives.location_pose(where, obj.id))
        self.primitives.anchor_objects()
        self._sync()
        self.world.settle(0.2)
        self.world.bank.take_events()
        return self.sim.to_dict(self.state), self._image()

    def execute(self, action: Action) -> ActionResult:
        """Run the action's primitive, read the joints back, apply what they say to the simulator."""
        wall, sim_t = time.perf_counter(), self.world.time
        before = self.state
        expected_result = self.sim.apply(before, action)
        expected = self.sim.to_dict(expected_result.state) if expected_result.ok else None
        kind, motion, part_id = self._run(action)
        registered = self._register(action, part_id)
        self._sync()
        self.world.retreat()
        after = self.sim.to_dict(self.state)
        ok, failure, detail = self._verdict(action, motion, part_id, registered, expected, expected_result, after)
        return ActionResult(str(action), ok, failure, detail, [str(a) for a in registered], after, expected,
                            self.world.time - sim_t, time.perf_counter() - wall, kind, self._image())

    def close(self) -> None:
        """Disconnect the simulation."""
        self.world.close()

    # ----- running
    def _run(self, action: Action) -> tuple[str, Motion, str | None]:
        name = action.name
        prim = self.primitives
        self._latch()
        if name == "wait":
            self.state = self.sim.apply(self.state, action).state
            self._sync()  # what the appliance moved itself meanwhile (a lever popping up) is not read as the arm's
            return "wait", prim.wait(float(action.args[0])), None
        if name in ("pick", "move", "place"):
            return "object", self._object(action), None
        part = self._part(str(action.args[0]))
        if part is None:
            return "unknown", Motion.failed(FailureKind.UNKNOWN_TARGET, f"no part is called {action.args[0]!r}"), None
        touch = self.world.touches.get(part.id)
        if touch is None:
            why = ("it is not in the scene: the HAG gives it no layout (face, x, y, w, h; docs/hag-format.md)"
                   if part.id not in self.world.scene.parts else "it has no moving joint (a display or a fixed part)")
            return "none", Motion.failed(FailureKind.UNSUPPORTED, f"{part.name} cannot be operated: {why}"), part.id
        if name == "press":
            return "press", prim.press(part.id, int(action.args[1])), part.id
        if name == "hold":
            return "hold", prim.press(part.id, 1, hold=float(action.args[1])), part.id
        if touch.kind == "press":  # a key asked to toggle or set: it is pressed
            return "press", prim.press(part.id, 1), part.id
        if name == "rotate":
            rotation = action.args[2]
            assert isinstance(rotation, Rotation)
            sign = 1.0 if rotation.direction == "clockwise" else -1.0
            return "rotate", prim.manipulate(part.id, sign * np.radians(rotation.degrees), relative=True), part.id
        target = self._target_position(part, action)
        if target is None:
            return touch.kind, Motion.failed(FailureKind.NO_EFFECT, f"{name} names no other position of {part.name}"), part.id
        return touch.kind, prim.manipulate(part.id, target), part.id

    def _part(self, name: str) -> Part | None:
        try:
            return self.sim.resolve_part(name)
        except Exception:  # an unknown name is a failed action, reported as such
            return None

    def _target_position(self, part: Part, action: Action) -> float | None:
        """The joint position an open/close/push/pull/lift/lower/toggle/set aims for."""
        positions = self.world.scene.joints[part.id].positions
        if not positions:
            return None
        ids = [n.id for n in part.nodes]
        current = self.sim.to_dict(self.state).get(part.id)
        expected = self.sim.apply(self.state, action)
        if expected.ok:
            node = self.sim.to_dict(expected.state).get(part.id)
            if node in ids and node != current:
                return positions[ids.index(node)]
        if action.name == "set":
            try:
                label = self.sim._label(part, str(action.args[1]))
            except Exception:
                return None
            return positions[ids.index(label)] if label in ids else None
        if action.name == "toggle" and current in ids and len(ids) == 2:
            return positions[1 - ids.index(current)]
        end = OPENING.get(action.name)
        if end is None:
            return None
        goal = max(positions) if end == "max" else min(positions)
        return None if current in ids and positions[ids.index(current)] == goal else goal

    def _object(self, action: Action) -> Motion:
        prim, sim = self.primitives, self.sim
        try:
            obj = sim.objects[sim._resolve(sim._object_names, str(action.args[0]), "object", "unknown_object")]
        except Exception:
            return Motion.failed(FailureKind.UNKNOWN_TARGET, f"no object is called {action.args[0]!r}")
        value = str(self.sim.to_dict(self.state)[obj.id])
        where = value.removeprefix(HELD)
        try:
            locations = [sim._resolve(sim._location_names, str(a), "location", "unknown_location") for a in action.args[1:]]
        except Exception:
            return Motion.failed(FailureKind.UNKNOWN_TARGET, f"{action}: unknown location")
        if action.name == "pick":
            return prim.pick(obj.id, where)
        if action.name == "move":
            return prim.move(obj.id, locations[-1])
        return prim.place(obj.id, locations[-1])

    # ----- reading back
    def _latch(self) -> None:
        """Latch the doors, lids and drawers the appliance forbids moving now (its interlocks)."""
        bank = self.world.bank
        bank.latched.clear()
        for pid in bank.joints:
            part = self.parts[pid]
            verbs = {e.action for e in part.edges if e.action in MOVE_VERBS}
            if not verbs:
                continue
            results = [self.sim.apply(self.state, Action(v, (part.name,))) for v in verbs if v not in ("set",)]
            if results and all(r.refusal is not None and r.refusal.kind == GUARD_VIOLATED for r in results):
                bank.latched.add(pid)

    def _register(self, action: Action, part_id: str | None) -> list[Action]:
        """The HAG actions the joints say happened, applied to the simulator in order."""
        bank, registered = self.world.bank, []
        for event in bank.take_events():
            part = self.parts[event.part_id]
            held = int(event.held)
            if action.name == "hold" and event.part_id == part_id and held >= 1:
                registered.append(Action("hold", (part.name, held)))
            else:
                registered.append(Action("press", (part.name, 1)))
        positions = bank.positions()
        current = self.sim.to_dict(self.state)
        moves = []
        for pid, joint in bank.joints.items():
            part = self.parts[pid]
            if joint.role != "detent" or not part.stateful:
                continue
            node = part.nodes[int(np.argmin([abs(positions[pid] - d) for d in joint.detents]))].id
            if node != current.get(pid):
                move = self._move_to(part, current[pid], node, positions[pid])
                if move is not None:
                    moves.append(move)
        if action.name in ("pick", "move", "place"):
            moves += self._object_moves(action)
        for act in registered + moves:
            result = self.sim.apply(self.state, act)
            self.state = result.state
        return registered + moves

    def _move_to(self, part: Part, source: str, node: str, q: float) -> Action | None:
        """The HAG action taking `part` from `source` to `node` (the joint's reading)."""
        if self.world.touches[part.id].kind == "rotate":
            positions = self.world.scene.joints[part.id].positions
            ids = [n.id for n in part.nodes]
            delta = positions[ids.index(node)] - positions[ids.index(source)]
            direction = "clockwise" if delta > 0 else "counterclockwise"
            for degrees in (round(abs(float(np.degrees(delta)))), self._edge_degrees(part, source, node, direction)):
                if degrees:
                    act = Action("rotate", (part.name, part.node(node).label, Rotation(direction, float(degrees))))
                    if self.sim.apply(self.state, act).ok:
                        return act
            return None
        for edge in part.edges:
            if edge.target == node and edge.source in (source, None) and edge.action in MOVE_VERBS:
                act = Action("set", (part.name, part.node(node).label)) if edge.action == "set" else Action(edge.action, (part.name,))
                if self.sim.apply(self.state, act).ok:
                    return act
        return None

    def _edge_degrees(self, part: Part, source: str, node: str, direction: str) -> int:
        """The summed edge angles from `source` to `node` turning in `direction` (0 when none)."""
        here, total = source, 0.0
        for _ in range(len(part.nodes) + 1):
            edge = next((e for e in part.edges if e.action == "rotate" and e.source == here
                         and e.direction == direction and e.angle), None)
            if edge is None:
                return 0
            total += float(edge.angle or 0)
            here = edge.target or here
            if here == node:
                return round(total)
        return 0

    def _object_moves(self, action: Action) -> list[Action]:
        """Objects are read back by where they are: picked, carried, put down."""
        read = self.primitives.read_objects()
        current = self.sim.to_dict(self.state)
        out = []
        for obj in self.hag.objects:
            now, was = read.get(obj.id), current.get(obj.id)
            if now == was or now is None:
                continue
            holding = self.world.holding
            held_now = holding is not None and holding.what == obj.id
            where_was = str(was).removeprefix(HELD)
            where_now = str(now).removeprefix(HELD)
            if held_now and not str(was).startswith(HELD):
                out.append(Action("pick", (obj.name,)))
                if where_now != where_was:
                    out.append(Action("move", (obj.name, where_was, where_now)))
            elif held_now and where_now != where_was:
                out.append(Action("move", (obj.name, where_was, where_now)))
            elif not held_now and str(was).startswith(HELD):
                if where_now != where_was:
                    out.append(Action("move", (obj.name, where_was, where_now)))
                out.append(Action("place", (obj.name, where_now)))
        return out

    def _sync(self) -> None:
        """Drive each detent part to the simulator's node (the appliance moves its own parts, and a move
        it refused springs back) and redraw the displays."""
        bank, scene = self.world.bank, self.world.scene
        current = self.sim.to_dict(self.state)
        for pid, joint in bank.joints.items():
            part = self.parts[pid]
            if joint.role == "detent" and part.stateful and pid in current:
                ids = [n.id for n in part.nodes]
                if current[pid] in ids:
                    bank.commanded[pid] = joint.detents[ids.index(current[pid])]
        self.world.settle(0.3)
        bank.commanded.clear()
        scene.show(current)

    def _verdict(self, action: Action, motion: Motion, part_id: str | None, registered: list[Action],
                 expected: dict[str, Any] | None, expected_result: Any, after: dict[str, Any]) -> tuple[bool, str | None, str]:
        if expected is not None and after == expected:
            return True, None, motion.detail
        others = [a for a in registered if a.target and part_id is not None
                  and self._part(a.target) is not None and self._part(a.target).id != part_id]
        if others:
            return False, FailureKind.WRONG_PART.value, f"registered {', '.join(map(str, others))} instead"
        if not motion.ok:
            return False, motion.failure.value if motion.failure else None, motion.detail
        if expected is None:
            refusal = expected_result.refusal
            return False, FailureKind.REFUSED.value, refusal.message if refusal else ""
        return False, FailureKind.NO_EFFECT.value, "the appliance's state is not the one the action gives"

    def _image(self) -> np.ndarray | None:
        return planner_image(self.world, self.image_size) if self.observe else None
