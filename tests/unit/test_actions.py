"""Action models of Table 4.1: dims, Table 3.5 rescaling, Eq 3.2 smoothing, residuals."""

import numpy as np
import pytest

from gaitlab import cpg
from gaitlab.config import CPGConfig, MethodConfig
from gaitlab.envs.actions import make_action_model, normalize, rescale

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
    model = make_action_model(MethodConfig(name="direct"), CPGConfig(), DT)
    assert np.allclose(model.targets(-np.ones(8)), [-1.0] * 4 + [-1.7] * 4)
    assert np.allclose(model.targets(np.ones(8)), [1.0] * 4 + [0.3] * 4)


def test_cpg_actions_smooth_parameters_with_eq_3_2_and_map_signs():
    cfg = CPGConfig()
    model = make_action_model(MethodConfig(name="cpg"), cfg, DT)
    start = np.array([2.0, 0.2, 0.1, 0.3, 0.6, 0.1, 0.5])
    model.reset(start)
    high_action = np.ones(7)  # every parameter's upper bound
    motor = model.targets(high_action)
    _, high = cpg.param_bounds(cfg.freq_range)
    expected_params = start + 10.0 * DT * (high - start)
    assert np.allclose(model.cpg.params, expected_params)
    hip, knee = cpg.pattern(cpg.leg_phases(model.cpg.phase_rad), expected_params)
    # DESIGN §4.8: URDF angle = -pattern angle for hips and knees.
    assert np.allclose(motor, -np.concatenate([hip, knee]))


def test_cpg_mod_adds_residuals_of_at_most_a_tenth_of_a_radian():
    cfg = CPGConfig()
    plain = make_action_model(MethodConfig(name="cpg"), cfg, DT)
    modulated = make_action_model(MethodConfig(name="cpg_mod"), cfg, DT)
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
