"""Action models of Table 4.1: dims, Table 3.5 rescaling, Eq 3.2 smoothing, residuals."""

import numpy as np
import pytest

from gaitlab import cpg
from gaitlab.config import CPGConfig, MethodConfig
from gaitlab.envs.actions import make_action_model, normalize, rescale

AFFINE = MethodConfig(name="cpg", action_mapping="affine")

DT = 1.0 / 500


def test_rescale_maps_unit_box_onto_ranges_and_normalize_inverts_it():
    low, high = np.array([1.5, 0.0]), np.array([4.0, 0.5])
    assert np.allclose(rescale(np.array([-1.0, 1.0]), low, high), [1.5, 0.5])
    assert np.allclose(rescale(np.array([0.0, 0.0]), low, high), [2.75, 0.25])
    assert np.allclose(rescale(np.array([-3.0, 7.0]), low, high), [1.5, 0.5])  # clipped
    value = np.array([3.0, 0.1])
    assert np.allclose(rescale(normalize(value, low, high), low, high), value)


@pytest.mark.parametrize("name, dim", [("direct", 8), ("cpg", 7), ("cpg_mod", 15)])
def test_action_dims_follow_table_4_1(name, dim):
    assert make_action_model(MethodConfig(name=name), CPGConfig(), DT).action_dim == dim


def test_direct_actions_span_table_3_4_motor_ranges():
    model = make_action_model(MethodConfig(name="direct", action_mapping="affine"), CPGConfig(), DT)
    assert np.allclose(model.targets(-np.ones(8)), [-1.0] * 4 + [-1.7] * 4)
    assert np.allclose(model.targets(np.ones(8)), [1.0] * 4 + [0.3] * 4)


def test_direct_clip_mapping_takes_the_action_as_the_target_angle():
    model = make_action_model(MethodConfig(name="direct", action_mapping="clip"), CPGConfig(), DT)
    assert np.allclose(model.low, [-1.0] * 4 + [-1.7] * 4) and np.allclose(model.high, [1.0] * 4 + [0.3] * 4)
    assert np.allclose(model.targets(np.zeros(8)), 0.0)  # an untrained policy: straight legs
    assert np.allclose(model.targets(np.array([0.4] * 4 + [-0.9] * 4)), [0.4] * 4 + [-0.9] * 4)
    assert np.allclose(model.targets(np.full(8, 5.0)), [1.0] * 4 + [0.3] * 4)


def test_clip_mapping_box_is_table_3_5_with_frequency_as_a_fraction():
    model = make_action_model(MethodConfig(name="cpg"), CPGConfig(), DT)
    assert np.allclose(model.low, [0, 0, 0, 0, 0.5, 0, 0.3])
    assert np.allclose(model.high, [1, 1, 0.5, 1, 0.95, 0.4, 0.7])


def test_clip_mapping_zero_action_commands_the_low_corner():
    model = make_action_model(MethodConfig(name="cpg"), CPGConfig(freq_range=[1.5, 4.0]), DT)
    # f = 1.5 Hz, zero amplitudes, d = 0.5, o_h = 0, o_k = 0.3: no stepping at all
    assert np.allclose(model.target_params(np.zeros(7)), [1.5, 0, 0, 0, 0.5, 0, 0.3])


def test_duty_range_widens_the_d_action_as_the_code_slope_cpg_env_did():
    # environments/cpg_slope.py's Box: d in [0.05, 0.95]; an untrained policy commands d = 0.05
    model = make_action_model(MethodConfig(name="cpg"), CPGConfig(duty_range=[0.05, 0.95]), DT)
    assert np.allclose(model.low, [0, 0, 0, 0, 0.05, 0, 0.3])
    assert np.allclose(model.target_params(np.zeros(7)), [1.5, 0, 0, 0, 0.05, 0, 0.3])
    assert model.target_params(np.full(7, 0.3))[4] == pytest.approx(0.3)
    with pytest.raises(Exception, match=r"cpg\.duty_range"):
        CPGConfig(duty_range=[0.0, 0.95])


