"""The env reproduces recorded rollouts exactly (guards optimisations of the hot path)."""

from pathlib import Path

import numpy as np
import pytest

from tests.fixtures.make_env_golden import CASES, rollout

GOLDEN = np.load(Path(__file__).parent.parent / "fixtures" / "env_golden.npz")


@pytest.mark.parametrize("name", sorted(CASES))
def test_env_matches_the_recorded_rollout(name):
    observations, rewards = rollout(*CASES[name])
    np.testing.assert_array_equal(observations, GOLDEN[f"{name}_obs"])
    np.testing.assert_allclose(rewards, GOLDEN[f"{name}_rewards"], rtol=0, atol=1e-9)
