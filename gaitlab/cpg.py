"""Parameterized CPG gait of the thesis (section 3.2.3, Eqs 3.2 and 3.4-3.10).

Four coupled oscillators, one per leg, share a master phase that advances at frequency f
(Eq 3.4). Each leg's phase is warped by the duty factor d so that stance (a fraction d of
the cycle) maps to [0, pi) and swing to [pi, 2*pi) (Eq 3.5); the hip follows a cosine of the
warped phase (Eq 3.6) and the knee a piecewise cubic profile scaled by the stance or swing
amplitude (Eqs 3.7-3.10). The seven parameters move toward the policy's targets through the
proportional filter of Eq 3.2.

Angles are radians in the thesis's convention (o_k > 0); mapping to URDF motor signs is the
robot layer's job (DESIGN section 4.8). Pure numpy: nothing here imports the simulator.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, Optional

import numpy as np

PARAM_NAMES: tuple[str, ...] = ("f", "A_h", "A_st", "A_sw", "d", "o_h", "o_k")
"""Frequency (Hz), hip amplitude, knee stance/swing amplitudes, duty factor, hip/knee offsets (rad)."""

LEG_ORDER: tuple[str, ...] = ("FL", "BR", "FR", "BL")
# Eq 3.4: fixed sequential 90 degree shift in the order FL, BR, FR, BL (DESIGN section 4.7).
DEFAULT_PHASE_OFFSETS_RAD: tuple[float, ...] = (0.0, math.pi / 2, math.pi, 3 * math.pi / 2)
# The thesis code's offsets (FR 0, FL pi, RR pi/2, RL 3pi/2) in LEG_ORDER: each leg lags the
# previous one by 90 degrees (a lateral-sequence walk); gaitlab's config default.
CODE_PHASE_OFFSETS_RAD: tuple[float, ...] = (0.0, 3 * math.pi / 2, math.pi, math.pi / 2)

TWO_PI = 2.0 * math.pi
_PI = math.pi
_N_PARAMS = len(PARAM_NAMES)
_D_INDEX = PARAM_NAMES.index("d")

# Table 3.5 action ranges for everything but f, in PARAM_NAMES order after f.
_TABLE_3_5 = ((0.0, 1.0), (0.0, 0.5), (0.0, 1.0), (0.5, 0.95), (0.0, 0.4), (0.3, 0.7))


def param_bounds(
    freq_range: Sequence[float] = (1.5, 4.0), duty_range: Optional[Sequence[float]] = None
) -> tuple[np.ndarray, np.ndarray]:
    """Return (low, high) float64 arrays (7,) of Table 3.5's ranges; f in Hz, angles in rad.

    ``duty_range`` replaces Table 3.5's d range [0.5, 0.95] (the thesis code's slope PPO+CPG
    env used [0.05, 0.95]).
    """
    if len(freq_range) != 2 or not 0.0 <= float(freq_range[0]) <= float(freq_range[1]):
        raise ValueError(f"freq_range must be (low, high) with 0 <= low <= high, got {freq_range!r}")
    low = np.array([float(freq_range[0])] + [lo for lo, _ in _TABLE_3_5], dtype=np.float64)
    high = np.array([float(freq_range[1])] + [hi for _, hi in _TABLE_3_5], dtype=np.float64)
    if duty_range is not None:
        if len(duty_range) != 2 or not 0.0 < float(duty_range[0]) <= float(duty_range[1]) < 1.0:
            raise ValueError(f"duty_range must be (low, high) with 0 < low <= high < 1, got {duty_range!r}")
        low[_D_INDEX], high[_D_INDEX] = float(duty_range[0]), float(duty_range[1])
    return low, high


PARAM_LOW, PARAM_HIGH = param_bounds()
PARAM_LOW.setflags(write=False)
PARAM_HIGH.setflags(write=False)


def as_param_array(params: Any) -> np.ndarray:
    """Return the seven CPG parameters as a new float64 array (7,) in PARAM_NAMES order."""
    if isinstance(params, Mapping):
        missing = [k for k in PARAM_NAMES if k not in params]
        if missing:
            raise ValueError(f"CPG params missing key(s) {missing}; expected keys {PARAM_NAMES}")
        values = [params[k] for k in PARAM_NAMES]
    elif isinstance(params, (str, bytes)):
        raise TypeError(f"CPG params cannot be a string: {params!r}")
    elif any(hasattr(params, k) for k in PARAM_NAMES):
        missing = [k for k in PARAM_NAMES if not hasattr(params, k)]
        if missing:
            raise ValueError(f"CPG params object {type(params).__name__} missing attribute(s) {missing}")
        values = [getattr(params, k) for k in PARAM_NAMES]
    else:
        values = params
    try:
        arr = np.array(values, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"CPG params must be numbers in order {PARAM_NAMES}, got {params!r}") from exc
    if arr.shape != (_N_PARAMS,):
        raise ValueError(f"CPG params need {_N_PARAMS} values {PARAM_NAMES}, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"CPG params must be finite, got {dict(zip(PARAM_NAMES, arr.tolist()))}")
    return arr


def _check_duty(d: float) -> None:
    if not 0.0 < d < 1.0:
        raise ValueError(f"duty factor d must be in (0, 1) (Table 3.5: [0.5, 0.95]), got {d}")


def advance_phase(phase_rad: float, f_hz: float, dt_s: float) -> float:
    """Return the master phase (rad, in [0, 2*pi)) after dt_s seconds at f_hz."""
    # Eq 3.4: the oscillator advances by 2*pi*f*dt, wrapped modulo 2*pi.
    phase = (phase_rad + TWO_PI * f_hz * dt_s) % TWO_PI
    return phase - TWO_PI if phase >= TWO_PI else phase  # float rounding can give exactly 2*pi


def leg_phases(phase_rad: float, offsets_rad: Sequence[float] = DEFAULT_PHASE_OFFSETS_RAD) -> np.ndarray:
    """Return the leg phases (rad, (4,) in LEG_ORDER), (master phase + offset) mod 2*pi."""
    # Eq 3.4: Theta_i = (phase + pi/2 * i) mod 2*pi with the default offsets.
    return np.mod(phase_rad + np.asarray(offsets_rad, dtype=np.float64), TWO_PI)


def warp_phase(phases: Any, d: float) -> np.ndarray:
    """Return duty-factor-warped phases (rad): stance [0, 2*pi*d) -> [0, pi), swing -> [pi, 2*pi]."""
    d = float(d)
    _check_duty(d)
    ph = np.asarray(phases, dtype=np.float64)
    # Eq 3.5: duty-factor phase warp, continuous at 2*pi*d where both branches give pi.
    return np.where(ph < TWO_PI * d, ph / (2.0 * d), (ph + TWO_PI * (1.0 - 2.0 * d)) / (2.0 * (1.0 - d)))


def knee_profile(phi_prime: Any) -> np.ndarray:
    """Return the dimensionless cubic knee profile Gamma in [0, 1] for phi' in [0, 1]."""
    x = np.asarray(phi_prime, dtype=np.float64)
    y = x - 0.5
    # Eq 3.9: Gamma(0) = 0, Gamma(1/2) = 1, Gamma(1) = 0, zero slope at all three.
    return np.where(x < 0.5, -16.0 * x**3 + 12.0 * x**2, 16.0 * y**3 - 12.0 * y**2 + 1.0)


