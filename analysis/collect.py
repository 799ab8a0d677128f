"""Finished run directories as :class:`Run` objects: their config, metadata and evaluation files.

Every finished (``done``) run under the roots searched is read once, with its ``config.yaml``
completed by the keys added since it ran (:func:`completed_config`), and listed once more per
extra evaluation (``eval_<policy>/``). Grouping runs into table rows is ``grouping.py``'s job.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Optional

import pandas as pd

from gaitlab import runs
from gaitlab.config import complete_saved_config

REPO = Path(__file__).resolve().parent.parent
DEFAULT_ROOTS = (REPO / "multirun",)
DEFAULT_OUT = REPO / "analysis" / "out"
# runs of hyperparameter searches (conf/hparams_search/): trials on search seeds, never table rows
SEARCH_EXPERIMENTS = "hparams_search/"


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

    @property
    def eval_dir(self) -> Path:
        """This evaluation's directory: ``eval/`` or ``eval_<policy>/``."""
        return runs.RunPaths(self.root).eval_dir(self.evaluation)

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
            if str(run.config.get("experiment_name", "")).startswith(SEARCH_EXPERIMENTS):
                continue  # a search trial's seed: its study scores it, no table pools it
            found[resolved] = run
    listed = list(found.values())
    if evaluations:
        for run in list(listed):
            for policy in runs.extra_evaluations(run.root):
                listed.append(Run(root=run.root, base=run.base, config=run.config, meta=run.meta, evaluation=policy))
    return sorted(listed, key=lambda r: (str(r.base), r.name))
