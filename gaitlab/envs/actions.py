"""Action models of Table 4.1: ``direct``, ``cpg`` and ``cpg_mod``.

The policy acts in [-1, 1]^n; each model rescales to Table 3.5's ranges (DESIGN §4.9) and
returns the 8 motor targets in URDF space (hips then knees, legs FL, BR, FR, BL).
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from gaitlab import cpg
from gaitlab.config import CPGConfig, MethodConfig
from gaitlab.sim.robot import STAND_POSE_RAD


def clip_unit(action: np.ndarray) -> np.ndarray:
    """``action`` clipped to [-1, 1] (two ufunc calls: cheaper than np.clip on tiny arrays)."""
    return np.minimum(np.maximum(action, -1.0), 1.0)


def rescale(action: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Map an action in [-1, 1] (clipped) linearly onto [low, high]."""
    return low + (clip_unit(action) + 1.0) * (0.5 * (high - low))


def normalize(value: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rescale`: a value in [low, high] as an action in [-1, 1]."""
    return 2.0 * (np.asarray(value, dtype=np.float64) - low) / (high - low) - 1.0


class ActionModel:
    """Base class: ``action_dim`` inputs in [-1, 1] -> 8 motor targets (rad, URDF space)."""

    action_dim: int = 0
    cpg: Optional[cpg.CPG] = None

    def reset(self, cpg_params: Optional[np.ndarray]) -> np.ndarray:
        """Start an episode; returns the motor targets to place the joints at."""
        raise NotImplementedError

    def targets(self, action: np.ndarray) -> np.ndarray:
        """Motor targets for one control step (advances the CPG where there is one)."""
        raise NotImplementedError


class DirectActions(ActionModel):
    """PPO picks the 8 hip/knee targets directly, within Table 3.4's motor ranges."""

    action_dim = 8

    def __init__(self, method: MethodConfig) -> None:
        self.low = np.array([method.hip_range_rad[0]] * 4 + [method.knee_range_rad[0]] * 4)
        self.high = np.array([method.hip_range_rad[1]] * 4 + [method.knee_range_rad[1]] * 4)
        self.initial_targets = np.clip(STAND_POSE_RAD, self.low, self.high)

    def reset(self, cpg_params: Optional[np.ndarray]) -> np.ndarray:
        return self.initial_targets.copy()

    def targets(self, action: np.ndarray) -> np.ndarray:
        return rescale(action, self.low, self.high)


class CPGActions(ActionModel):
    """PPO picks the 7 CPG parameters (Table 3.5), smoothed by Eq 3.2, fed to Eqs 3.4-3.10."""

    action_dim = 7

    def __init__(self, cpg_cfg: CPGConfig, dt_s: float) -> None:
        self.low, self.high = cpg.param_bounds(tuple(cpg_cfg.freq_range))
        self.cpg = cpg.CPG(
            dt_s,
            gamma=cpg_cfg.gamma,
            offsets_rad=tuple(cpg_cfg.phase_offsets_rad),
            knee_phase_shift_rad=cpg_cfg.knee_phase_shift_rad,
        )
        self.direction = np.array([cpg_cfg.hip_direction] * 4 + [cpg_cfg.knee_direction] * 4)
        self._motor = np.zeros(8)

    def _to_motor(self, hip: np.ndarray, knee: np.ndarray) -> np.ndarray:
        # DESIGN §4.8: pattern angles (thesis convention) -> URDF motor angles.
        self._motor[:4] = hip
        self._motor[4:] = knee
        return self._motor * self.direction

    def reset(self, cpg_params: Optional[np.ndarray]) -> np.ndarray:
        if cpg_params is None:
            raise ValueError("a CPG action model needs initial CPG parameters at reset")
        self.cpg.reset(np.clip(cpg_params, self.low, self.high), phase_rad=0.0)
        return self._to_motor(*self.cpg.current_pattern())

    def targets(self, action: np.ndarray) -> np.ndarray:
        target_params = rescale(action[:7], self.low, self.high)
        return self._to_motor(*self.cpg.step(target_params))


class ModulatedCPGActions(CPGActions):
    """``cpg_mod``: the 7 CPG parameters plus 8 residuals in [-residual_rad, residual_rad]."""

    action_dim = 15

    def __init__(self, cpg_cfg: CPGConfig, method: MethodConfig, dt_s: float) -> None:
        super().__init__(cpg_cfg, dt_s)
        self.residual_rad = method.residual_rad

    def targets(self, action: np.ndarray) -> np.ndarray:
        motor = super().targets(action)
        return motor + self.residual_rad * clip_unit(action[7:15])


def make_action_model(method: MethodConfig, cpg_cfg: CPGConfig, dt_s: float) -> ActionModel:
    """The action model named by ``method.name``."""
    if method.name == "direct":
        return DirectActions(method)
    if method.name == "cpg":
        return CPGActions(cpg_cfg, dt_s)
    if method.name == "cpg_mod":
        return ModulatedCPGActions(cpg_cfg, method, dt_s)
    raise ValueError(f"method.name: unknown method {method.name!r}; choose direct, cpg or cpg_mod")
