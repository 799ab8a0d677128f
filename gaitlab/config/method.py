"""``method`` and ``cpg``: the action model of Table 4.1 and the CPG of Eqs 3.2, 3.4-3.10."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional


from gaitlab.config.checks import check_range, require
from gaitlab.config.choices import ACTION_MAPPINGS, RESIDUAL_MAPPINGS
from gaitlab.cpg import CODE_PHASE_OFFSETS_RAD
from gaitlab.methods import METHOD_NAMES


@dataclass
class MethodConfig:
    """Action model of Table 4.1 and how its actions map onto Table 3.5's ranges."""

    name: str = "cpg"
    residual_rad: float = 0.1
    # clip = the thesis code's (action = parameter, Box with Table 3.5 bounds);
    # affine = [-1, 1] rescaled onto the ranges (gaitlab's first version).
    action_mapping: str = "clip"
    # cpg_mod residuals: code = a in [0, 1] -> r(2a - 1); centred = a in [-1, 1] -> r a.
    residual_mapping: str = "code"
    hip_range_rad: list[float] = field(default_factory=lambda: [-1.0, 1.0])
    knee_range_rad: list[float] = field(default_factory=lambda: [-1.7, 0.3])

    def __post_init__(self) -> None:
        require(
            self.name in METHOD_NAMES,
            "method.name",
            f"unknown method {self.name!r}; choose one of {METHOD_NAMES} (conf/method/, e.g. method=cpg_mod)",
        )
        require(self.residual_rad >= 0, "method.residual_rad", "must be >= 0 (thesis: 0.1)")
        require(
            self.action_mapping in ACTION_MAPPINGS,
            "method.action_mapping",
            f"unknown mapping {self.action_mapping!r}; choose one of {ACTION_MAPPINGS} (clip = the thesis code's, affine = [-1, 1] rescaled)",
        )
        require(
            self.residual_mapping in RESIDUAL_MAPPINGS,
            "method.residual_mapping",
            f"unknown mapping {self.residual_mapping!r}; choose one of {RESIDUAL_MAPPINGS}",
        )
        check_range("method.hip_range_rad", self.hip_range_rad)
        check_range("method.knee_range_rad", self.knee_range_rad)


# The thesis code's start gait: f, A_h, A_st, A_sw, d uniform; o_h = 0, o_k = 0.7.
CODE_INIT_RANGES = ((1.5, 5.0), (0.1, 0.5), (0.01, 0.2), (0.3, 0.7), (0.3, 0.7), (0.0, 0.0), (0.7, 0.7))


@dataclass
class CPGParamsConfig:
    """A full set of the seven CPG parameters (Eqs 3.4-3.10), thesis convention.

    The defaults are the open-loop gait of ``task=rollout``: chosen from a grid of 72 gaits
    over f, A_h, A_sw, d with the thesis code's phase order as one that walks 10 m in 9.0 s on
    the plain floor, upright and straight (0.12 m drift). With gaitlab's first (leading) phase
    order f = 3.5, d = 0.6 walked 10 m in 9.9 s; under the code's order that gait falls at 1.7 s.
    """

    f: float = 4.0
    A_h: float = 0.2
    A_st: float = 0.05
    A_sw: float = 0.3
    d: float = 0.75
    o_h: float = 0.0
    o_k: float = 0.7


@dataclass
class CPGConfig:
    """CPG settings: Eq 3.2 gain, frequency range, phase offsets, pattern-to-motor signs."""

    gamma: float = 10.0
    freq_range: list[float] = field(default_factory=lambda: [1.5, 4.0])
    # The duty factor's action range: Table 3.5's [0.5, 0.95]; the thesis code's slope PPO+CPG
    # env (environments/cpg_slope.py) used [0.05, 0.95], and its slope gaits walked at d ~ 0.3.
    duty_range: list[float] = field(default_factory=lambda: [0.5, 0.95])
    # FL, BR, FR, BL. Default: the thesis code's order (each leg lags the previous by 90 deg,
    # where Eqs 3.4-3.10 leave the order open); [0, pi/2, pi, 3pi/2] is gaitlab's first (leading) order.
    phase_offsets_rad: list[float] = field(default_factory=lambda: list(CODE_PHASE_OFFSETS_RAD))
    # Start gait at reset: [low, high] per parameter (f, A_h, A_st, A_sw, d, o_h, o_k), drawn
    # uniformly; the default is the thesis code's. null draws uniformly over Table 3.5.
    # typed Any inside: OmegaConf's nested float lists reject ints such as [0, 0]
    init_ranges: Optional[list[Any]] = field(default_factory=lambda: [list(r) for r in CODE_INIT_RANGES])
    knee_phase_shift_rad: float = 0.0
    hip_direction: float = -1.0
    knee_direction: float = -1.0
    rollout_params: CPGParamsConfig = field(default_factory=CPGParamsConfig)

    def __post_init__(self) -> None:
        require(self.gamma > 0, "cpg.gamma", f"must be positive (thesis: 10.0), got {self.gamma}")
        check_range("cpg.freq_range", self.freq_range, low=0.0)
        check_range("cpg.duty_range", self.duty_range, low=0.0)
        require(0.0 < self.duty_range[0] and self.duty_range[1] < 1.0, "cpg.duty_range",
                 f"duty factors must lie in (0, 1) (Table 3.5: [0.5, 0.95]), got {self.duty_range}")
        require(len(self.phase_offsets_rad) == 4, "cpg.phase_offsets_rad", "expected 4 offsets (FL, BR, FR, BL)")
        if self.init_ranges is not None:
            require(len(self.init_ranges) == 7, "cpg.init_ranges", "expected 7 [low, high] pairs (f, A_h, A_st, A_sw, d, o_h, o_k)")
            for name, pair in zip(("f", "A_h", "A_st", "A_sw", "d", "o_h", "o_k"), self.init_ranges):
                numeric = isinstance(pair, (list, tuple)) and len(pair) == 2 and all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) for v in pair)
                require(numeric and pair[0] <= pair[1], "cpg.init_ranges",
                         f"{name}: need [low, high] numbers with low <= high, got {pair}")
            self.init_ranges = [[float(lo), float(hi)] for lo, hi in self.init_ranges]
            require(self.init_ranges[0][0] >= 0, "cpg.init_ranges", "f: frequencies must be >= 0 Hz")
            require(0 < self.init_ranges[4][0] and self.init_ranges[4][1] < 1, "cpg.init_ranges", "d: duty factors must lie in (0, 1)")
        require(self.hip_direction in (-1.0, 1.0), "cpg.hip_direction", "must be -1 or 1")
        require(self.knee_direction in (-1.0, 1.0), "cpg.knee_direction", "must be -1 or 1")
