"""gaitlab/gaits.py: the settled part of a trace and the CPG parameters that sit on a Table 3.5 bound."""

import numpy as np
import pandas as pd
import pytest

from gaitlab import cpg
from gaitlab.gaits import parameters_on_bounds, settled, terrain_shift


def trace(seconds: float, **values: np.ndarray) -> pd.DataFrame:
    t = np.arange(1, int(seconds * 500) + 1) / 500.0
    frame = pd.DataFrame({"t_s": t, "x_m": 0.5 * t})
    for name in cpg.PARAM_NAMES:
        frame[name] = values.get(name, np.full(len(t), 0.5 * (cpg.PARAM_LOW + cpg.PARAM_HIGH)[cpg.PARAM_NAMES.index(name)]))
    return frame


def test_the_start_transient_is_dropped_or_half_a_short_trial():
    assert settled(trace(5.0))["t_s"].min() == 2.0
    short = settled(trace(1.0))
    assert len(short) == 250 and short["t_s"].min() == 0.502


def test_a_parameter_on_a_bound_for_half_the_steps_is_named():
    n = 1500  # 3 s at 500 Hz
    a_st = np.where(np.arange(n) % 2 == 0, 0.0, 0.3)  # half the steps at A_st's low bound 0
    d = np.full(n, 0.95 - 0.02 * 0.45 + 1e-9)  # d in [0.5, 0.95]: just inside 2 % of its range from the top
    o_k = np.full(n, 0.3 + 0.02 * 0.4 + 1e-3)  # o_k in [0.3, 0.7]: just outside 2 % from the bottom
    steps = trace(3.0, A_st=a_st, d=d, o_k=o_k)
    assert parameters_on_bounds(steps, cpg.PARAM_LOW, cpg.PARAM_HIGH) == ["A_st=low", "d=high"]
    a_st[0] = 0.3  # one step fewer at the bound: under half
    assert parameters_on_bounds(trace(3.0, A_st=a_st), cpg.PARAM_LOW, cpg.PARAM_HIGH) == []


def slope_trace(a_sw_flat: float, a_sw_ramp: float, flat_speed: float, ramp_speed: float) -> pd.DataFrame:
    """6 s at 500 Hz: 3 s on a platform, then 3 s on a ramp, each at its own A_sw and speed."""
    frame = trace(6.0)
    on_ramp = frame["t_s"] > 3.0
    frame["terrain"] = np.where(on_ramp, "ramp", "flat")
    speed = np.where(on_ramp, ramp_speed, flat_speed)
    frame["x_m"] = np.cumsum(speed) / 500.0
    frame["A_sw"] = np.where(on_ramp, a_sw_ramp, a_sw_flat)
    return frame


def test_the_terrain_shift_is_the_ramp_minus_platform_mean_over_the_parameter_range():
    lo, hi = cpg.PARAM_LOW, cpg.PARAM_HIGH
    i = cpg.PARAM_NAMES.index("A_sw")
    a_flat = lo[i] + 0.2 * (hi[i] - lo[i])
    a_ramp = lo[i] + 0.5 * (hi[i] - lo[i])
    row = terrain_shift(settled(slope_trace(a_flat, a_ramp, 1.0, 0.6)), lo, hi)
    assert row is not None
    assert row["flat_s"] == pytest.approx(1.0, abs=0.01) and row["ramp_s"] == pytest.approx(3.0, abs=0.01)
    assert row["A_sw_flat"] == pytest.approx(a_flat) and row["A_sw_ramp"] == pytest.approx(a_ramp)
    assert row["A_sw_shift"] == pytest.approx(0.3)
    assert row["largest_shift"] == "A_sw" and row["largest_shift_share"] == pytest.approx(0.3)
    assert row["f_shift"] == pytest.approx(0.0)
    assert row["speed_flat_mps"] == pytest.approx(1.0) and row["speed_ramp_mps"] == pytest.approx(0.6)


def test_a_trace_with_too_little_of_one_terrain_gives_no_terrain_row():
    steps = slope_trace(0.3, 0.3, 1.0, 1.0)
    steps = steps[steps["t_s"] <= 3.4]  # 0.4 s on the ramp: under MIN_TERRAIN_S
    assert terrain_shift(settled(steps), cpg.PARAM_LOW, cpg.PARAM_HIGH) is None
    plain = trace(6.0).assign(terrain="flat")
    assert terrain_shift(settled(plain), cpg.PARAM_LOW, cpg.PARAM_HIGH) is None
