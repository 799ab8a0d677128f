"""Runs -> groups per thesis table and method: one group is one row of a table.

A run belongs to a table by its config, not by where it lies: Tables 4.3 / 4.5 / 4.7 are
``task=train`` runs with ``env.name`` plain / slope / slope and ``ppo.name`` plain / slope /
slope_small; Table 3.2 is ``task=vae`` runs, one row per ``vae.name``. Runs of one row are
pooled over seeds only if their configs agree on everything else (see :data:`IGNORED_KEYS`);
otherwise the row is split and each part is labelled by the keys that differ. A row holds one
learning algorithm (``algo.name``: ppo, sac or td3): runs of several algorithms for one table and
method become rows of their own, labelled by the algorithm ("SAC+CPG+mod"), not by the keys of
their ``algo`` sections.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import Any, Iterable, Optional, Sequence

from analysis.collect import Run
from analysis.labels import ALGOS, method_label, method_rank
from analysis.thesis import RL_TABLES
from gaitlab.config import EXECUTION_ONLY_KEYS, flatten

# Keys that may differ between runs pooled into one row: the seed and pure bookkeeping.
# Sections a task never reads are ignored too (``rollout``, ``bench``, ``collect`` for
# training; everything outside ``vae`` for a VAE run). Everything else must agree.
IGNORED_KEYS = (
    "seed", "run_dir", "experiment_name", "variant", "overwrite", "algo.dir_suffix", *EXECUTION_ONLY_KEYS,
    # how a run was evaluated is compared as eval.policy, eval.model and eval.normalizer (see comparable_config)
    "eval.deterministic", "eval.extra_policies", "eval.out_dir", "eval.tag", "vae.out_dir", "vae.export_dir",
    # the reward's terms that the old spellings (progress_weight, angular_weights, energy_weight)
    # mirror: rows are compared, and named, by those, as they were before env.reward.terms
    "env.reward.terms.progress", "env.reward.terms.angular", "env.reward.terms.energy", "env.reward.angular_axes",
)
IGNORED_SECTIONS = {"train": ("rollout", "bench", "collect", "video", "search"), "vae": ()}


def comparable_config(run: Run, ignore_sections: Sequence[str] = ()) -> dict[str, Any]:
    """The run's config keys that must agree for pooling (ignored keys and sections dropped)."""
    flat = flatten(run.config)
    flat["eval.policy"] = run.policy  # a re-evaluation may differ from config.yaml
    flat["eval.model"] = run.model
    flat["eval.normalizer"] = run.normalizer
    ignored_sections = IGNORED_SECTIONS.get(run.task, ())
    if run.algo == "ppo":  # PPO reads its hyperparameters from ``ppo``; nothing in ``algo`` but the name
        ignored_sections = (*ignored_sections, "algo")
    # the open-loop gait only matters to task=rollout and to runs that start every episode from it
    if run.get("env.random_cpg_init", True):
        flat = {k: v for k, v in flat.items() if not k.startswith("cpg.rollout_params.")}
    kept = {}
    for key, value in flat.items():
        if key in IGNORED_KEYS or key.split(".")[0] in ignored_sections or key.split(".")[0] in ignore_sections:
            continue
        if run.task == "vae" and not (key.startswith("vae.") or key == "task"):
            continue
        kept[key] = value
    return kept


@dataclass
class Group:
    """Runs pooled into one table row: same table, method (or VAE row) and config but seed."""

    table: str
    key: str  # method name, or vae.name for Table 3.2
    runs: list[Run]
    split: str = ""  # "key=value, ..." when the row's runs disagreed and were split
    algo: str = "ppo"  # learning algorithm of every run in the row
    tag: str = ""  # a short name for a long split: the sweep directories that hold the row's runs

    @property
    def seeds(self) -> list[int]:
        return [run.seed for run in self.runs]

    @property
    def label(self) -> str:
        base = method_label(self.key, self.algo)
        short = self.tag or self.split
        return f"{base} ({short})" if short else base

    @property
    def policy(self) -> str:
        """Evaluation policy (deterministic | stochastic | expected)."""
        return "/".join(sorted({run.policy for run in self.runs}))

    @property
    def model(self) -> str:
        """Evaluated model: best (by training reward) or final."""
        return "/".join(sorted({run.model for run in self.runs}))


def is_ablation(run: Run) -> bool:
    """Whether a run belongs to an ablation sweep (``experiment_name`` ablation_*), not a table."""
    return str(run.get("experiment_name", "")).startswith("ablation")


