"""Disturbances that touch the simulator: a payload on the trunk, pushes, ground friction.

Extensions beyond the thesis (its §5.2 future work), used by the env only when configured
(``env.randomize``, ``env.push``).
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from gaitlab.config import PushConfig


class Payload:
    """A collision-free box of variable mass held on the trunk by a fixed constraint."""

    HEIGHT_M = 0.12  # above the base origin: on top of the trunk
    HALF_EXTENTS_M = (0.05, 0.05, 0.03)

    def __init__(self, client: int, robot_body: int) -> None:
        self.client, self.robot = client, robot_body
        visual = p.createVisualShape(p.GEOM_BOX, halfExtents=list(self.HALF_EXTENTS_M), rgbaColor=[0.9, 0.5, 0.1, 1],
                                     physicsClientId=client)
        self.body = p.createMultiBody(baseMass=1.0, baseCollisionShapeIndex=-1, baseVisualShapeIndex=visual,
                                      basePosition=[0, 0, 1], physicsClientId=client)
        self.constraint = p.createConstraint(robot_body, -1, self.body, -1, p.JOINT_FIXED, [0, 0, 0],
                                             [0, 0, self.HEIGHT_M], [0, 0, 0], physicsClientId=client)
        p.changeConstraint(self.constraint, maxForce=1e5, physicsClientId=client)

    def place(self, mass_kg: float, offset_xy_m: tuple[float, float]) -> None:
        """Set the mass and the offset on the trunk, and put the box there (after the robot's reset)."""
        mass_kg = max(mass_kg, 1e-4)
        # A body without a collision shape gets zero inertia, which Bullet treats as infinite:
        # the box could not turn, and through the fixed constraint neither could the trunk.
        p.changeDynamics(self.body, -1, mass=mass_kg, localInertiaDiagonal=box_inertia(mass_kg, self.HALF_EXTENTS_M),
                         physicsClientId=self.client)
        pivot = [offset_xy_m[0], offset_xy_m[1], self.HEIGHT_M]
        p.removeConstraint(self.constraint, physicsClientId=self.client)
        position, orientation = p.getBasePositionAndOrientation(self.robot, physicsClientId=self.client)
        world, _ = p.multiplyTransforms(position, orientation, pivot, [0, 0, 0, 1])
        p.resetBasePositionAndOrientation(self.body, world, orientation, physicsClientId=self.client)
        p.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
        self.constraint = p.createConstraint(self.robot, -1, self.body, -1, p.JOINT_FIXED, [0, 0, 0], pivot,
                                             [0, 0, 0], physicsClientId=self.client)
        p.changeConstraint(self.constraint, maxForce=1e5, physicsClientId=self.client)


def box_inertia(mass_kg: float, half_extents_m: tuple[float, float, float]) -> list[float]:
    """Principal moments of inertia (kg·m²) of a solid box: m/3 · (b² + c²) from half-extents."""
    a, b, c = half_extents_m
    return [mass_kg / 3.0 * (b * b + c * c), mass_kg / 3.0 * (a * a + c * c), mass_kg / 3.0 * (a * a + b * b)]


class Push:
    """One horizontal push on the base: force = impulse / duration over [t0, t0 + duration)."""

    def __init__(self, cfg: PushConfig) -> None:
        self.cfg = cfg
        self.start_s = math.inf
        self.force_n = np.zeros(3)

    def reset(self, rng: np.random.Generator) -> dict[str, float]:
        """Draw the push of this episode; returns its time and direction."""
        self.start_s = float(rng.uniform(self.cfg.time_s[0], self.cfg.time_s[1]))
        direction = self.cfg.direction_deg if self.cfg.direction_deg is not None else float(rng.uniform(0, 360))
        angle = math.radians(direction)
        magnitude = self.cfg.impulse_ns / self.cfg.duration_s
        self.force_n = np.array([magnitude * math.cos(angle), magnitude * math.sin(angle), 0.0])
        return {"push_time_s": self.start_s, "push_direction_deg": direction, "push_impulse_ns": self.cfg.impulse_ns}

    def apply(self, client: int, body: int, t_s: float) -> None:
        """Apply the force for this physics step if ``t_s`` lies in the push window."""
        if self.start_s <= t_s < self.start_s + self.cfg.duration_s:
            position, _ = p.getBasePositionAndOrientation(body, physicsClientId=client)
            p.applyExternalForce(body, -1, self.force_n.tolist(), position, p.WORLD_FRAME, physicsClientId=client)


def set_friction(client: int, bodies: list[int], friction: float) -> None:
    """Lateral friction of every terrain body."""
    for body in bodies:
        p.changeDynamics(body, -1, lateralFriction=friction, physicsClientId=client)
