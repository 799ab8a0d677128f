"""The simulated Unitree Laikago: URDF, joint map, spawn pose, motor commands, state.

Facts (DESIGN §4.8): ``laikago/laikago_toes_zup.urdf`` spawned at z = 0.48 with identity
orientation faces world +x. Its motors are joints 0,1,2 / 4,5,6 / 8,9,10 / 12,13,14 for
FR, FL, RR, RL x (abduction, hip, knee). The eight controlled motors are ordered as the
thesis's tables list them: four hips, then four knees, each in the CPG's leg order
FL, BR, FR, BL. Abduction (coronal) joints are held at 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np
import pybullet as p

from gaitlab.config import SimConfig

URDF = "laikago/laikago_toes_zup.urdf"
URDF_LORES = "laikago/laikago_toes_zup_lores.urdf"
SPAWN_HEIGHT_M = 0.48
# URDF joint index of (abduction, hip, knee) per leg, keyed by the CPG's leg names.
LEG_JOINTS = {"FL": (4, 5, 6), "BR": (8, 9, 10), "FR": (0, 1, 2), "BL": (12, 13, 14)}
LEG_ORDER = ("FL", "BR", "FR", "BL")
HIP_JOINTS = tuple(LEG_JOINTS[leg][1] for leg in LEG_ORDER)
KNEE_JOINTS = tuple(LEG_JOINTS[leg][2] for leg in LEG_ORDER)
ABDUCTION_JOINTS = tuple(LEG_JOINTS[leg][0] for leg in LEG_ORDER)
MOTOR_JOINTS = HIP_JOINTS + KNEE_JOINTS
MOTOR_NAMES = tuple(f"hip_{leg}" for leg in LEG_ORDER) + tuple(f"knee_{leg}" for leg in LEG_ORDER)
# A stable stand in URDF space (DESIGN §4.8): hip ~0, knee flexed.
STAND_POSE_RAD = np.array([0.0] * 4 + [-0.75] * 4)
# The thesis code's start (env.start_pose=stand): hips 0, knees -0.7, its laikago_toes.urdf base
# at z = 0.44, whose origin sits 3 cm below this URDF's (at the hips, not the base's centre of mass).
CODE_START_POSE_RAD = np.array([0.0] * 4 + [-0.7] * 4)
CODE_START_HEIGHT_M = 0.47


@dataclass
class RobotState:
    """Base pose and motor readings; arrays are reused between reads (copy to keep)."""

    position_m: np.ndarray = field(default_factory=lambda: np.zeros(3))
    velocity_mps: np.ndarray = field(default_factory=lambda: np.zeros(3))
    rpy_rad: np.ndarray = field(default_factory=lambda: np.zeros(3))
    body_rate_radps: np.ndarray = field(default_factory=lambda: np.zeros(3))
    world_rate_radps: np.ndarray = field(default_factory=lambda: np.zeros(3))
    motor_angles_rad: np.ndarray = field(default_factory=lambda: np.zeros(8))
    motor_velocities_radps: np.ndarray = field(default_factory=lambda: np.zeros(8))
    motor_torques_nm: np.ndarray = field(default_factory=lambda: np.zeros(8))
    finite: bool = True
    speed_mps: float = 0.0


class Laikago:
    """One Laikago in a pybullet client, driven by POSITION_CONTROL on 8 hip/knee motors.

    ``visuals=False`` skips the visual meshes (collision shapes and inertias are the URDF's
    either way, so the dynamics are identical): about 190 MB less per client, for worlds
    that never draw the robot.
    """

    def __init__(self, client: int, cfg: SimConfig, visuals: bool = True) -> None:
        self.client = client
        flags = p.URDF_USE_SELF_COLLISION if cfg.self_collision else 0
        if not visuals:
            flags |= p.URDF_IGNORE_VISUAL_SHAPES
        self.body = p.loadURDF(
            URDF_LORES if cfg.lores_meshes else URDF,
            [0.0, 0.0, SPAWN_HEIGHT_M],
            [0.0, 0.0, 0.0, 1.0],
            flags=flags,
            physicsClientId=client,
        )
        # the commanded joints: abduction (targets 0) unless left to PyBullet's default motor
        self._joints = list(ABDUCTION_JOINTS + MOTOR_JOINTS) if cfg.hold_abduction else list(MOTOR_JOINTS)
        self.max_force_nm = cfg.motor_max_force_nm
        self._forces = [cfg.motor_max_force_nm] * len(self._joints)
        self._position_gains: Optional[list[float]] = None  # None: pybullet's default gain
        self._targets = [0.0] * len(self._joints)  # abduction targets stay 0
        self._first_motor = len(self._joints) - len(MOTOR_JOINTS)
        self._motor_joints = list(MOTOR_JOINTS)
        self.state = RobotState()
        self.total_mass_kg = sum(
            p.getDynamicsInfo(self.body, link, physicsClientId=client)[0]
            for link in range(-1, p.getNumJoints(self.body, physicsClientId=client))
        )
        self.urdf_mass_kg = self.total_mass_kg
        self.base_mass_kg = p.getDynamicsInfo(self.body, -1, physicsClientId=client)[0]

    def set_actuation(self, max_force_nm: float, position_gain: Optional[float]) -> None:
        """Motor torque limit (N·m) and POSITION_CONTROL position gain (None: pybullet's default)."""
        self._forces = [float(max_force_nm)] * len(self._joints)
        self._position_gains = None if position_gain is None else [float(position_gain)] * len(self._joints)

    def set_base_mass(self, mass_kg: float, extra_kg: float = 0.0) -> None:
        """Base link mass (kg); ``total_mass_kg`` also counts ``extra_kg`` carried (a payload)."""
        p.changeDynamics(self.body, -1, mass=float(mass_kg), physicsClientId=self.client)
        self.total_mass_kg = self.urdf_mass_kg - self.base_mass_kg + float(mass_kg) + float(extra_kg)

    def reset(self, base_position_m: tuple[float, float, float], motor_angles_rad: np.ndarray) -> None:
        """Place the base (upright, facing +x, at rest) and set the 8 motor angles."""
        p.resetBasePositionAndOrientation(
            self.body, base_position_m, (0.0, 0.0, 0.0, 1.0), physicsClientId=self.client
        )
        p.resetBaseVelocity(self.body, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), physicsClientId=self.client)
        for joint in ABDUCTION_JOINTS:
            p.resetJointState(self.body, joint, 0.0, 0.0, physicsClientId=self.client)
        for joint, angle in zip(MOTOR_JOINTS, motor_angles_rad):
            p.resetJointState(self.body, joint, float(angle), 0.0, physicsClientId=self.client)
        self.command(motor_angles_rad)

    def command(self, motor_targets_rad: np.ndarray) -> None:
        """Send position targets (URDF space, rad) to the 8 motors; abduction held at 0 unless
        ``sim.hold_abduction`` is false."""
        targets = self._targets
        targets[self._first_motor:] = motor_targets_rad.tolist()
        if self._position_gains is None:
            p.setJointMotorControlArray(
                self.body,
                self._joints,
                p.POSITION_CONTROL,
                targetPositions=targets,
                forces=self._forces,
                physicsClientId=self.client,
            )
        else:
            p.setJointMotorControlArray(
                self.body, self._joints, p.POSITION_CONTROL, targetPositions=targets, forces=self._forces,
                positionGains=self._position_gains, physicsClientId=self.client,
            )

    def read(self) -> RobotState:
        """Read base pose, body- and world-frame rates and motor angles into :attr:`state`."""
        s = self.state
        position, quaternion = p.getBasePositionAndOrientation(self.body, physicsClientId=self.client)
        linear, angular = p.getBaseVelocity(self.body, physicsClientId=self.client)
        s.position_m[:] = position
        s.velocity_mps[:] = linear
        s.rpy_rad[:] = p.getEulerFromQuaternion(quaternion)
        # Body-frame angular velocity: R^T w (R row-major from the base quaternion).
        r = p.getMatrixFromQuaternion(quaternion)
        wx, wy, wz = angular
        s.world_rate_radps[:] = angular
        s.body_rate_radps[:] = (
            r[0] * wx + r[3] * wy + r[6] * wz,
            r[1] * wx + r[4] * wy + r[7] * wz,
            r[2] * wx + r[5] * wy + r[8] * wz,
        )
        joints = p.getJointStates(self.body, self._motor_joints, physicsClientId=self.client)
        s.motor_angles_rad[:] = [joint[0] for joint in joints]
        s.motor_velocities_radps[:] = [joint[1] for joint in joints]
        s.motor_torques_nm[:] = [joint[3] for joint in joints]
        # A sum is non-finite iff some term is: one check covers a blown-up simulation.
        s.finite = math.isfinite(sum(position) + sum(linear) + sum(angular) + sum(s.motor_angles_rad.tolist()))
        s.speed_mps = math.sqrt(linear[0] * linear[0] + linear[1] * linear[1] + linear[2] * linear[2])
        return s
