"""Finished runs -> groups per thesis table and method, statistics, and the thesis's numbers.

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

import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Optional, Sequence

import numpy as np
import pandas as pd
from scipy import stats

from gaitlab import runs
from analysis.labels import ALGOS, method_label, method_rank
from analysis.thesis import RL_TABLES
from gaitlab.config import EXECUTION_ONLY_KEYS, complete_saved_config

REPO = Path(__file__).resolve().parent.parent
DEFAULT_ROOTS = (REPO / "multirun",)
DEFAULT_OUT = REPO / "analysis" / "out"

BOOTSTRAP_RESAMPLES = 9999
BOOTSTRAP_SEED = 20240613  # fixed: the golden test needs identical intervals on every machine
CONFIDENCE = 0.95


# Keys that may differ between runs pooled into one row: the seed and pure bookkeeping.
# Sections a task never reads are ignored too (``rollout``, ``bench``, ``collect`` for
# training; everything outside ``vae`` for a VAE run). Everything else must agree.
IGNORED_KEYS = (
    "seed", "run_dir", "experiment_name", "variant", "overwrite", "algo.dir_suffix", *EXECUTION_ONLY_KEYS,
    # how a run was evaluated is compared as eval.policy, eval.model and eval.normalizer (see comparable_config)
    "eval.deterministic", "eval.extra_policies", "eval.n_workers", "eval.out_dir", "eval.tag",
    "vae.out_dir", "vae.export_dir", "vae.progress_bar", "collect.progress_bar",
)
IGNORED_SECTIONS = {"train": ("rollout", "bench", "collect", "video", "search"), "vae": ()}


@dataclass
class Run:
    """One finished run directory with its flattened config and metadata."""

    root: Path
    base: Path  # the root it was found under (for relative names)
    config: dict[str, Any]
    meta: dict[str, Any]
    flat: dict[str, Any] = field(default_factory=dict)
    evaluation: Optional[str] = None  # None: eval/ (the main one); else eval_<policy>/

    @property
    def task(self) -> str:
        return str(self.config.get("task", "train"))

    @property
    def seed(self) -> int:
        return int(self.config.get("seed", 0))

    @property
    def algo(self) -> str:
        """Learning algorithm (ppo | sac | td3); runs saved before the algo group are ppo."""
        return str(self.get("algo.name", "ppo"))

    def get(self, dotted: str, default: Any = None) -> Any:
        node: Any = self.config
        for part in dotted.split("."):
            if not isinstance(node, dict) or part not in node:
                return default
            node = node[part]
        return node

    @property
    def summary(self) -> dict[str, Any]:
        """meta.json's summary of this evaluation ({} when it has none)."""
        if self.evaluation is None:
            return self.meta.get("evaluation") or {}
        return (self.meta.get("evaluations") or {}).get(self.evaluation) or {}

    @property
    def policy(self) -> str:
        """Evaluation policy (deterministic | stochastic | expected): the extra evaluation's
        name, else meta.json's evaluation, else the config's ``eval.deterministic``."""
        if self.evaluation is not None:
            return self.evaluation
        summary = self.summary
        if summary.get("policy"):
            return str(summary["policy"])
        if summary.get("deterministic") is not None:
            return "deterministic" if summary["deterministic"] else "stochastic"
        return "deterministic" if self.get("eval.deterministic", True) else "stochastic"

    @property
    def deterministic(self) -> bool:
        return self.policy == "deterministic"

    @property
    def model(self) -> str:
        """Which policy was evaluated: best (by training reward) or final (older runs: final)."""
        return str(self.summary.get("model") or "final")

    @property
    def normalizer(self) -> str:
        """Which VecNormalize statistics the policy was evaluated with: its own (saved with it)
        or the run's final ones (``eval.normalizer=final``, recorded in the summary)."""
        return str(self.summary.get("normalizer") or "own")

    @property
    def name(self) -> str:
        """Path relative to the root it was found under (stable across machines), and the
        extra evaluation's directory when this is one."""
        try:
            rel = self.root.relative_to(self.base)
        except ValueError:
            rel = self.root
        name = str(rel) if str(rel) != "." else self.root.name
        return name if self.evaluation is None else f"{name} (eval_{self.evaluation})"

    def trials(self) -> pd.DataFrame:
        """This evaluation's trials.csv."""
        return runs.load_trials(self.root, self.evaluation)

    def trace(self) -> pd.DataFrame:
        """This evaluation's trace.csv."""
        return runs.load_trace(self.root, self.evaluation)

    @property
    def sim_hours_per_timestep(self) -> float:
        """Simulated hours per policy timestep: action_repeat physics steps at sim.frequency_hz."""
        repeat = int(self.get("control.action_repeat", 1) or 1)
        hz = float(self.get("sim.frequency_hz", 500) or 500)
        return repeat / hz / 3600.0

    @property
    def timesteps(self) -> Optional[int]:
        done = self.meta.get("timesteps_done")
        return int(done) if done is not None else None

    @property
    def commit(self) -> str:
        commit = (self.meta.get("git_commit") or "unknown")[:10]
        return commit + ("+dirty" if self.meta.get("git_dirty") else "")