def pattern(phases: Any, params: Any, knee_phase_shift_rad: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Return (hip, knee) target angles in rad (thesis convention) for leg phases in rad."""
    f, A_h, A_st, A_sw, d, o_h, o_k = as_param_array(params).tolist()
    ph = np.mod(np.asarray(phases, dtype=np.float64), TWO_PI)
    phi_h = warp_phase(ph, d)  # Eq 3.5
    hip = A_h * np.cos(phi_h) + o_h  # Eq 3.6
    phi_k = np.mod(phi_h + knee_phase_shift_rad, TWO_PI)  # phi_k = phi_h + psi_hk
    amp = np.where(phi_k < _PI, A_st, A_sw)  # Eq 3.7: stance or swing amplitude
    phi_prime = 2.0 * np.mod(phi_k / TWO_PI, 0.5)  # Eq 3.8: each half-cycle resized to [0, 1)
    knee = amp * knee_profile(phi_prime) + o_k  # Eqs 3.9-3.10
    return hip, knee


def filter_params(current: Any, target: Any, gamma: float, dt_s: float) -> np.ndarray:
    """Return parameters moved toward target: current + gamma*(target - current)*dt (units of input)."""
    # Eq 3.2: proportional filter, time constant 1/gamma seconds. gamma*dt = 1 (e.g. gamma = 500
    # at 500 Hz) is an instantaneous change; gamma*dt > 1 overshoots the target.
    cur = np.asarray(current, dtype=np.float64)
    return cur + (gamma * dt_s) * (np.asarray(target, dtype=np.float64) - cur)


def random_params(
    rng: np.random.Generator,
    freq_range: Sequence[float] = (1.5, 4.0),
    duty_range: Optional[Sequence[float]] = None,
) -> np.ndarray:
    """Return a float64 array (7,) drawn uniformly within :func:`param_bounds` (f in Hz, rad)."""
    low, high = param_bounds(freq_range, duty_range)
    return rng.uniform(low, high)


class CPG:
    """Stateful pattern generator stepped once per control step (Eqs 3.2, 3.4-3.10).

    ``phase_rad`` is the master phase (rad, [0, 2*pi)); ``params`` the current (filtered)
    parameters, a float64 array (7,) that is replaced, never mutated, on each step, so a
    reference kept by a caller is a snapshot.
    """

    def __init__(
        self,
        dt_s: float,
        gamma: float = 10.0,
        offsets_rad: Sequence[float] = DEFAULT_PHASE_OFFSETS_RAD,
        knee_phase_shift_rad: float = 0.0,
    ) -> None:
        if not dt_s > 0.0:
            raise ValueError(f"dt_s must be positive, got {dt_s}")
        if not 0.0 <= gamma * dt_s <= 1.0 + 1e-9:
            raise ValueError(
                f"need 0 <= gamma*dt_s <= 1 (gamma = 1/dt_s is an instantaneous change; more "
                f"overshoots, Eq 3.2), got gamma={gamma}, dt_s={dt_s}"
            )
        if len(offsets_rad) != len(LEG_ORDER):
            raise ValueError(f"need {len(LEG_ORDER)} phase offsets {LEG_ORDER}, got {offsets_rad!r}")
        self.dt_s = float(dt_s)
        self.gamma = float(gamma)
        self.offsets_rad = tuple(float(o) for o in offsets_rad)
        self.knee_phase_shift_rad = float(knee_phase_shift_rad)
        self._gain = min(self.gamma * self.dt_s, 1.0)
        self.phase_rad = 0.0
        self.params = (PARAM_LOW + PARAM_HIGH) / 2.0  # placeholder until reset()

    def reset(self, params: Any, phase_rad: float = 0.0) -> None:
        """Set the parameters (any as_param_array input) and master phase (rad); returns None."""
        p = as_param_array(params)
        _check_duty(p[_D_INDEX])
        self.params = p
        self.phase_rad = advance_phase(float(phase_rad), 0.0, 0.0)

    def step(self, target_params: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Advance one dt and return (hip, knee) target angles in rad, each (4,) in LEG_ORDER."""
        p = self.params
        # Eq 3.4 with the pre-update frequency (DESIGN section 4.7), then Eq 3.2 toward the target.
        self.phase_rad = advance_phase(self.phase_rad, float(p[0]), self.dt_s)
        target = np.asarray(target_params, dtype=np.float64)
        if target.shape != (_N_PARAMS,):
            raise ValueError(f"target_params must have shape ({_N_PARAMS},), got {target.shape}")
        self.params = p + self._gain * (target - p)
        return self.current_pattern()

    def current_pattern(self) -> tuple[np.ndarray, np.ndarray]:
        """Return (hip, knee) in rad, each (4,) in LEG_ORDER, for the current state; no stepping."""
        # Same maths as pattern(), in scalar floats: for 4 legs this beats numpy's per-call cost.
        _, A_h, A_st, A_sw, d, o_h, o_k = self.params.tolist()
        _check_duty(d)
        split, two_d = TWO_PI * d, 2.0 * d
        sw_shift, sw_den = TWO_PI * (1.0 - 2.0 * d), 2.0 * (1.0 - d)
        shift, phase, cos = self.knee_phase_shift_rad, self.phase_rad, math.cos
        hip, knee = [], []
        for off in self.offsets_rad:
            ph = (phase + off) % TWO_PI
            phi_h = ph / two_d if ph < split else (ph + sw_shift) / sw_den  # Eq 3.5
            hip.append(A_h * cos(phi_h) + o_h)  # Eq 3.6
            phi_k = (phi_h + shift) % TWO_PI
            amp = A_st if phi_k < _PI else A_sw  # Eq 3.7
            x = 2.0 * ((phi_k / TWO_PI) % 0.5)  # Eq 3.8
            if x < 0.5:  # Eq 3.9
                g = -16.0 * x**3 + 12.0 * x**2
            else:
                y = x - 0.5
                g = 16.0 * y**3 - 12.0 * y**2 + 1.0
            knee.append(amp * g + o_k)  # Eq 3.10
        return np.array(hip), np.array(knee)
