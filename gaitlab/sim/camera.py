"""The robot's head camera: view/projection matrices and 128x128 RGB frames (DESIGN §4.12).

Mount (thesis §3.2.1, DESIGN §4.12): the eye sits ``forward_offset_m`` (0.2 m) ahead of the
base origin along the body's forward axis (+x of the base frame) and ``up_offset_m`` above
it along the body's up axis, and looks along body forward with body up as the image's up,
so the view pitches, rolls and yaws with the base. Vertical field of view 90 deg, near 0.1 m,
far 30 m. Frames come from ``getCameraImage`` with the CPU renderer (``ER_TINY_RENDERER``),
which works in DIRECT mode without a display.

Frames are ``(height, width, 3)`` uint8 arrays in RGB order, row 0 at the top of the image
(the same layout PIL gives when it reads the collected PNGs back).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np
import pybullet as p


@dataclass(frozen=True)
class CameraPose:
    """Where a camera is and where it looks: eye, a point ahead on its axis, image up."""

    eye_m: tuple[float, float, float]
    target_m: tuple[float, float, float]
    up: tuple[float, float, float]


def body_axes(rpy_rad: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """(forward, up) unit vectors in the world of a body with these roll/pitch/yaw (rad)."""
    r = np.asarray(p.getMatrixFromQuaternion(p.getQuaternionFromEuler([float(a) for a in rpy_rad]))).reshape(3, 3)
    return r[:, 0].copy(), r[:, 2].copy()


def mount_pose(base_position_m: Sequence[float], base_rpy_rad: Sequence[float], cfg: Any) -> CameraPose:
    """The head-camera pose for a base at this position (m) and roll/pitch/yaw (rad)."""
    forward, up = body_axes(base_rpy_rad)
    eye = np.asarray(base_position_m, dtype=float) + cfg.forward_offset_m * forward + cfg.up_offset_m * up
    return CameraPose(tuple(eye.tolist()), tuple((eye + forward).tolist()), tuple(up.tolist()))


def view_matrix(pose: CameraPose) -> tuple[float, ...]:
    """pybullet's 16-float view matrix for ``pose``."""
    return tuple(p.computeViewMatrix(list(pose.eye_m), list(pose.target_m), list(pose.up)))


def projection_matrix(cfg: Any) -> tuple[float, ...]:
    """pybullet's 16-float perspective projection (vertical FOV, square pixels)."""
    aspect = cfg.width_px / cfg.height_px
    return tuple(p.computeProjectionMatrixFOV(cfg.fov_deg, aspect, cfg.near_m, cfg.far_m))


def articulated_bodies(client: int) -> list[int]:
    """Ids of the bodies with joints (the robot; terrain boxes and the ground have none)."""
    ids = (p.getBodyUniqueId(i, physicsClientId=client) for i in range(p.getNumBodies(physicsClientId=client)))
    return [body for body in ids if p.getNumJoints(body, physicsClientId=client) > 0]


def _set_transparent(client: int, bodies: Sequence[int]) -> list[tuple[int, int, tuple[float, ...]]]:
    """Make every visual shape of ``bodies`` fully transparent; returns what to restore."""
    saved = []
    for body in bodies:
        for shape in p.getVisualShapeData(body, physicsClientId=client):
            link, rgba = shape[1], tuple(shape[7])
            saved.append((body, link, rgba))
            p.changeVisualShape(body, link, rgbaColor=[rgba[0], rgba[1], rgba[2], 0.0], physicsClientId=client)
    return saved


def render(client: int, pose: CameraPose, cfg: Any, hidden_bodies: Sequence[int] = ()) -> np.ndarray:
    """RGB frame (height, width, 3) uint8 seen from an arbitrary camera ``pose``.

    ``hidden_bodies`` are made transparent for this frame only (colours restored after).
    """
    saved = _set_transparent(client, hidden_bodies)
    try:
        _, _, rgba, _, _ = p.getCameraImage(
            cfg.width_px,
            cfg.height_px,
            viewMatrix=view_matrix(pose),
            projectionMatrix=projection_matrix(cfg),
            renderer=p.ER_TINY_RENDERER,
            flags=p.ER_NO_SEGMENTATION_MASK,
            physicsClientId=client,
        )
    finally:
        for body, link, colour in saved:
            p.changeVisualShape(body, link, rgbaColor=list(colour), physicsClientId=client)
    rgba = np.asarray(rgba, dtype=np.uint8).reshape(cfg.height_px, cfg.width_px, 4)
    return np.ascontiguousarray(rgba[:, :, :3])


def robot_view(
    client: int, base_position_m: Sequence[float], base_rpy_rad: Sequence[float], cfg: Any, hide_robot: bool = True
) -> np.ndarray:
    """RGB frame from the head camera of a base at this pose (e.g. ``RobotState`` fields).

    The robot lies outside its own camera's view (the eye is inside the trunk's front and
    everything nearer than ``near_m`` is clipped; the tests check the frames are identical),
    so by default it is made transparent while rendering: the CPU renderer then skips its
    meshes, about 4-6x cheaper per frame here.
    """
    hidden = articulated_bodies(client) if hide_robot else ()
    return render(client, mount_pose(base_position_m, base_rpy_rad, cfg), cfg, hidden)