def table_of(run: Run) -> Optional[str]:
    """Which thesis table a run belongs to (``table_3_2``, ``table_4_x``) or None."""
    if run.task == "vae":
        return "table_3_2"
    if run.task != "train":
        return None
    if is_ablation(run):
        return str(run.get("experiment_name"))
    for spec in RL_TABLES:
        if run.get("env.name") == spec.env and run.get("ppo.name") == spec.ppo:
            return spec.key
    return None


def format_value(value: Any) -> str:
    if isinstance(value, tuple):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    return str(value)


def split_by_config(table: str, key: str, members: Sequence[Run], algo: str = "ppo") -> list[Group]:
    """Split runs of one algorithm into groups whose comparable configs agree; label each by the
    differing keys."""
    keys = sorted(set().union(*(run.flat.keys() for run in members)))
    differing = [k for k in keys if len({repr(run.flat.get(k)) for run in members}) > 1]
    buckets: dict[tuple, list[Run]] = {}
    for run in members:
        buckets.setdefault(tuple(repr(run.flat.get(k)) for k in differing), []).append(run)
    if differing:
        print(
            f"analysis: {table} {method_label(key, algo)}: runs differ in {', '.join(differing)}; "
            f"not pooled, one row per config",
            file=sys.stderr,
        )
    # where the rows come from distinct sweep directories, those name a long split better
    # (the evaluation policy has a column of its own, so it may tell two rows apart as well)
    sweeps = [", ".join(sorted({sweep_directory(run) for run in bucket})) for bucket in buckets.values()]
    policies = ["/".join(sorted({run.policy for run in bucket})) for bucket in buckets.values()]
    by_sweep = len(set(zip(sweeps, policies))) == len(sweeps)
    groups = []
    for bucket, sweep in zip(buckets.values(), sweeps):
        # the evaluation policy has its own column: it splits rows but does not name them
        split = ", ".join(f"{k}={format_value(bucket[0].flat.get(k))}" for k in differing if k != "eval.policy")
        # a row from another experiment's sweep (robust_slope in Table 4.7) says so even when alone
        foreign = not split and sweep != table and sweep in {run.get("experiment_name") for run in bucket}
        tag = sweep if (by_sweep and len(split) > SHORT_LABEL_CHARS) or foreign else ""
        groups.append(Group(table, key, _unique_seeds(table, key, bucket), split, algo, tag))
    return sorted(groups, key=lambda g: g.split)


SHORT_LABEL_CHARS = 60  # splits longer than this are labelled by their sweep directory


def sweep_directory(run: Run) -> str:
    """The first directory of a run's path under the root it was found in (the sweep's,
    e.g. ``table_4_3_v1``), or the run's own name when it lies directly there."""
    try:
        parts = run.root.relative_to(run.base).parts
    except ValueError:
        parts = (run.root.name,)
    return parts[0] if len(parts) > 1 else run.root.name


def _unique_seeds(table: str, key: str, bucket: list[Run]) -> list[Run]:
    """Drop runs repeating a seed with an identical config (e.g. a copied directory)."""
    kept: dict[int, Run] = {}
    for run in bucket:
        if run.seed in kept:
            print(
                f"analysis: {table} {key}: {run.name} repeats seed {run.seed} of {kept[run.seed].name} "
                f"with the same config; counting it once",
                file=sys.stderr,
            )
            continue
        kept[run.seed] = run
    return [kept[seed] for seed in sorted(kept)]


def group_runs(all_runs: Iterable[Run], training_only: bool = False) -> dict[str, list[Group]]:
    """Groups per table key, methods in the thesis's order (VAE rows by name), each method's
    algorithms in the order of :data:`ALGOS`.

    ``training_only``: compare configs without ``eval`` (for training curves and sample
    efficiency, where how a run was evaluated does not matter); copies of one training run
    that differ only in their evaluation then count once.
    """
    all_runs = [run for run in all_runs if not (training_only and run.evaluation is not None)]
    for run in all_runs:
        run.flat = comparable_config(run, ("eval",) if training_only else ())
    members: dict[tuple[str, str, str], list[Run]] = {}
    for run in all_runs:
        table = table_of(run)
        if table is None:
            print(f"analysis: {run.name} matches no thesis table (task={run.task}); left out", file=sys.stderr)
            continue
        key = str(run.get("vae.name")) if table == "table_3_2" else str(run.get("method.name"))
        members.setdefault((table, key, run.algo), []).append(run)
    algo_order = {a: i for i, a in enumerate(ALGOS)}

    def row_order(member: tuple[str, str, str]) -> tuple:
        table, key, algo = member
        return table, method_rank(key), key, algo_order.get(algo, 99), algo

    grouped: dict[str, list[Group]] = {}
    for table, key, algo in sorted(members, key=row_order):
        grouped.setdefault(table, []).extend(split_by_config(table, key, members[(table, key, algo)], algo))
    return grouped