def test_clip_mapping_bounds_map_to_the_ranges_and_outside_values_clip():
    model = make_action_model(MethodConfig(name="cpg"), CPGConfig(freq_range=[1.5, 4.0]), DT)
    assert np.allclose(model.target_params(np.ones(7)), [4.0, 1.0, 0.5, 1.0, 0.95, 0.4, 0.7])
    inside = np.array([0.4, 0.2, 0.1, 0.3, 0.6, 0.1, 0.5])
    assert np.allclose(model.target_params(inside), [1.5 + 0.4 * 2.5, 0.2, 0.1, 0.3, 0.6, 0.1, 0.5])
    wild = np.array([-2.0, 3.0, -1.0, 9.0, 0.1, -0.5, 2.0])
    assert np.allclose(model.target_params(wild), [1.5, 1.0, 0.0, 1.0, 0.5, 0.0, 0.7])


def test_affine_mapping_zero_action_commands_mid_range():
    model = make_action_model(AFFINE, CPGConfig(freq_range=[1.5, 4.0]), DT)
    assert np.all(model.low == -1.0) and np.all(model.high == 1.0)
    assert np.allclose(model.target_params(np.zeros(7)), [2.75, 0.5, 0.25, 0.5, 0.725, 0.2, 0.5])


def test_code_residuals_map_unit_interval_onto_plus_minus_a_tenth():
    model = make_action_model(MethodConfig(name="cpg_mod"), CPGConfig(), DT)
    assert np.allclose(model.low[7:], 0.0) and np.allclose(model.high[7:], 1.0)
    a = np.zeros(15)
    assert np.allclose(model.residuals(a), -0.1)  # an untrained policy adds -0.1 rad everywhere
    a[7:] = [0.0, 0.25, 0.5, 0.75, 1.0, 2.0, -1.0, 0.5]
    assert np.allclose(model.residuals(a), [-0.1, -0.05, 0.0, 0.05, 0.1, 0.1, -0.1, 0.0])


def test_centred_residuals_are_zero_at_zero_action():
    model = make_action_model(MethodConfig(name="cpg_mod", residual_mapping="centred"), CPGConfig(), DT)
    assert np.allclose(model.low[7:], -1.0)
    a = np.zeros(15)
    a[7:] = [0.0, 1.0, -1.0, 0.5, 3.0, -3.0, 0.2, -0.2]
    assert np.allclose(model.residuals(a), [0.0, 0.1, -0.1, 0.05, 0.1, -0.1, 0.02, -0.02])


def test_cpg_actions_smooth_parameters_with_eq_3_2_and_map_signs():
    cfg = CPGConfig()
    model = make_action_model(AFFINE, cfg, DT)
    start = np.array([2.0, 0.2, 0.1, 0.3, 0.6, 0.1, 0.5])
    model.reset(start)
    high_action = np.ones(7)  # every parameter's upper bound
    motor = model.targets(high_action)
    _, high = cpg.param_bounds(cfg.freq_range)
    expected_params = start + 10.0 * DT * (high - start)
    assert np.allclose(model.cpg.params, expected_params)
    hip, knee = cpg.pattern(cpg.leg_phases(model.cpg.phase_rad, cfg.phase_offsets_rad), expected_params)
    # DESIGN §4.8: URDF angle = -pattern angle for hips and knees.
    assert np.allclose(motor, -np.concatenate([hip, knee]))


def test_cpg_mod_adds_residuals_of_at_most_a_tenth_of_a_radian():
    cfg = CPGConfig()
    plain = make_action_model(AFFINE, cfg, DT)
    modulated = make_action_model(MethodConfig(name="cpg_mod", action_mapping="affine", residual_mapping="centred"), cfg, DT)
    start = np.array([3.0, 0.2, 0.1, 0.3, 0.6, 0.1, 0.5])
    plain.reset(start)
    modulated.reset(start)
    params_action = np.zeros(7)
    residuals = np.array([1.0, -1.0, 0.5, 0.0, 2.0, -3.0, 0.25, -0.5])
    base = plain.targets(params_action)
    moved = modulated.targets(np.concatenate([params_action, residuals]))
    assert np.allclose(moved - base, 0.1 * np.clip(residuals, -1, 1))


def test_cpg_model_requires_initial_parameters():
    model = make_action_model(MethodConfig(name="cpg"), CPGConfig(), DT)
    with pytest.raises(ValueError, match="initial CPG parameters"):
        model.reset(None)


def test_reset_keeps_a_start_gait_outside_table_3_5():
    """The thesis code starts from d in [0.3, 0.7] and f up to 5 Hz, unclipped."""
    model = make_action_model(MethodConfig(name="cpg"), CPGConfig(), DT)
    start = np.array([4.8, 0.3, 0.1, 0.5, 0.35, 0.0, 0.7])
    model.reset(start)
    assert np.allclose(model.cpg.params, start)
