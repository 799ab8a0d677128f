"""The env reproduces recorded rollouts exactly (guards optimisations of the hot path)."""

from pathlib import Path

import numpy as np
import pytest

from tests.fixtures.make_env_golden import CASES, VISION_CASES, rollout

GOLDEN = np.load(Path(__file__).parent.parent / "fixtures" / "env_golden.npz")


@pytest.mark.parametrize("name", sorted(CASES))
def test_env_matches_the_recorded_rollout(name):
    observations, rewards = rollout(*CASES[name])
    np.testing.assert_array_equal(observations, GOLDEN[f"{name}_obs"])
    np.testing.assert_allclose(rewards, GOLDEN[f"{name}_rewards"], rtol=0, atol=1e-9)


@pytest.mark.parametrize("name", sorted(VISION_CASES))
def test_vision_env_matches_the_recorded_rollout(name):
    """Same frames and encoder: the latents agree to float32 rounding, everything else exactly."""
    observations, rewards = rollout(*VISION_CASES[name], vision=True)
    expected = GOLDEN[f"{name}_obs"]
    latent = slice(-16, None)  # Table 3.4: the 16-d latent closes the observation
    np.testing.assert_array_equal(observations[:, :latent.start], expected[:, :latent.start])
    np.testing.assert_allclose(observations[:, latent], expected[:, latent], rtol=0, atol=1e-3)
    np.testing.assert_allclose(rewards, GOLDEN[f"{name}_rewards"], rtol=0, atol=1e-9)
