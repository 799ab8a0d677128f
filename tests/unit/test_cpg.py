"""Unit tests for gaitlab.cpg: the thesis's CPG (section 3.2.3, Eqs 3.2, 3.4-3.10)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from gaitlab import cpg
from gaitlab.cpg import (
    CPG,
    DEFAULT_PHASE_OFFSETS_RAD,
    LEG_ORDER,
    PARAM_HIGH,
    PARAM_LOW,
    PARAM_NAMES,
    advance_phase,
    as_param_array,
    filter_params,
    knee_profile,
    leg_phases,
    param_bounds,
    pattern,
    random_params,
    warp_phase,
)

PI = math.pi
TWO_PI = 2.0 * math.pi
DT = 0.002  # 500 Hz control, as in the thesis


@dataclass
class Params:
    f: float
    A_h: float
    A_st: float
    A_sw: float
    d: float
    o_h: float
    o_k: float


# Figure 3.7's parameters, with fixed offsets o_h = 0.1, o_k = 0.5.
FIG_3_7 = {"f": 4.0, "A_h": 0.3, "A_st": 0.1, "A_sw": 0.5, "d": 0.75, "o_h": 0.1, "o_k": 0.5}


def _arr(**kw: float) -> np.ndarray:
    return as_param_array({**FIG_3_7, **kw})


# ---------------------------------------------------------------- constants, bounds


def test_constants_follow_thesis_order_and_offsets():
    assert PARAM_NAMES == ("f", "A_h", "A_st", "A_sw", "d", "o_h", "o_k")
    assert LEG_ORDER == ("FL", "BR", "FR", "BL")
    np.testing.assert_allclose(DEFAULT_PHASE_OFFSETS_RAD, [0.0, PI / 2, PI, 3 * PI / 2])


def test_param_bounds_match_table_3_5_and_freq_range_is_configurable():
    np.testing.assert_array_equal(PARAM_LOW, [1.5, 0.0, 0.0, 0.0, 0.5, 0.0, 0.3])
    np.testing.assert_array_equal(PARAM_HIGH, [4.0, 1.0, 0.5, 1.0, 0.95, 0.4, 0.7])
    low, high = param_bounds((1.0, 6.0))
    assert (low[0], high[0]) == (1.0, 6.0)
    np.testing.assert_array_equal(low[1:], PARAM_LOW[1:])
    np.testing.assert_array_equal(high[1:], PARAM_HIGH[1:])
    with pytest.raises(ValueError):
        param_bounds((4.0, 1.5))


def test_duty_range_replaces_only_table_3_5s_duty_bounds():
    low, high = param_bounds((1.5, 4.0), (0.05, 0.95))
    np.testing.assert_array_equal(low, [1.5, 0.0, 0.0, 0.0, 0.05, 0.0, 0.3])
    np.testing.assert_array_equal(high, PARAM_HIGH)
    draws = np.array([random_params(np.random.default_rng(s), duty_range=(0.05, 0.3)) for s in range(200)])
    assert draws[:, 4].min() >= 0.05 and draws[:, 4].max() <= 0.3
    for bad in ((0.0, 0.9), (0.6, 0.5), (0.5, 1.0)):
        with pytest.raises(ValueError, match="duty_range"):
            param_bounds((1.5, 4.0), bad)


def test_module_bounds_are_read_only():
    with pytest.raises(ValueError):
        PARAM_LOW[0] = 0.0


# ---------------------------------------------------------------- as_param_array


def test_as_param_array_accepts_dataclass_dict_list_and_array():
    expected = np.array([4.0, 0.3, 0.1, 0.5, 0.75, 0.1, 0.5])
    for given in (Params(**FIG_3_7), dict(FIG_3_7), list(expected), tuple(expected), expected):
        out = as_param_array(given)
        assert out.shape == (7,) and out.dtype == np.float64
        np.testing.assert_array_equal(out, expected)
    assert as_param_array(expected) is not expected  # a copy, never an alias


def test_as_param_array_rejects_dict_missing_d_naming_it():
    bad = {k: v for k, v in FIG_3_7.items() if k != "d"}
    with pytest.raises(ValueError, match="'d'"):
        as_param_array(bad)


def test_as_param_array_rejects_wrong_length_strings_and_non_finite():
    with pytest.raises(ValueError, match="7"):
        as_param_array([1.0, 2.0, 3.0])
    with pytest.raises(TypeError):
        as_param_array("f=4")
    with pytest.raises(ValueError, match="finite"):
        as_param_array([4.0, 0.3, 0.1, 0.5, float("nan"), 0.1, 0.5])

    @dataclass
    class NoKneeOffset:
        f: float = 4.0
        A_h: float = 0.3
        A_st: float = 0.1
        A_sw: float = 0.5
        d: float = 0.75
        o_h: float = 0.1

    with pytest.raises(ValueError, match="o_k"):
        as_param_array(NoKneeOffset())


# ---------------------------------------------------------------- phase (Eq 3.4)


def test_advance_phase_adds_two_pi_f_dt_and_wraps():
    assert advance_phase(1.0, 4.0, DT) == pytest.approx(1.0 + TWO_PI * 4.0 * DT, abs=1e-15)
    # 6.0 + 2*pi*4*0.05 = 7.2566 -> minus 2*pi = 0.97345
    assert advance_phase(6.0, 4.0, 0.05) == pytest.approx(6.0 + 0.4 * PI - TWO_PI, abs=1e-12)
    out = advance_phase(TWO_PI - 1e-17, 0.0, DT)
    assert 0.0 <= out < TWO_PI


def test_phase_offsets_put_legs_quarter_cycles_ahead_in_order_fl_br_fr_bl():
    np.testing.assert_allclose(leg_phases(0.3), [0.3, 0.3 + PI / 2, 0.3 + PI, 0.3 + 3 * PI / 2], atol=1e-12)
    # 5.0 + pi/2 = 6.5708 wraps to 0.2876; 5 + pi, 5 + 3pi/2 wrap too.
    np.testing.assert_allclose(
        leg_phases(5.0), [5.0, 5.0 + PI / 2 - TWO_PI, 5.0 + PI - TWO_PI, 5.0 + 1.5 * PI - TWO_PI], atol=1e-12
    )
    assert np.all((leg_phases(6.2) >= 0.0) & (leg_phases(6.2) < TWO_PI))


def test_front_left_and_front_right_hips_are_mirrored_half_a_cycle_apart():
    # With d = 0.5 the warp is the identity, so FR's hip is A_h cos(phi + pi) + o_h: the
    # mirror of FL's about o_h.
    params = _arr(d=0.5)
    for phase in np.linspace(0.0, TWO_PI, 37, endpoint=False):
        hip, _ = pattern(leg_phases(phase), params)
        fl, fr = hip[LEG_ORDER.index("FL")], hip[LEG_ORDER.index("FR")]
        assert fl + fr == pytest.approx(2 * 0.1, abs=1e-12)
        assert fl == pytest.approx(0.3 * math.cos(phase) + 0.1, abs=1e-12)


def test_each_leg_repeats_front_left_trajectory_a_quarter_cycle_earlier():
    # f = 1.25 Hz at 500 Hz: 400 steps a cycle, so a quarter cycle is exactly 100 steps.
    params = _arr(f=1.25, d=0.75)
    gen = CPG(DT, gamma=10.0)
    gen.reset(params)
    hips, knees = [], []
    for _ in range(800):
        h, k = gen.step(params)
        hips.append(h)
        knees.append(k)
    hips, knees = np.array(hips), np.array(knees)
    for leg in range(1, 4):  # BR, FR, BL are 1, 2, 3 quarter cycles ahead of FL
        lag = 100 * leg
        np.testing.assert_allclose(hips[:400, leg], hips[lag : lag + 400, 0], atol=1e-9)
        np.testing.assert_allclose(knees[:400, leg], knees[lag : lag + 400, 0], atol=1e-9)


# ---------------------------------------------------------------- warp (Eq 3.5)


@pytest.mark.parametrize("d", [0.5, 0.6, 0.75, 0.95])
def test_stance_lasts_duty_fraction_of_cycle(d):
    n = 200_000
    phases = np.arange(n) * (TWO_PI / n)  # dense over [0, 2*pi)
    stance_fraction = np.mean(warp_phase(phases, d) < PI)
    assert stance_fraction == pytest.approx(d, abs=2.0 / n)


@pytest.mark.parametrize("d", [0.5, 0.6, 0.75, 0.95])
def test_warp_is_continuous_at_two_pi_d_and_monotone_with_fixed_ends(d):
    eps = 1e-9
    split = TWO_PI * d
    left, right = warp_phase([split - eps, split], d)
    assert left == pytest.approx(PI, abs=1e-7)
    assert right == pytest.approx(PI, abs=1e-12)
    grid = np.linspace(0.0, TWO_PI, 20_001)
    assert np.all(np.diff(warp_phase(grid, d)) > 0.0)
    assert warp_phase([0.0], d)[0] == 0.0
    assert warp_phase([TWO_PI], d)[0] == pytest.approx(TWO_PI, abs=1e-12)
    near_end = warp_phase([TWO_PI - 1e-6], d)[0]
    assert TWO_PI - near_end == pytest.approx(1e-6 / (2 * (1 - d)), rel=1e-6)


def test_warp_hand_computed_values():
    # d = 0.75: pi -> pi/1.5; 1.75 pi -> (1.75 pi - pi) / 0.5 = 1.5 pi.  d = 0.5 is the identity.
    np.testing.assert_allclose(warp_phase([PI, 1.75 * PI], 0.75), [2 * PI / 3, 1.5 * PI], atol=1e-12)
    grid = np.linspace(0.0, TWO_PI, 11)
    np.testing.assert_allclose(warp_phase(grid, 0.5), grid, atol=1e-12)


def test_warp_rejects_duty_factor_outside_open_unit_interval():
    for d in (0.0, 1.0, 1.2):
        with pytest.raises(ValueError, match="duty"):
            warp_phase([0.5], d)


# ---------------------------------------------------------------- knee profile (Eq 3.9)


def test_knee_profile_is_zero_one_zero_with_flat_ends_and_peak():
    np.testing.assert_allclose(knee_profile([0.0, 0.5, 1.0]), [0.0, 1.0, 0.0], atol=1e-15)
    # Gamma(1/4) = -16/64 + 12/16 = 0.5; Gamma(3/4) = 16/64 - 12/16 + 1 = 0.5
    np.testing.assert_allclose(knee_profile([0.25, 0.75]), [0.5, 0.5], atol=1e-15)
    h = 1e-6
    g = lambda x: float(knee_profile(x))  # noqa: E731
    assert abs((g(h) - g(0.0)) / h) < 1e-4
    assert abs((g(0.5 + h) - g(0.5 - h)) / (2 * h)) < 1e-4
    assert abs((g(1.0) - g(1.0 - h)) / h) < 1e-4
    # away from those points the slope is clearly non-zero (so the checks above can fail)
    assert abs((g(0.25 + h) - g(0.25 - h)) / (2 * h)) > 1.0


def test_knee_profile_stays_in_unit_interval_and_is_symmetric():
    x = np.linspace(0.0, 1.0, 10_001)
    gamma = knee_profile(x)
    assert gamma.min() >= 0.0 and gamma.max() <= 1.0 + 1e-15
    np.testing.assert_allclose(gamma, gamma[::-1], atol=1e-12)


# ---------------------------------------------------------------- pattern (Eqs 3.6-3.10)


def test_hip_is_amplitude_plus_offset_at_phase_zero_and_minus_at_start_of_swing():
    # d = 0.75: stance ends at raw 1.5 pi (warped pi); mid stance raw 0.75 pi (warped pi/2).
    hip, _ = pattern([0.0, 1.5 * PI, 0.75 * PI, 1.75 * PI], FIG_3_7)
    np.testing.assert_allclose(hip, [0.3 + 0.1, -0.3 + 0.1, 0.1, 0.1], atol=1e-12)


def test_knee_uses_stance_amplitude_in_stance_and_swing_amplitude_in_swing():
    # d = 0.6: mid stance raw pi*d = 0.6 pi -> warped 0.6 pi / 1.2 = pi/2 -> phi' = 0.5, Gamma = 1.
    # Mid swing raw pi*(1 + d) = 1.6 pi -> (1.6 pi - 0.4 pi) / 0.8 = 1.5 pi -> phi' = 0.5.
    # Start of stance (0) and of swing (raw 1.2 pi -> warped pi): Gamma = 0, knee = o_k.
    params = Params(f=2.0, A_h=0.2, A_st=0.1, A_sw=0.5, d=0.6, o_h=0.0, o_k=0.5)
    _, knee = pattern([0.6 * PI, 1.6 * PI, 0.0, 1.2 * PI], params)
    np.testing.assert_allclose(knee, [0.5 + 0.1, 0.5 + 0.5, 0.5, 0.5], atol=1e-12)


def test_knee_phase_shift_of_pi_swaps_stance_and_swing_amplitudes():
    params = Params(f=2.0, A_h=0.2, A_st=0.1, A_sw=0.5, d=0.6, o_h=0.0, o_k=0.5)
    _, knee = pattern([0.6 * PI, 1.6 * PI], params, knee_phase_shift_rad=PI)
    np.testing.assert_allclose(knee, [0.5 + 0.5, 0.5 + 0.1], atol=1e-12)


def test_figure_3_7_amplitudes_over_one_cycle():
    phases = np.linspace(0.0, TWO_PI, 40_001)
    hip, knee = pattern(phases, FIG_3_7)
    assert hip.max() == pytest.approx(0.1 + 0.3, abs=1e-9)
    assert hip.min() == pytest.approx(0.1 - 0.3, abs=1e-9)
    assert hip.max() - hip.min() == pytest.approx(0.6, abs=1e-9)
    stance = phases < TWO_PI * 0.75
    assert knee[stance].max() == pytest.approx(0.5 + 0.1, abs=1e-9)
    assert knee[~stance].max() == pytest.approx(0.5 + 0.5, abs=1e-9)
    assert knee.min() == pytest.approx(0.5, abs=1e-12)


def test_figure_3_7_cycle_lasts_quarter_second_of_steps():
    params = _arr()  # f = 4 Hz -> 0.25 s = 125 steps at dt = 0.002
    gen = CPG(DT)
    gen.reset(params, phase_rad=0.4)
    start_hip, start_knee = gen.current_pattern()
    phases = []
    for _ in range(125):
        hip, knee = gen.step(params)
        phases.append(gen.phase_rad)
    wrapped = lambda a: abs((a - 0.4 + PI) % TWO_PI - PI)  # noqa: E731
    assert wrapped(phases[-1]) < 1e-9
    assert min(wrapped(p) for p in phases[:-1]) > 0.9 * TWO_PI / 125  # not back any earlier
    np.testing.assert_allclose(hip, start_hip, atol=1e-9)
    np.testing.assert_allclose(knee, start_knee, atol=1e-9)


def test_pattern_returns_four_angles_and_accepts_list_or_array():
    phases = [0.1, 1.7, 3.3, 4.9]
    hip_l, knee_l = pattern(phases, FIG_3_7)
    hip_a, knee_a = pattern(np.array(phases), Params(**FIG_3_7))
    assert hip_l.shape == (4,) and knee_l.shape == (4,)
    np.testing.assert_array_equal(hip_l, hip_a)
    np.testing.assert_array_equal(knee_l, knee_a)


def test_pattern_wraps_phases_outside_one_cycle():
    phases = np.array([0.1, 1.7, 3.3, 4.9])
    for got, want in zip(pattern(phases + TWO_PI, FIG_3_7), pattern(phases, FIG_3_7)):
        np.testing.assert_allclose(got, want, atol=1e-12)


# ---------------------------------------------------------------- filter (Eq 3.2)


def test_filter_converges_with_time_constant_one_over_gamma():
    value = np.zeros(7)
    target = np.ones(7)
    for _ in range(50):  # 0.1 s = 1/gamma
        value = filter_params(value, target, 10.0, DT)
    np.testing.assert_allclose(value, 1.0 - (1.0 - 10.0 * DT) ** 50, rtol=1e-12)  # 0.63583
    np.testing.assert_allclose(value, 1.0 - math.exp(-1.0), rtol=0.01)


def test_filter_with_gamma_500_at_500hz_is_instantaneous():
    current = np.array([2.0, 0.3, 0.1, 0.5, 0.75, 0.1, 0.5])
    target = np.array([3.5, 0.7, 0.4, 0.9, 0.55, 0.3, 0.4])
    np.testing.assert_array_equal(filter_params(np.zeros(7), np.ones(7), 500.0, DT), np.ones(7))
    np.testing.assert_allclose(filter_params(current, target, 500.0, DT), target, rtol=0, atol=1e-15)


# ---------------------------------------------------------------- random params


def test_random_params_within_bounds_cover_them_and_are_reproducible():
    rng = np.random.default_rng(123)
    draws = np.array([random_params(rng) for _ in range(1000)])
    assert draws.shape == (1000, 7)
    assert np.all(draws >= PARAM_LOW) and np.all(draws <= PARAM_HIGH)
    span = PARAM_HIGH - PARAM_LOW
    assert np.all(draws.min(axis=0) - PARAM_LOW < 0.02 * span)
    assert np.all(PARAM_HIGH - draws.max(axis=0) < 0.02 * span)
    a = random_params(np.random.default_rng(7))
    b = random_params(np.random.default_rng(7))
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, random_params(np.random.default_rng(8)))


def test_random_params_respect_custom_frequency_range():
    rng = np.random.default_rng(0)
    f = np.array([random_params(rng, freq_range=(5.0, 6.0))[0] for _ in range(200)])
    assert f.min() >= 5.0 and f.max() <= 6.0


# ---------------------------------------------------------------- CPG class


def test_cpg_step_advances_phase_with_pre_update_frequency():
    for gamma in (10.0, 500.0):
        gen = CPG(DT, gamma=gamma)
        gen.reset(_arr(f=2.0), phase_rad=0.0)
        gen.step(_arr(f=4.0))
        assert gen.phase_rad == pytest.approx(TWO_PI * 2.0 * DT, abs=1e-15)  # 0.008 pi
        f_after = 2.0 + min(gamma * DT, 1.0) * (4.0 - 2.0)  # 2.04 or 4.0
        assert gen.params[0] == pytest.approx(f_after, abs=1e-12)
        gen.step(_arr(f=4.0))  # the second step uses the filtered frequency
        assert gen.phase_rad == pytest.approx(TWO_PI * (2.0 + f_after) * DT, abs=1e-14)


def test_cpg_step_matches_pure_pattern_function():
    rng = np.random.default_rng(5)
    gen = CPG(DT, gamma=10.0, knee_phase_shift_rad=0.3)
    gen.reset(random_params(rng), phase_rad=1.0)
    for _ in range(300):
        hip, knee = gen.step(random_params(rng))
        want_hip, want_knee = pattern(leg_phases(gen.phase_rad), gen.params, knee_phase_shift_rad=0.3)
        np.testing.assert_allclose(hip, want_hip, atol=1e-12)
        np.testing.assert_allclose(knee, want_knee, atol=1e-12)
        assert hip.shape == (4,) and knee.shape == (4,)


@pytest.mark.parametrize("d", [0.5, 0.6, 0.75, 0.95])
def test_cpg_fast_path_matches_pattern_over_dense_phases_and_stance_boundary(d):
    gen = CPG(DT, knee_phase_shift_rad=0.0)
    gen.reset(_arr(d=d))
    split = TWO_PI * d
    sweep = np.concatenate([np.linspace(0.0, TWO_PI, 2001, endpoint=False), [split - 1e-4, split, split + 1e-4]])
    for phase in sweep:
        gen.phase_rad = float(phase)
        hip, knee = gen.current_pattern()
        want_hip, want_knee = pattern(leg_phases(phase), gen.params)
        np.testing.assert_allclose(hip, want_hip, atol=1e-12)
        np.testing.assert_allclose(knee, want_knee, atol=1e-12)


def test_cpg_current_pattern_does_not_step_and_params_are_snapshots():
    gen = CPG(DT)
    gen.reset(FIG_3_7, phase_rad=2.0)
    before = gen.params
    first = gen.current_pattern()
    second = gen.current_pattern()
    assert gen.phase_rad == 2.0
    np.testing.assert_array_equal(first[0], second[0])
    gen.step(_arr(f=1.5))
    np.testing.assert_array_equal(before, _arr())  # the old reference was not mutated
    assert gen.params[0] < 4.0


def test_cpg_rejects_overshooting_gain_and_bad_target_shape():
    with pytest.raises(ValueError, match="gamma"):
        CPG(DT, gamma=1000.0)
    gen = CPG(DT)
    gen.reset(FIG_3_7)
    with pytest.raises(ValueError, match="shape"):
        gen.step(np.zeros(6))
    with pytest.raises(ValueError, match="duty"):
        gen.reset(_arr(d=1.0))


def test_module_does_not_import_simulator_or_learning_stacks():
    import ast
    import inspect

    tree = ast.parse(inspect.getsource(cpg))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            names.add((node.module or "").split(".")[0])
    assert names <= {"__future__", "math", "collections", "typing", "numpy"}
