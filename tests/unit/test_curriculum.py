"""env.terrain.curriculum_levels: legged_gym's terrain curriculum on the slope path."""

import numpy as np
import pytest

from gaitlab.config import ConfigError, load_config
from gaitlab.envs import make
from gaitlab.envs.curriculum import TerrainCurriculum
from gaitlab.sim import terrain


def test_levels_scale_the_thesis_ramps_from_flat_and_move_by_half_the_goal():
    ladder = TerrainCurriculum(5, [5.0, 10.0])
    rng = np.random.default_rng(0)
    assert ladder.pitch_range_deg() == [0.0, 0.0]
    assert ladder.update(6.0, 10.0, False, rng) == 1 and ladder.pitch_range_deg() == [1.25, 2.5]
    assert ladder.update(4.0, 10.0, False, rng) == 0  # less than half: down
    assert ladder.update(3.0, 10.0, False, rng) == 0  # the floor holds
    for _ in range(6):
        ladder.update(9.0, 10.0, False, rng)
    assert ladder.level == 4 and ladder.pitch_range_deg() == [5.0, 10.0]  # the top is the thesis's path
    draws = set()  # solved at the top: a random level
    for _ in range(40):
        ladder.level = 4
        draws.add(ladder.update(10.0, 10.0, True, rng))
    assert draws <= set(range(5)) and len(draws) > 2


def test_a_training_env_climbs_from_flat_and_evaluation_walks_the_thesis_path():
    env = make("slope", "cpg", ["env.terrain.curriculum_levels=3"])
    try:
        env.reset(seed=0)
        ramps = [s.pitch_deg for s in env.segments if s.kind == terrain.RAMP]
        assert ramps and max(ramps) == 0.0  # level 0: flat ramps
        env._last_episode = (8.0, False)  # an episode that walked past half the goal
        env.reset(seed=1)
        ramps = [s.pitch_deg for s in env.segments if s.kind == terrain.RAMP]
        assert env.curriculum.level == 1 and all(2.5 <= p <= 5.0 for p in ramps)
    finally:
        env.close()
    evaluation = make("slope", "cpg", ["env.terrain.curriculum_levels=3"], evaluation=True)
    try:
        evaluation.reset(seed=0)
        assert evaluation.curriculum is None
        assert all(5.0 <= s.pitch_deg <= 10.0 for s in evaluation.segments if s.kind == terrain.RAMP)
    finally:
        evaluation.close()


def test_one_level_is_refused():
    with pytest.raises(ConfigError, match="curriculum_levels"):
        load_config(["env=slope", "env.terrain.curriculum_levels=1"])
