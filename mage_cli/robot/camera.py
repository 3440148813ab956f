"""Cameras of a robot episode: the planner's view of the appliance, and the episode camera that
shows the arm at work (GIF frames and the contact sheet)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from mage_cli.sim.bullet.render import Camera, FOV, render

if TYPE_CHECKING:
    from mage_cli.robot.world import RobotWorld


def episode_camera(world: "RobotWorld") -> Camera:
    """From the front-left, above: the appliance, the arm and the gripper's work in one view."""
    w, d, h = world.scene.dims
    target = np.array([0.0, -d / 2 - 0.12, h * 0.55])
    span = max(w, h, 0.25) + 0.3
    direction = np.array([-0.75, -1.0, 0.55])
    eye = target + direction / np.linalg.norm(direction) * span * 1.9
    return Camera(tuple(eye), tuple(target), (0.0, 0.0, 1.0), FOV, 0.05, 10.0)


def episode_image(world: "RobotWorld", size: int) -> np.ndarray:
    """An RGB frame of the episode camera."""
    return render(world.scene, "front", size, episode_camera(world)).rgb


def planner_image(world: "RobotWorld", size: int = 224) -> np.ndarray:
    """What the planner is shown: the scene camera's front view, taken as if the arm had parked out of it
    (the arm is hidden from this render rather than moved: a park motion would cost time and sweep
    across the panel)."""
    with world.hidden_arm():
        return render(world.scene, "front", size).rgb
