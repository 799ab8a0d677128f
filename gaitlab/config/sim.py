"""``sim`` and ``control``: the PyBullet world and the policy rate."""

from __future__ import annotations

from dataclasses import dataclass

from gaitlab.config.checks import require


@dataclass
class SimConfig:
    """PyBullet world settings: 500 Hz physics (thesis §3.1), solver iterations, motor force."""

    frequency_hz: int = 500
    solver_iterations: int = 50
    self_collision: bool = True
    motor_max_force_nm: float = 30.0
    gravity_mps2: float = 9.81
    lores_meshes: bool = False
    # Abduction (coronal) joints: held at 0 by POSITION_CONTROL at motor_max_force_nm (DESIGN
    # §4.8), or, false, never commanded, as in the thesis code: PyBullet's default joint motor
    # (zero target velocity) is then all that holds them.
    hold_abduction: bool = True

    def __post_init__(self) -> None:
        require(self.frequency_hz > 0, "sim.frequency_hz", "must be positive (thesis: 500)")
        require(self.solver_iterations > 0, "sim.solver_iterations", "must be positive")
        require(self.motor_max_force_nm > 0, "sim.motor_max_force_nm", "must be positive")


@dataclass
class ControlConfig:
    """Policy rate: ``action_repeat`` physics steps per action (1 = the thesis's 500 Hz policy).

    An extension beyond the thesis: the CPG and the physics stay at ``sim.frequency_hz``.
    """

    action_repeat: int = 1

    def __post_init__(self) -> None:
        require(self.action_repeat >= 1, "control.action_repeat", f"must be >= 1, got {self.action_repeat}")
