"""Observations beyond Tables 3.3 / 3.4 (``env.observe``): one entry per name, its declared
range and how it is read from the robot's state. They sit after the robot's (and the CPG's)
entries and before the vision latent, in the order ``env.observe`` lists them.

The thesis leaves heading to the camera; walking policies drift sideways (metres over a 10 m
path), so the yaw and the lateral offset of the base are the first candidates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from gaitlab.config import EXTRA_OBSERVATIONS
from gaitlab.sim.robot import RobotState


@dataclass(frozen=True)
class ExtraObservation:
    """One observed scalar: its declared range and its reader."""

    low: float
    high: float
    read: Callable[[RobotState], float]


OBSERVATIONS: dict[str, ExtraObservation] = {
    "yaw": ExtraObservation(-math.pi, math.pi, lambda state: float(state.rpy_rad[2])),  # heading (rad)
    "lateral_offset": ExtraObservation(-10.0, 10.0, lambda state: float(state.position_m[1])),  # base y (m)
}
assert tuple(OBSERVATIONS) == EXTRA_OBSERVATIONS, "gaitlab.config.EXTRA_OBSERVATIONS names these entries"


def bounds(names: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) of the extra observations ``names``."""
    return (np.array([OBSERVATIONS[n].low for n in names], np.float64),
            np.array([OBSERVATIONS[n].high for n in names], np.float64))


def read(names: list[str], state: RobotState, out: np.ndarray) -> None:
    """Write the extra observations ``names`` of ``state`` into ``out`` (a view of the observation)."""
    for index, name in enumerate(names):
        out[index] = OBSERVATIONS[name].read(state)
