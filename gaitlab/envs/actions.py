"""Action models of Table 4.1: ``direct``, ``cpg`` and ``cpg_mod``.

Each model declares its action Box (``low``/``high``) and maps an action to the 8 motor
targets in URDF space (hips then knees, legs FL, BR, FR, BL). Two mappings
(``method.action_mapping``, DESIGN §4.9):

- ``clip`` (the thesis code's): the action *is* the parameter in its own units, inside a Box
  with Table 3.5's bounds that SB3 clips sampled actions to; the frequency entry is a
  fraction of ``cpg.freq_range``. An untrained policy (mean 0) commands the low corner.
- ``affine``: the action lives in [-1, 1] and is rescaled onto the ranges, so an untrained
  policy commands mid-range parameters.

The ``cpg_mod`` residuals have their own switch (``method.residual_mapping``): ``code`` (a
in [0, 1] -> -r + 2 r a, the thesis code's, so a zero action adds -r) or ``centred``
(a in [-1, 1] -> r a).
"""

from __future__ import annotations

from typing import Callable, Optional

import numpy as np

from gaitlab import cpg
from gaitlab.config import CPGConfig, MethodConfig
from gaitlab.methods import MethodSpec, method_spec
from gaitlab.sim.robot import STAND_POSE_RAD

UNIT_LOW, UNIT_HIGH = -1.0, 1.0


def clip_unit(action: np.ndarray) -> np.ndarray:
    """``action`` clipped to [-1, 1] (two ufunc calls: cheaper than np.clip on tiny arrays)."""
    return np.minimum(np.maximum(action, -1.0), 1.0)


