"""The action models of Table 4.1 as data: name, label, plot colour and action layout.

This table is the one place a method is described; ``method.name`` is checked against it,
the env builds the action model registered under the name (``gaitlab.envs.actions``), and
analysis takes labels and colours from it. It imports nothing but the standard library, so
analysis can read it without a simulator.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

CPG_PARAMS = 7  # f, A_h, A_st, A_sw, d, o_h, o_k (Eqs 3.4-3.10)
MOTORS = 8  # hip and knee of the four legs


@dataclass(frozen=True)
class MethodSpec:
    """One action model: what its action vector holds and how tables and plots name it."""

    name: str
    suffix: str  # after the algorithm's name: PPO + "+CPG+mod"
    colour: str  # matplotlib colour of its curves and bars
    cpg_block: Optional[slice]  # action entries holding the CPG parameters
    residual_block: Optional[slice]  # action entries holding the motor residuals
    motor_block: Optional[slice] = None  # action entries holding motor targets (direct)

    @property
    def action_dim(self) -> int:
        """Length of the action vector."""
        return max(block.stop for block in (self.cpg_block, self.residual_block, self.motor_block) if block)

    @property
    def uses_cpg(self) -> bool:
        """Whether the policy drives the legs through the CPG (and so has CPG parameters to trace)."""
        return self.cpg_block is not None

    @property
    def has_residuals(self) -> bool:
        """Whether the action adds residuals to the CPG's motor targets."""
        return self.residual_block is not None

    def label(self, algo_label: str = "PPO") -> str:
        """The thesis's name of the method trained by ``algo_label`` ("PPO+CPG+mod", "SAC+CPG")."""
        return algo_label + self.suffix


METHODS: dict[str, MethodSpec] = {
    spec.name: spec
    for spec in (
        MethodSpec("direct", "", "tab:red", None, None, motor_block=slice(0, MOTORS)),
        MethodSpec("cpg", "+CPG", "tab:blue", slice(0, CPG_PARAMS), None),
        MethodSpec("cpg_mod", "+CPG+mod", "tab:green", slice(0, CPG_PARAMS),
                   slice(CPG_PARAMS, CPG_PARAMS + MOTORS)),
    )
}
METHOD_NAMES = tuple(METHODS)


def method_spec(name: str) -> MethodSpec:
    """The registered method ``name``; a ValueError lists the registered ones."""
    try:
        return METHODS[name]
    except KeyError:
        raise ValueError(f"unknown method {name!r}; choose one of {', '.join(METHOD_NAMES)}") from None
