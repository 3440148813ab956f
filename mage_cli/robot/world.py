"""The physical world of a robot episode: an appliance scene with simulated joints and a Panda.

Time runs at 240 Hz. The arm follows Cartesian paths by IK on waypoints a few millimetres apart and
joint position control; every simulation step also ticks the appliance's joints (`JointBank`), so
springs, detents, stops and press events happen while the arm moves. Grasps of parts and objects are
fixed constraints made only where the fingers touch the thing grasped (`grasp`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pybullet as p

from mage_cli.hag.model import Hag
from mage_cli.robot import arm as A
from mage_cli.robot.joints import JointBank
from mage_cli.sim.bullet.scene import ApplianceScene

DT = 1.0 / 240.0
STEPS_PER_WAYPOINT = 4
WAYPOINT_TOLERANCE = 0.001  # metres: a path's waypoints need not be solved finer (the motors lag more)
GRIP_FORCE = 60.0  # newtons a constraint grasp holds before the part slips out
FINGER_FORCE = 20.0


@dataclass
class Placement:
    """Where the Panda's base stands and which way it faces."""

    base: np.ndarray
    yaw: float
    face: str

    def to_json(self) -> dict[str, Any]:
        """A record for episode logs."""
        return {"base": [round(float(v), 4) for v in self.base], "yaw": round(self.yaw, 4), "face": self.face}


@dataclass
class Grasp:
    """A held part or object: the constraint and what it holds."""

    constraint: int
    body: int
    link: int
    what: str  # a part or object id


@dataclass
class FrameRecorder:
    """Key images of the episode for the GIF: one every `every` simulation steps (0: none)."""

    every: int = 0
    size: int = 160
    frames: list[np.ndarray] = field(default_factory=list)


