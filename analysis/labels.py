"""How tables and figures name and colour methods and algorithms.

Methods come from the registry ``gaitlab.methods`` (their suffix, colour and whether they drive
a CPG); this module only adds the learning algorithms (``conf/algo/``) and the orders rows follow.
"""

from __future__ import annotations

from gaitlab.methods import METHOD_NAMES, METHODS

ALGOS = ("ppo", "sac", "td3")  # the thesis's PPO first, then the extensions (conf/algo/)
ALGO_LABELS = {"ppo": "PPO", "sac": "SAC", "td3": "TD3"}
UNKNOWN_COLOUR = "tab:gray"


def algo_label(algo: str) -> str:
    """"PPO", "SAC", "TD3"; an unknown algorithm in capitals."""
    return ALGO_LABELS.get(algo, algo.upper())


def method_label(method: str, algo: str = "ppo") -> str:
    """The thesis's name of a method trained by ``algo`` ("PPO+CPG+mod", "SAC+CPG"); other keys
    (VAE rows, unknown methods) as they are."""
    if method not in METHODS:
        return method
    return METHODS[method].label(algo_label(algo))


def method_colour(method: str) -> str:
    """The registry's plot colour of a method (grey for anything else)."""
    return METHODS[method].colour if method in METHODS else UNKNOWN_COLOUR


def method_rank(method: str) -> int:
    """Position of a method in the thesis's order (direct, cpg, cpg_mod); unknown keys after them."""
    return METHOD_NAMES.index(method) if method in METHODS else len(METHOD_NAMES)


def uses_cpg(method: object) -> bool:
    """Whether ``method`` names a registered method whose policy drives the legs through the CPG."""
    return isinstance(method, str) and method in METHODS and METHODS[method].uses_cpg