def _flatten(node: Any, prefix: str = "") -> dict[str, Any]:
    flat: dict[str, Any] = {}
    if isinstance(node, dict):
        for key, value in node.items():
            flat.update(_flatten(value, f"{prefix}{key}."))
    else:
        flat[prefix[:-1]] = tuple(node) if isinstance(node, list) else node
    return flat


def comparable_config(run: Run, ignore_sections: Sequence[str] = ()) -> dict[str, Any]:
    """The run's config keys that must agree for pooling (ignored keys and sections dropped)."""
    flat = _flatten(run.config)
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


def completed_config(root: Path) -> dict[str, Any]:
    """The run's config.yaml with keys added since it ran filled in (their old behaviour), so
    runs of several code versions pool when they trained alike; as saved if that fails."""
    raw = runs.read_config(root)
    if not raw:
        return raw
    try:
        return complete_saved_config(raw)
    except Exception as error:  # a config from a schema that has since lost keys
        print(f"analysis: {root}: config.yaml does not fit the current schema ({error}); read as saved",
              file=sys.stderr)
        return raw


def load_runs(roots: Iterable[Path | str], evaluations: bool = True) -> list[Run]:
    """Every finished (``done``) run under ``roots``, each listed once; with ``evaluations``
    also one more :class:`Run` per extra evaluation (``eval_<policy>/``) of a run."""
    found: dict[Path, Run] = {}
    for base in roots:
        base = Path(base)
        for root in runs.find_runs([base]):
            resolved = root.resolve()
            if resolved in found:
                continue
            run = Run(root=root, base=base, config=completed_config(root), meta=runs.read_meta(root))
            if not run.config:
                print(f"analysis: skipping {root}: it has `done` but no config.yaml", file=sys.stderr)
                continue
            found[resolved] = run
    listed = list(found.values())
    if evaluations:
        for run in list(listed):
            for policy in runs.extra_evaluations(run.root):
                listed.append(Run(root=run.root, base=run.base, config=run.config, meta=run.meta, evaluation=policy))
    return sorted(listed, key=lambda r: (str(r.base), r.name))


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


def _format_value(value: Any) -> str:
    if isinstance(value, tuple):
        return "[" + ", ".join(_format_value(v) for v in value) + "]"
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
        split = ", ".join(f"{k}={_format_value(bucket[0].flat.get(k))}" for k in differing if k != "eval.policy")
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


def first_reward_crossing(run: Run, threshold: float) -> Optional[int]:
    """First ``time/total_timesteps`` whose ``rollout/ep_rew_mean`` >= threshold, or None."""
    if not runs.RunPaths(run.root).progress.exists():
        return None
    progress = runs.load_progress(run.root)
    if "rollout/ep_rew_mean" not in progress.columns:
        return None
    hit = progress.loc[progress["rollout/ep_rew_mean"] >= threshold, "time/total_timesteps"]
    return int(hit.iloc[0]) if len(hit) else None


def wall_clock_at(run: Run, timesteps: int) -> Optional[float]:
    """Seconds since training started (``train/monitor.csv``'s ``t``, carried over resumes) at the
    first training episode that ended at or after ``timesteps``, or None when none did."""
    if not runs.RunPaths(run.root).monitor.exists():
        return None
    monitor = runs.load_monitor(run.root)
    if monitor.empty:
        return None
    after = monitor.loc[monitor["timesteps"] >= timesteps, "t"]
    return float(after.min()) if len(after) else None


