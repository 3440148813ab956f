"""The Franka Panda of `pybullet_data`: loading, inverse kinematics and joint position control.

Inverse kinematics runs on a *shadow* Panda in its own DIRECT client, so refining a solution (a few
IK rounds, each seeded by the last) never disturbs the simulated arm. The IK is null-space IK with the
arm's joint limits and a rest pose: without them pybullet returns targets past the limits that the
joint motors cannot follow (docs/robot-design.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

import mage_cli.sim.bullet  # noqa: F401  (first: pybullet's start-up line goes to stderr, not stdout)
import pybullet as p
import pybullet_data

PANDA_URDF = "franka_panda/panda.urdf"
ARM_JOINTS = tuple(range(7))
FINGER_JOINTS = (9, 10)
EE_LINK = 11  # panda_grasptarget: between the fingertips, its z axis the approach direction
LOWER = np.array([-2.9671, -1.8326, -2.9671, -3.1416, -2.9671, -0.0873, -2.9671])
UPPER = np.array([2.9671, 1.8326, 2.9671, 0.0, 2.9671, 3.8223, 2.9671])
REST = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785])
PARK = np.array([-1.35, -0.5, 0.0, -2.4, 0.0, 1.9, 0.785])  # swung to the right (doors hinge left): out of the front camera's view
ARM_FORCES = np.array([87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0])
FINGER_OPEN = 0.04  # metres per finger
IK_ROUNDS = 4
# starting poses for the IK besides the caller's seed: the rest pose, elbow lower, wrist flipped, reaching low
IK_SEEDS = (REST, np.array([0.0, 0.3, 0.0, -1.8, 0.0, 2.2, 0.785]), np.array([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, -0.785]),
            np.array([0.0, 0.6, 0.0, -1.2, 0.0, 1.9, 0.785]), np.array([0.0, -0.8, 0.0, -2.6, 0.0, 1.6, 0.785]),
            np.array([0.3, 0.9, -0.3, -1.0, 0.2, 2.4, 0.785]), np.array([-0.3, 0.9, 0.3, -1.0, -0.2, 2.4, 0.785]),
            np.array([0.0, 1.2, 0.0, -0.6, 0.0, 2.6, 0.0]))
IK_TOLERANCE = 0.005  # metres: a pose the IK misses by more is out of reach


@dataclass(frozen=True)
class IkSolution:
    """Arm joint targets for a pose, and how far their forward kinematics lands from it."""

    joints: np.ndarray
    error: float  # metres between the asked and the reached end-effector position
    angle_error: float  # radians between the asked and the reached orientation

    @property
    def reachable(self) -> bool:
        """Within the IK tolerance in position and 0.1 rad in orientation."""
        return self.error <= IK_TOLERANCE and self.angle_error <= 0.1


def load_panda(client: int, base: np.ndarray, yaw: float, pose: np.ndarray | None = None) -> int:
    """A fixed-base Panda at `base` turned by `yaw` about z, arm at `pose` (the rest pose), fingers open."""
    orn = p.getQuaternionFromEuler([0.0, 0.0, yaw])
    robot = p.loadURDF(f"{pybullet_data.getDataPath()}/{PANDA_URDF}", base.tolist(), orn, useFixedBase=True,
                       flags=p.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT, physicsClientId=client)
    for j, q in zip(ARM_JOINTS, REST if pose is None else pose):
        p.resetJointState(robot, j, float(q), physicsClientId=client)
    for j in FINGER_JOINTS:
        p.resetJointState(robot, j, FINGER_OPEN, physicsClientId=client)
    return robot


def look_along(direction: np.ndarray, roll: float = 0.0) -> tuple[float, float, float, float]:
    """Orientation whose z axis (the gripper's approach) is `direction`, turned `roll` about it.

    The gripper's x axis is kept as horizontal as the direction allows, so fingers close sideways."""
    z = direction / np.linalg.norm(direction)
    ref = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(ref, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    c, s = np.cos(roll), np.sin(roll)
    x, y = c * x + s * y, -s * x + c * y
    return matrix_to_quat(np.column_stack([x, y, z]))


def matrix_to_quat(m: np.ndarray) -> tuple[float, float, float, float]:
    """A rotation matrix as a pybullet (x, y, z, w) quaternion."""
    t = np.trace(m)
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        q = ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s)
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q4 = [0.0, 0.0, 0.0, 0.0]
        q4[i] = 0.25 * s
        q4[j] = (m[j, i] + m[i, j]) / s
        q4[k] = (m[k, i] + m[i, k]) / s
        q4[3] = (m[k, j] - m[j, k]) / s
        q = tuple(q4)
    return tuple(float(v) for v in q)  # type: ignore[return-value]


def quat_angle(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    """The angle in radians between two orientations."""
    dot = abs(float(np.dot(a, b)))
    return float(2.0 * np.arccos(min(1.0, dot)))


def _cost(found: IkSolution) -> float:
    return found.error + 0.05 * found.angle_error


def _better(best: IkSolution | None, found: IkSolution) -> IkSolution:
    """The better of two solutions (position error first, orientation weighted in)."""
    return found if best is None or _cost(found) < _cost(best) else best


def _solved(found: IkSolution, tolerance: float) -> bool:
    return found.error < tolerance and found.angle_error < 0.01


class ShadowIk:
    """Null-space IK on a Panda of its own client, refined over a few rounds from a seed. Given a `scene`
    (an appliance scene of its own), it also checks arm poses for collisions with the appliance."""

    def __init__(self, base: np.ndarray, yaw: float, scene: Any = None) -> None:
        self.scene = scene
        self.client = scene.client if scene is not None else p.connect(p.DIRECT)
        self.robot = load_panda(self.client, base, yaw)

    def collides(self, joints: np.ndarray, parts: dict[int, float], allowed: tuple[int, ...] = ()) -> bool:
        """Whether the arm at `joints` touches the appliance with its joints at `parts` (link -> position),
        other than its links `allowed`."""
        if self.scene is None:
            return False
        self._set(joints)
        body = self.scene.body
        for link, q in parts.items():
            p.resetJointState(body, link, q, physicsClientId=self.client)
        p.performCollisionDetection(physicsClientId=self.client)
        return any(c[4] not in allowed for c in p.getContactPoints(self.robot, body, physicsClientId=self.client))

    def move_base(self, base: np.ndarray, yaw: float) -> None:
        """Stand the shadow arm elsewhere (trying placements without loading the arm again)."""
        p.resetBasePositionAndOrientation(self.robot, base.tolist(), p.getQuaternionFromEuler([0.0, 0.0, yaw]),
                                          physicsClientId=self.client)

    def _set(self, joints: np.ndarray) -> None:
        for j, q in zip(ARM_JOINTS, joints):
            p.resetJointState(self.robot, j, float(q), physicsClientId=self.client)

    def ee_pose(self, joints: np.ndarray) -> tuple[np.ndarray, tuple[float, ...]]:
        """Forward kinematics of the end effector for arm joints `joints`."""
        self._set(joints)
        state = p.getLinkState(self.robot, EE_LINK, computeForwardKinematics=True, physicsClientId=self.client)
        return np.array(state[4]), tuple(state[5])

    def solve(self, pos: np.ndarray, orn: tuple[float, ...] | None, seed: np.ndarray | None = None,
              tolerance: float = 5e-4, restarts: bool = True, starts: int | None = None) -> IkSolution:
        """Arm joints reaching (`pos`, `orn`; any orientation when None): refined from `seed`, then, while the
        answer is not within `tolerance` metres, from the other starting poses (null-space IK has local
        minima). Without `restarts` only the seed is refined: a path's waypoints must not jump branches;
        `starts` caps how many starting poses are tried (a quick check)."""
        best: IkSolution | None = None
        tried = ([seed] if seed is not None else []) + (list(IK_SEEDS) if restarts or seed is None else [])
        rounds = IK_ROUNDS if starts is None else 2
        for start in tried[:starts]:
            best = _better(best, self._refine(pos, orn, np.array(start, dtype=float), tolerance, rounds))
            if _solved(best, tolerance):
                break
        assert best is not None
        return best

    def _refine(self, pos: np.ndarray, orn: tuple[float, ...] | None, joints: np.ndarray, tolerance: float,
                rounds: int = IK_ROUNDS) -> IkSolution:
        ranges = (UPPER - LOWER).tolist()
        best: IkSolution | None = None
        for _ in range(rounds):
            self._set(joints)
            extra = {} if orn is None else {"targetOrientation": list(orn)}
            out = p.calculateInverseKinematics(
                self.robot, EE_LINK, pos.tolist(), lowerLimits=LOWER.tolist(), upperLimits=UPPER.tolist(),
                jointRanges=ranges, restPoses=joints.tolist(), maxNumIterations=100, residualThreshold=1e-5,
                physicsClientId=self.client, **extra)
            joints = np.clip(np.array(out[:7]), LOWER, UPPER)
            reached, reached_orn = self.ee_pose(joints)
            angle = 0.0 if orn is None else quat_angle(reached_orn, orn)
            best = _better(best, IkSolution(joints, float(np.linalg.norm(reached - pos)), angle))
            if _solved(best, tolerance):
                break
        assert best is not None
        return best

    def close(self) -> None:
        """Disconnect the shadow client."""
        if self.scene is not None:
            self.scene.close()
        elif p.isConnected(self.client):
            p.disconnect(self.client)
