"""The appliance's joints made physical: stops, springs, detents, latches, and press events.

`ApplianceScene` only *sets* its joints. In robot mode every part's joint is simulated instead, and
each gets a motor whose job depends on the part and the moment:

- a button or key is a spring back to rest (a weak position motor), between stops at rest and at
  full travel; a press is its joint passing 60 % of the travel (rising edge), whichever key it was;
- a knob, switch, slider, lever, door, drawer or lid settles into its nearest node (a detent: a
  position motor of moderate force), except while the gripper holds it (friction only);
- a part the appliance forbids moving now (its HAG interlock) is latched by a strong motor.

pybullet does not enforce joint limits on a `createMultiBody` link (`changeDynamics` limits are
ignored for them), so the stops are motors too: a joint past a stop is driven back to it by a stiff
position motor, as a mechanical stop with finite stiffness would.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from mage_cli.sim.bullet import geometry as g
from mage_cli.sim.bullet.scene import ApplianceScene

PRESS_AT = 0.6  # share of a button's travel that registers a press
RELEASE_AT = 0.3  # share of the travel below which a pressed button counts as released
SPRING_FORCE = 4.0  # newtons: a key's return spring
DETENT_FORCE = 3.0  # N or N m: what holds a knob, door or slide in its detent
FRICTION_FORCE = 0.05  # N or N m: what a held part's joint resists with
DRIVE_FORCE = 20.0  # the appliance's own actuators (a toaster lever popping up, a door released)
LATCH_FORCE = 400.0  # a latched part does not move for the arm
STOP_FORCE = 800.0  # what a stop pushes back with


@dataclass
class PartJoint:
    """One part's simulated joint: its stops, detent positions and current motor mode."""

    part_id: str
    link: int
    role: str  # button | detent
    lo: float
    hi: float
    detents: tuple[float, ...]
    mode: tuple = ()  # the last motor command sent (so unchanged commands are not resent)


@dataclass(frozen=True)
class PressEvent:
    """A key's joint passed the press threshold at `down` and came back at `up` (seconds, sim time)."""

    part_id: str
    down: float
    up: float | None = None

    @property
    def held(self) -> float:
        """How long the key stayed down (0 while it still is)."""
        return 0.0 if self.up is None else self.up - self.down


@dataclass
class JointBank:
    """All simulated part joints of one scene."""

    scene: ApplianceScene
    joints: dict[str, PartJoint] = field(default_factory=dict)
    held: set[str] = field(default_factory=set)  # parts the gripper holds now
    latched: set[str] = field(default_factory=set)  # parts the appliance forbids moving now
    commanded: dict[str, float] = field(default_factory=dict)  # parts the appliance drives itself, to where
    events: list[PressEvent] = field(default_factory=list)
    _down: dict[str, float] = field(default_factory=dict)

    @classmethod
    def build(cls, scene: ApplianceScene) -> "JointBank":
        """Joints for every moving part of the scene, motors set to their resting role."""
        bank = cls(scene)
        for pid, part in scene.parts.items():
            spec = scene.joints[pid]
            if spec.kind == "fixed" or part.is_display:
                continue
            link = scene.link_of[pid]
            if part.kind in ("button", "key") and spec.kind == "prismatic":
                bank.joints[pid] = PartJoint(pid, link, "button", 0.0, g.BUTTON_TRAVEL, (0.0,))
            elif spec.positions:
                lo, hi = min(spec.positions), max(spec.positions)
                bank.joints[pid] = PartJoint(pid, link, "detent", lo, hi, tuple(spec.positions))
        for joint in bank.joints.values():
            p.setJointMotorControl2(scene.body, joint.link, p.VELOCITY_CONTROL, targetVelocity=0.0, force=0.0,
                                    physicsClientId=scene.client)
        bank.update(0.0)
        return bank

    def buttons(self) -> list[PartJoint]:
        """The key-like joints."""
        return [j for j in self.joints.values() if j.role == "button"]

    def positions(self) -> dict[str, float]:
        """Every simulated joint's position."""
        links = [j.link for j in self.joints.values()]
        states = p.getJointStates(self.scene.body, links, physicsClientId=self.scene.client) if links else []
        return {pid: float(s[0]) for pid, s in zip(self.joints, states)}

    def nearest_detent(self, part_id: str, q: float) -> float:
        """The detent position nearest to `q`."""
        detents = self.joints[part_id].detents
        return detents[int(np.argmin([abs(q - d) for d in detents]))]

    def update(self, now: float) -> None:
        """One control tick: motors for the current positions, and press events of the keys."""
        for pid, q in self.positions().items():
            joint = self.joints[pid]
            self._motor(joint, q)
            if joint.role == "button":
                self._watch(joint, q, now)

    def _motor(self, joint: PartJoint, q: float) -> None:
        # past a stop: pushed back a little inside it (a stop holding the joint exactly at its end would
        # also hold it there against a motion back into range)
        margin = 0.02 * max(joint.hi - joint.lo, 1e-3)
        if q < joint.lo - 1e-4:
            mode: tuple = ("pos", joint.lo + margin, STOP_FORCE)
        elif q > joint.hi + 1e-4:
            mode = ("pos", joint.hi - margin, STOP_FORCE)
        elif joint.part_id in self.commanded:
            mode = ("pos", self.commanded[joint.part_id], DRIVE_FORCE)
        elif joint.part_id in self.latched:
            mode = ("pos", self.nearest_detent(joint.part_id, q), LATCH_FORCE)
        elif joint.role == "button":
            mode = ("pos", 0.0, SPRING_FORCE)
        elif joint.part_id in self.held:
            mode = ("vel", 0.0, FRICTION_FORCE)
        else:
            mode = ("pos", self.nearest_detent(joint.part_id, q), DETENT_FORCE)
        if mode == joint.mode:
            return
        joint.mode = mode
        body, client = self.scene.body, self.scene.client
        if mode[0] == "vel":
            p.setJointMotorControl2(body, joint.link, p.VELOCITY_CONTROL, targetVelocity=0.0, force=mode[2],
                                    physicsClientId=client)
        else:
            p.setJointMotorControl2(body, joint.link, p.POSITION_CONTROL, targetPosition=mode[1], force=mode[2],
                                    positionGain=0.3, velocityGain=1.0, physicsClientId=client)

    def _watch(self, joint: PartJoint, q: float, now: float) -> None:
        travel = joint.hi - joint.lo
        pid = joint.part_id
        if pid not in self._down and q >= joint.lo + PRESS_AT * travel:
            self._down[pid] = now
            self.events.append(PressEvent(pid, now))
        elif pid in self._down and q <= joint.lo + RELEASE_AT * travel:
            down = self._down.pop(pid)
            index = max(i for i, e in enumerate(self.events) if e.part_id == pid and e.up is None)
            self.events[index] = PressEvent(pid, down, now)

    def take_events(self) -> list[PressEvent]:
        """The press events since the last call (a key still down is reported as held so far)."""
        done = [e for e in self.events if e.up is not None]
        self.events = [e for e in self.events if e.up is None]
        return done