def first_success_episode(run: Run, threshold: float, window: int) -> Optional[pd.Series]:
    """The ``train/monitor.csv`` row of the first training episode at which the rolling rate of
    ``reached_goal`` over the last ``window`` episodes reaches ``threshold``, or None."""
    if not runs.RunPaths(run.root).monitor.exists():
        return None
    monitor = runs.load_monitor(run.root)
    if monitor.empty:
        return None
    monitor = monitor.sort_values("timesteps", kind="stable")
    rate = monitor["reached_goal"].astype(bool).astype(float).rolling(window, min_periods=window).mean()
    hit = monitor.loc[rate >= threshold]
    return hit.iloc[0] if len(hit) else None


def reward_curves_over_seeds(group_runs: Sequence[Run]) -> Optional[tuple[np.ndarray, np.ndarray]]:
    """(timesteps grid, ``rollout/ep_rew_mean`` per seed on it) over the span every seed has
    logged, or None without data: the line and band of the training-curve figures."""
    curves = []
    for run in group_runs:
        if not runs.RunPaths(run.root).progress.exists():
            continue
        progress = runs.load_progress(run.root)
        if "rollout/ep_rew_mean" not in progress.columns:
            continue
        curve = progress[["time/total_timesteps", "rollout/ep_rew_mean"]].dropna().to_numpy(dtype=float)
        if len(curve):
            curves.append(curve)
    if not curves:
        return None
    grid = np.unique(np.concatenate([c[:, 0] for c in curves]))
    grid = grid[grid <= min(c[-1, 0] for c in curves)]  # where every seed has data
    if len(grid) == 0:
        return None
    return grid, np.vstack([np.interp(grid, c[:, 0], c[:, 1]) for c in curves])


# ------------------------------------------------------------------------------------------
# Statistics


def bootstrap_ci(values: Sequence[float]) -> tuple[float, float]:
    """95 % percentile-bootstrap interval of the mean over seeds; NaNs if fewer than 2 values.

    Percentile rather than BCa: with 2-3 seeds BCa's acceleration estimate is undefined or wild.
    """
    data = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    if len(data) < 2:
        return math.nan, math.nan
    if np.all(data == data[0]):
        return float(data[0]), float(data[0])
    result = stats.bootstrap(
        (data,), np.mean, n_resamples=BOOTSTRAP_RESAMPLES, confidence_level=CONFIDENCE,
        method="percentile", rng=np.random.default_rng(BOOTSTRAP_SEED),
    )
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def wilson_ci(successes: int, trials: int) -> tuple[float, float]:
    """95 % Wilson score interval of a success rate from pooled trials."""
    if trials == 0:
        return math.nan, math.nan
    ci = stats.binomtest(int(successes), int(trials)).proportion_ci(confidence_level=CONFIDENCE, method="wilson")
    return float(ci.low), float(ci.high)


def finite_mean(values: Sequence[float]) -> float:
    """Mean of the finite values (NaN if none)."""
    data = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(data)) if data else math.nan


def median_cost_of_transport(tables: Sequence[pd.DataFrame]) -> float:
    """Median cost of transport over the pooled trials of ``tables`` that have one (the
    evaluation leaves it NaN for trials that moved 0.1 m or less); NaN if none do."""
    values = [float(v) for t in tables if "cost_of_transport" in t for v in t["cost_of_transport"] if math.isfinite(v)]
    return float(np.median(values)) if values else math.nan


# ------------------------------------------------------------------------------------------
# VAE run files (Table 3.2, Figures 3.3 / 3.4): not in RunPaths, read with pandas / json


def vae_losses(run: Run) -> pd.DataFrame:
    """``losses.csv`` of a VAE run (one row per epoch)."""
    return pd.read_csv(run.root / "losses.csv")


def vae_metrics(run: Run) -> dict[str, Any]:
    """``metrics.json`` of a VAE run ({} when absent)."""
    path = run.root / "metrics.json"
    return json.loads(path.read_text()) if path.exists() else {}


def vae_probe(run: Run) -> dict[str, Any]:
    """The latent probe of a VAE run's encoder (``probe-<data dir>.json``, written by
    ``task=probe vae.checkpoint=<run>/encoder.pt``; the first by name when there are several),
    or {} when none was run."""
    found = sorted(run.root.glob("probe-*.json"))
    return json.loads(found[0].read_text()) if found else {}
