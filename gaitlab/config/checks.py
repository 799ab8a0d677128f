"""The config's error type and the value checks its schemas share."""

from __future__ import annotations

import math
from dataclasses import field
from typing import Any, Optional, Sequence


class ConfigError(ValueError):
    """A config value is wrong; the message names the key and how to fix it."""


def require(ok: bool, key: str, message: str) -> None:
    if not ok:
        raise ConfigError(f"{key}: {message}")


def check_range(key: str, pair: Sequence[float], low: float = -math.inf) -> None:
    require(len(pair) == 2, key, f"expected [low, high], got {list(pair)}")
    require(pair[0] < pair[1], key, f"low must be below high, got {list(pair)}")
    require(pair[0] >= low, key, f"values must be >= {low}, got {list(pair)}")


def check_optional_range(key: str, pair: Optional[Sequence[float]], low: float = -math.inf) -> None:
    if pair is not None:
        require(len(pair) == 2 and pair[0] <= pair[1], key, f"expected [low, high] with low <= high, got {list(pair)}")
        require(pair[0] >= low, key, f"values must be >= {low}, got {list(pair)}")


EXECUTION_ONLY = "execution_only"


def execution_only(default: Any) -> Any:
    """A field that changes how a run executes (speed, logging, processes), not what it learns
    from: a run may resume under another value, and analysis pools runs that differ in it."""
    return field(default=default, metadata={EXECUTION_ONLY: True})