def rescale(action: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Map an action in [-1, 1] (clipped) linearly onto [low, high]."""
    return low + (clip_unit(action) + 1.0) * (0.5 * (high - low))


def normalize(value: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rescale`: a value in [low, high] as an action in [-1, 1]."""
    return 2.0 * (np.asarray(value, dtype=np.float64) - low) / (high - low) - 1.0


def clip_box(action: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """``action`` clipped to [low, high] (SB3 already clips; this guards direct callers)."""
    return np.minimum(np.maximum(action, low), high)


def cpg_param_bounds(cpg_cfg: CPGConfig) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) of the CPG parameters the config allows: Table 3.5 with its freq and duty ranges."""
    return cpg.param_bounds(tuple(cpg_cfg.freq_range), tuple(cpg_cfg.duty_range))


def cpg_action_box(cpg_cfg: CPGConfig, mapping: str) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) of the 7 CPG-parameter actions under ``mapping`` (clip | affine)."""
    if mapping == "affine":
        return np.full(7, UNIT_LOW), np.full(7, UNIT_HIGH)
    low, high = cpg_param_bounds(cpg_cfg)
    low[0], high[0] = 0.0, 1.0  # the frequency entry is a fraction of freq_range
    return low, high


class ActionModel:
    """Base class: an action in the Box [low, high] -> 8 motor targets (rad, URDF space).
    Subclasses are built from ``(method, cpg_cfg, dt_s)`` and registered with :func:`registered`."""

    spec: MethodSpec  # set by @registered: the action layout of gaitlab.methods
    cpg: Optional[cpg.CPG] = None
    low: np.ndarray
    high: np.ndarray

    @property
    def action_dim(self) -> int:
        """Length of the action vector (the registered layout's)."""
        return self.spec.action_dim

    def reset(self, cpg_params: Optional[np.ndarray]) -> np.ndarray:
        """Start an episode; returns the motor targets to place the joints at."""
        raise NotImplementedError

    def targets(self, action: np.ndarray) -> np.ndarray:
        """Motor targets for one control step (advances the CPG where there is one)."""
        raise NotImplementedError

    def hold_action(self, params: Optional[np.ndarray]) -> np.ndarray:
        """The constant action that holds CPG ``params`` (no residuals), or the stand pose."""
        raise NotImplementedError


ACTION_MODELS: dict[str, type[ActionModel]] = {}


def registered(name: str) -> Callable[[type[ActionModel]], type[ActionModel]]:
    """Class decorator: ``cls`` is the action model of method ``name`` (a row of gaitlab.methods)."""

    def register(cls: type[ActionModel]) -> type[ActionModel]:
        cls.spec = method_spec(name)
        ACTION_MODELS[name] = cls
        return cls

    return register


@registered("direct")
class DirectActions(ActionModel):
    """PPO picks the 8 hip/knee targets directly, within Table 3.4's motor ranges."""

    def __init__(self, method: MethodConfig, cpg_cfg: CPGConfig, dt_s: float) -> None:
        self.motor_low = np.array([method.hip_range_rad[0]] * 4 + [method.knee_range_rad[0]] * 4)
        self.motor_high = np.array([method.hip_range_rad[1]] * 4 + [method.knee_range_rad[1]] * 4)
        self.mapping = method.action_mapping
        if self.mapping == "clip":
            self.low, self.high = self.motor_low, self.motor_high
        else:
            self.low, self.high = np.full(8, UNIT_LOW), np.full(8, UNIT_HIGH)
        self.initial_targets = np.clip(STAND_POSE_RAD, self.motor_low, self.motor_high)

    def reset(self, cpg_params: Optional[np.ndarray]) -> np.ndarray:
        return self.initial_targets.copy()

    def targets(self, action: np.ndarray) -> np.ndarray:
        if self.mapping == "clip":
            return clip_box(action, self.motor_low, self.motor_high)
        return rescale(action, self.motor_low, self.motor_high)

    def hold_action(self, params: Optional[np.ndarray]) -> np.ndarray:
        if self.mapping == "clip":
            return self.initial_targets.copy()
        return normalize(self.initial_targets, self.motor_low, self.motor_high)


@registered("cpg")
class CPGActions(ActionModel):
    """PPO picks the 7 CPG parameters (Table 3.5), smoothed by Eq 3.2, fed to Eqs 3.4-3.10."""

    def __init__(self, method: MethodConfig, cpg_cfg: CPGConfig, dt_s: float) -> None:
        self.param_low, self.param_high = cpg_param_bounds(cpg_cfg)
        self.mapping = method.action_mapping
        self.param_action_low, self.param_action_high = cpg_action_box(cpg_cfg, self.mapping)
        self.low, self.high = self.param_action_low, self.param_action_high
        self._freq_low = self.param_low[0]
        self._freq_span = self.param_high[0] - self.param_low[0]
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

    def target_params(self, action: np.ndarray) -> np.ndarray:
        """The 7 CPG-parameter targets (f in Hz, angles in rad) an action commands."""
        if self.mapping == "affine":
            return rescale(action[self.spec.cpg_block], self.param_low, self.param_high)
        params = clip_box(action[self.spec.cpg_block], self.param_action_low, self.param_action_high)
        params[0] = self._freq_low + params[0] * self._freq_span
        return params

    def reset(self, cpg_params: Optional[np.ndarray]) -> np.ndarray:
        """Start from ``cpg_params`` as given: the start gait may lie outside Table 3.5
        (the thesis code draws d from [0.3, 0.7] and f up to 5 Hz)."""
        if cpg_params is None:
            raise ValueError("a CPG action model needs initial CPG parameters at reset")
        self.cpg.reset(cpg_params, phase_rad=0.0)
        return self._to_motor(*self.cpg.current_pattern())

    def targets(self, action: np.ndarray) -> np.ndarray:
        return self._to_motor(*self.cpg.step(self.target_params(action)))

    def hold_action(self, params: Optional[np.ndarray]) -> np.ndarray:
        params = np.asarray(params, dtype=np.float64)
        if self.mapping == "affine":
            return clip_unit(normalize(params, self.param_low, self.param_high))
        action = clip_box(params, self.param_low, self.param_high)
        action[0] = (action[0] - self._freq_low) / self._freq_span
        return action


def zero_residual_action(residual_mapping: str) -> np.ndarray:
    """The 8 residual entries of a cpg_mod action that command no residual under ``residual_mapping``."""
    return np.full(8, 0.5 if residual_mapping == "code" else 0.0)


@registered("cpg_mod")
class ModulatedCPGActions(CPGActions):
    """``cpg_mod``: the 7 CPG parameters plus 8 residuals in [-residual_rad, residual_rad]."""

    def __init__(self, method: MethodConfig, cpg_cfg: CPGConfig, dt_s: float) -> None:
        super().__init__(method, cpg_cfg, dt_s)
        self.residual_rad = method.residual_rad
        self.residual_mapping = method.residual_mapping
        res_low = 0.0 if self.residual_mapping == "code" else UNIT_LOW
        self.low = np.concatenate([self.low, np.full(8, res_low)])
        self.high = np.concatenate([self.high, np.full(8, UNIT_HIGH)])

    def residuals(self, action: np.ndarray) -> np.ndarray:
        """The 8 motor residuals (rad) an action commands."""
        if self.residual_mapping == "code":
            a = np.minimum(np.maximum(action[self.spec.residual_block], 0.0), 1.0)
            return self.residual_rad * (2.0 * a - 1.0)
        return self.residual_rad * clip_unit(action[self.spec.residual_block])

    def targets(self, action: np.ndarray) -> np.ndarray:
        motor = super().targets(action)
        return motor + self.residuals(action)

    def zero_residual_action(self) -> np.ndarray:
        """The 8 residual entries of an action that command no residual."""
        return zero_residual_action(self.residual_mapping)

    def hold_action(self, params: Optional[np.ndarray]) -> np.ndarray:
        return np.concatenate([super().hold_action(params), self.zero_residual_action()])


def make_action_model(method: MethodConfig, cpg_cfg: CPGConfig, dt_s: float) -> ActionModel:
    """The action model registered for ``method.name``."""
    if method.name not in ACTION_MODELS:
        raise ValueError(f"method.name: no action model is registered for {method.name!r}; "
                         f"registered: {', '.join(ACTION_MODELS)}")
    return ACTION_MODELS[method.name](method, cpg_cfg, dt_s)
