"""analysis/gaits.py: the settled part of a trace and the CPG parameters that sit on a Table 3.5 bound."""

import numpy as np
import pandas as pd

from analysis.gaits import parameters_on_bounds, settled
from gaitlab import cpg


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
