"""A terrain curriculum for the slope env (``env.terrain.curriculum_levels``), as legged_gym's
(Rudin et al. 2021): each training env keeps a level; level k of n draws its ramps from
``ramp_pitch_deg`` scaled by k/(n-1), so level 0 is flat and the top level is the thesis's
5-10 degrees. After an episode that walked more than half the goal distance the env moves up a
level, after one that covered less than half it moves down, and one that solved the top level
goes to a random level. Evaluation envs never use it: they walk the thesis's path.
"""

from __future__ import annotations

import numpy as np


class TerrainCurriculum:
    """One env's level on a ladder of ``levels`` ramp steepnesses."""

    def __init__(self, levels: int, ramp_pitch_deg: list[float]) -> None:
        if levels < 2:
            raise ValueError(f"a curriculum needs at least 2 levels, got {levels}")
        self.levels, self.level = levels, 0
        self.low_deg, self.high_deg = float(ramp_pitch_deg[0]), float(ramp_pitch_deg[1])

    def pitch_range_deg(self) -> list[float]:
        """The ramp pitch range of the current level."""
        scale = self.level / (self.levels - 1)
        return [self.low_deg * scale, self.high_deg * scale]

    def update(self, distance_m: float, goal_m: float, reached_goal: bool, rng: np.random.Generator) -> int:
        """Move after an episode that ended at ``distance_m`` of ``goal_m``; returns the new level."""
        top = self.levels - 1
        if reached_goal and self.level == top:
            self.level = int(rng.integers(0, self.levels))
        elif distance_m > goal_m / 2:
            self.level = min(self.level + 1, top)
        elif distance_m < goal_m / 2:
            self.level = max(self.level - 1, 0)
        return self.level