class RobotWorld:
    """An appliance scene, its simulated joints and a Panda at a placement."""

    def __init__(self, hag: Hag, placement: Placement | None = None, *, gui: bool = False,
                 recorder: FrameRecorder | None = None) -> None:
        from mage_cli.robot.placement import choose_placement, reach, touches

        self.scene = ApplianceScene(hag, gui=gui)
        self.client = self.scene.client
        p.setGravity(0, 0, -9.81, physicsClientId=self.client)
        p.setTimeStep(DT, physicsClientId=self.client)
        p.setPhysicsEngineParameter(numSolverIterations=30, physicsClientId=self.client)
        self.ground = self._ground()
        self.bank = JointBank.build(self.scene)
        if placement is None:
            self.placement, found = choose_placement(self.scene)
        else:
            self.placement, found = placement, None
        self.robot = A.load_panda(self.client, self.placement.base, self.placement.yaw, A.PARK)
        for link in range(-1, 12):  # the base stands below the floor plane, which must not push it
            p.setCollisionFilterPair(self.robot, self.ground, link, -1, 0, physicsClientId=self.client)
        # the IK's own copy of the appliance: arm poses are checked against it before the arm moves
        self.ik = A.ShadowIk(self.placement.base, self.placement.yaw, ApplianceScene(hag))
        self.touches = touches(self.scene)
        self.reach = found if found is not None else reach(self.ik, self.scene, self.touches, self.placement.base)
        self.q = A.PARK.copy()
        self.fingers = A.FINGER_OPEN
        self.grasp: Grasp | None = None  # a part held by the fingertips
        self.holding: Grasp | None = None  # an object held in the hand
        self.time = 0.0
        self.recorder = recorder or FrameRecorder()
        self._steps = 0
        self.drive()

    def _ground(self) -> int:
        col = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=self.client)
        ground = p.createMultiBody(0, col, -1, [0, 0, 0], physicsClientId=self.client)
        # the scene draws its own floor; without this the plane would render as pybullet's checkerboard
        p.changeVisualShape(ground, -1, rgbaColor=[0, 0, 0, 0], physicsClientId=self.client)
        return ground

    # ----- stepping
    def drive(self) -> None:
        """Send the arm and finger targets to the joint motors."""
        p.setJointMotorControlArray(self.robot, list(A.ARM_JOINTS), p.POSITION_CONTROL, targetPositions=self.q.tolist(),
                                    forces=A.ARM_FORCES.tolist(), positionGains=[0.15] * 7,
                                    physicsClientId=self.client)
        p.setJointMotorControlArray(self.robot, list(A.FINGER_JOINTS), p.POSITION_CONTROL,
                                    targetPositions=[self.fingers] * 2, forces=[FINGER_FORCE] * 2,
                                    physicsClientId=self.client)

    def step(self, n: int = 1) -> None:
        """Advance the physics `n` steps, ticking the appliance's joints and the frame recorder."""
        for _ in range(n):
            p.stepSimulation(physicsClientId=self.client)
            self.time += DT
            self._steps += 1
            self.bank.update(self.time)
            rec = self.recorder
            if rec.every and self._steps % rec.every == 0:
                rec.frames.append(self.snapshot(rec.size))

    def snapshot(self, size: int) -> np.ndarray:
        """An RGB image of the scene with the arm, from the front-right (the episode camera)."""
        from mage_cli.robot.camera import episode_image

        return episode_image(self, size)

    # ----- arm state
    def joints(self) -> np.ndarray:
        """The arm's measured joint positions."""
        states = p.getJointStates(self.robot, list(A.ARM_JOINTS), physicsClientId=self.client)
        return np.array([s[0] for s in states])

    def ee_pose(self) -> tuple[np.ndarray, tuple[float, ...]]:
        """The measured end-effector position and orientation."""
        state = p.getLinkState(self.robot, A.EE_LINK, computeForwardKinematics=True, physicsClientId=self.client)
        return np.array(state[4]), tuple(state[5])

    def clear(self, joints: np.ndarray, allowed: tuple[int, ...] = ()) -> bool:
        """Whether the arm at `joints` would be clear of the appliance as its parts stand now (touching
        only the links `allowed`)."""
        parts = {j.link: q for j, q in zip(self.bank.joints.values(), self.bank.positions().values())}
        return not self.ik.collides(joints, parts, allowed)

    def solve(self, pos: np.ndarray, orn: tuple[float, ...] | None, seed: np.ndarray | None = None,
              tolerance: float = 5e-4, restarts: bool = True) -> A.IkSolution:
        """IK for a pose, seeded by the current targets."""
        return self.ik.solve(pos, orn, self.q if seed is None else seed, tolerance, restarts)

    # ----- motion
    def move_line(self, target: np.ndarray, orn: tuple[float, ...], *, speed: float = 0.2,
                  stop: Any = None) -> bool:
        """Follow a straight line to `target` at `speed` m/s, orientation slerped; False if a waypoint is
        out of reach. `stop()` is asked after each waypoint and ends the move early when true."""
        start, start_orn = self.ee_pose()
        length = float(np.linalg.norm(target - start))
        n = max(1, int(np.ceil(length / (speed * DT * STEPS_PER_WAYPOINT))))
        for k in range(1, n + 1):
            t = k / n
            pos = start + (target - start) * t
            q_orn = p.getQuaternionSlerp(start_orn, orn, t) if start_orn != orn else orn
            sol = self.solve(pos, q_orn, tolerance=WAYPOINT_TOLERANCE, restarts=k == n)
            if sol.error > 0.02:
                return False
            self.q = sol.joints
            self.drive()
            self.step(STEPS_PER_WAYPOINT)
            if stop is not None and stop():
                return True
        return True

    def move_joints(self, target: np.ndarray, speed: float = 1.0) -> None:
        """Interpolate the arm's targets to `target` in joint space, the largest joint at `speed` rad/s."""
        start = self.q.copy()
        n = max(1, int(np.ceil(float(np.max(np.abs(target - start))) / (speed * DT * STEPS_PER_WAYPOINT))))
        for k in range(1, n + 1):
            self.q = start + (target - start) * k / n
            self.drive()
            self.step(STEPS_PER_WAYPOINT)

    def settle_at(self, target: np.ndarray, tolerance: float = 0.005, limit: float = 1.0) -> bool:
        """Hold the targets until the gripper is within `tolerance` of `target` (at most `limit` s)."""
        for _ in range(int(limit / (DT * 10))):
            if np.linalg.norm(self.ee_pose()[0] - target) <= tolerance:
                return True
            self.step(10)
        return bool(np.linalg.norm(self.ee_pose()[0] - target) <= tolerance)

    def settle(self, seconds: float = 0.25) -> None:
        """Hold the current targets for a while (the arm catches up, joints settle)."""
        self.step(max(1, int(seconds / DT)))

    def set_fingers(self, opening: float, seconds: float = 0.2) -> None:
        """Open (FINGER_OPEN) or close (0) the fingers and wait for them."""
        self.fingers = opening
        self.drive()
        self.step(int(seconds / DT))

    def home(self) -> None:
        """The arm at its park pose, at rest, fingers open (an episode's start)."""
        self.q = A.PARK.copy()
        self.fingers = A.FINGER_OPEN
        for j, q in zip(A.ARM_JOINTS, self.q):
            p.resetJointState(self.robot, j, float(q), 0.0, physicsClientId=self.client)
        for j in A.FINGER_JOINTS:
            p.resetJointState(self.robot, j, A.FINGER_OPEN, 0.0, physicsClientId=self.client)
        self.drive()

    def retreat(self, distance: float = 0.08) -> None:
        """Back out along the gripper's axis, away from what it worked on."""
        here, orn = self.ee_pose()
        z = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]
        self.move_line(here - z * distance, orn, speed=0.3)
        self.settle(0.1)

    def hidden_arm(self) -> "_HiddenArm":
        """A context in which renders do not show the arm (the scene camera's view, as if it had parked)."""
        return _HiddenArm(self)

    # ----- contact and grasps
    def touching(self, body: int, link: int | None = None) -> bool:
        """Whether the arm touches `body` (or one of its links)."""
        kwargs = {} if link is None else {"linkIndexB": link}
        return bool(p.getContactPoints(self.robot, body, physicsClientId=self.client, **kwargs))

    def attach(self, body: int, link: int, what: str, seat: float | None = None, pivot: bool = False) -> Grasp:
        """A fixed constraint (with `pivot`, a point one) from the gripper to (body, link) at their current
        relative pose; with `seat`, an object is seated that far behind the fingertips (in the hand, its collisions with the hand off),
        so the fingertips stay free to push a key or pull a door while it is held."""
        ee_pos, ee_orn = self.ee_pose()
        if link >= 0:
            state = p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=self.client)
            pos, orn = state[4], state[5]
        else:
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
        if seat is not None:
            pos, _ = p.multiplyTransforms(ee_pos.tolist(), ee_orn, [0.0, 0.0, -seat], [0, 0, 0, 1])
            for robot_link in range(-1, 12):
                p.setCollisionFilterPair(self.robot, body, robot_link, -1, 0, physicsClientId=self.client)
        inv_pos, inv_orn = p.invertTransform(pos, orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, ee_pos.tolist(), ee_orn)
        kind = p.JOINT_POINT2POINT if pivot else p.JOINT_FIXED  # a pivot: a handle the panel turns about
        cid = p.createConstraint(body, link, self.robot, A.EE_LINK, kind, [0, 0, 0], rel_pos, [0, 0, 0],
                                 parentFrameOrientation=rel_orn, childFrameOrientation=[0, 0, 0, 1],
                                 physicsClientId=self.client)
        p.changeConstraint(cid, maxForce=GRIP_FORCE, physicsClientId=self.client)
        grasp = Grasp(cid, body, link, what)
        if link < 0:
            self.holding = grasp
        else:
            self.grasp = grasp
        return grasp

    def release(self) -> None:
        """Let go of the part the fingertips hold (an object held in the hand stays)."""
        if self.grasp is not None:
            p.removeConstraint(self.grasp.constraint, physicsClientId=self.client)
            self.bank.held.discard(self.grasp.what)
            self.grasp = None

    def drop(self) -> None:
        """Let go of the object held in the hand; it collides with the hand again."""
        if self.holding is not None:
            p.removeConstraint(self.holding.constraint, physicsClientId=self.client)
            for robot_link in range(-1, 12):
                p.setCollisionFilterPair(self.robot, self.holding.body, robot_link, -1, 1, physicsClientId=self.client)
            self.holding = None

    def link_point(self, link: int, local: np.ndarray) -> np.ndarray:
        """World position of a point given in a link's frame (body axes at joint zero)."""
        state = p.getLinkState(self.scene.body, link, computeForwardKinematics=True, physicsClientId=self.client)
        pos, _ = p.multiplyTransforms(state[4], state[5], local.tolist(), [0, 0, 0, 1])
        return np.array(pos)

    def close(self) -> None:
        """Disconnect both clients."""
        self.ik.close()
        self.scene.close()


class _HiddenArm:
    """Makes the arm's links transparent for a render, then gives them back their colours."""

    def __init__(self, world: RobotWorld) -> None:
        self.world = world
        self.colours: list[tuple[int, tuple[float, ...]]] = []

    def __enter__(self) -> None:
        w = self.world
        self.colours = [(int(v[1]), tuple(v[7])) for v in p.getVisualShapeData(w.robot, physicsClientId=w.client)]
        for link, _ in self.colours:
            p.changeVisualShape(w.robot, link, rgbaColor=[1, 1, 1, 0], physicsClientId=w.client)

    def __exit__(self, *exc: object) -> None:
        w = self.world
        for link, rgba in self.colours:
            p.changeVisualShape(w.robot, link, rgbaColor=list(rgba), physicsClientId=w.client)
