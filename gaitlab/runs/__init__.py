"""Run-directory layout (DESIGN §3, a contract): paths, markers, metadata, readers.

Analysis reads runs only through this module and pandas, so it imports neither
pybullet nor torch.
"""

from __future__ import annotations

import functools
import json
import math
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Any, Iterable, Optional

import pandas as pd

TRIAL_COLUMNS = (
    "trial",
    "seed",
    "final_x_m",
    "final_y_m",
    "reached_goal",
    "goal_time_s",
    "fell",
    "duration_s",
    "return",
    "cost_of_transport",
    "energy_j",
)
MONITOR_COLUMNS = ("r", "l", "t", "timesteps", "x_m", "reached_goal", "fell")
_CHECKPOINT = re.compile(r"^model_(\d+)_steps\.zip$")
_PACKAGES = ("gaitlab", "torch", "pybullet", "stable-baselines3", "gymnasium", "hydra-core", "numpy")


def checkpoint_choice(which: str) -> Optional[int]:
    """The timesteps an ``eval.model`` value names when it is a checkpoint (a string of digits), else None."""
    return int(which) if which.isdigit() else None


@dataclass(frozen=True)
class RunPaths:
    """Where each file of one run lives."""

    root: Path

    @property
    def config(self) -> Path:
        return self.root / "config.yaml"

    @property
    def meta(self) -> Path:
        return self.root / "meta.json"

    @property
    def progress(self) -> Path:
        return self.root / "train" / "progress.csv"

    @property
    def monitor(self) -> Path:
        return self.root / "train" / "monitor.csv"

    @property
    def tensorboard(self) -> Path:
        return self.root / "tb"

    @property
    def checkpoints(self) -> Path:
        return self.root / "checkpoints"

    @property
    def model(self) -> Path:
        return self.root / "model.zip"

    @property
    def vecnormalize(self) -> Path:
        return self.root / "vecnormalize.pkl"

    @property
    def best_model(self) -> Path:
        return self.root / "best_model.zip"

    @property
    def best_vecnormalize(self) -> Path:
        return self.root / "best_vecnormalize.pkl"

    def policy_files(self, which: str) -> tuple[Path, Path]:
        """(model zip, VecNormalize pickle) of the ``best`` or ``final`` policy, or of the
        checkpoint taken at ``which`` timesteps (a string of digits)."""
        if which == "best":
            return self.best_model, self.best_vecnormalize
        steps = checkpoint_choice(which)
        return self.checkpoint(steps) if steps is not None else (self.model, self.vecnormalize)

    def eval_dir(self, policy: Optional[str] = None) -> Path:
        """``eval/`` (the main evaluation) or ``eval_<policy>/`` (an extra one)."""
        return self.root / ("eval" if policy is None else f"eval_{policy}")

    def robustness(self, tag: str) -> Path:
        """``robustness/<tag>/``: an evaluation under other perturbations (its own eval*/ dirs)."""
        return self.root / "robustness" / tag

    @property
    def trials(self) -> Path:
        return self.eval_dir() / "trials.csv"

    @property
    def trace(self) -> Path:
        return self.eval_dir() / "trace.csv"

    @property
    def done(self) -> Path:
        return self.root / "done"

    def checkpoint(self, steps: int) -> tuple[Path, Path]:
        """(model zip, VecNormalize pickle) of the checkpoint taken at ``steps`` timesteps."""
        return (
            self.checkpoints / f"model_{steps}_steps.zip",
            self.checkpoints / f"vecnormalize_{steps}_steps.pkl",
        )


def is_done(root: Path | str) -> bool:
    """Whether the run finished (its ``done`` marker exists)."""
    return RunPaths(Path(root)).done.exists()


def mark_done(root: Path | str) -> None:
    """Write the ``done`` marker, last of all files."""
    RunPaths(Path(root)).done.write_text(datetime.now(timezone.utc).isoformat() + "\n")


def checkpoint_steps(root: Path | str) -> list[int]:
    """The timesteps of the run's complete checkpoints (model and VecNormalize), ascending."""
    paths = RunPaths(Path(root))
    if not paths.checkpoints.is_dir():
        return []
    matches = (_CHECKPOINT.match(entry.name) for entry in paths.checkpoints.iterdir())
    steps = (int(match.group(1)) for match in matches if match)
    return sorted(n for n in steps if paths.checkpoint(n)[1].exists())


def latest_checkpoint(root: Path | str) -> Optional[tuple[int, Path, Path]]:
    """(timesteps, model, vecnormalize) of the newest complete checkpoint, or None."""
    steps = checkpoint_steps(root)
    return (steps[-1], *RunPaths(Path(root)).checkpoint(steps[-1])) if steps else None


def _git(*args: str) -> str:
    repo = Path(__file__).resolve().parent.parent
    try:
        out = subprocess.run(["git", *args], cwd=repo, capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return ""
    return out.stdout.strip() if out.returncode == 0 else ""


def _command_line() -> list[str]:
    program = Path(sys.argv[0]).name
    head = ["python", "-m", "gaitlab"] if program == "__main__.py" else [program]
    return head + sys.argv[1:]


@functools.lru_cache(maxsize=1)
def code_state() -> tuple[Optional[str], bool]:
    """(git commit, dirty flag) of the code this process runs: read once, at the first call
    (``gaitlab.app.main`` makes it at start-up), so a commit made while a long run or a sweep
    is going does not relabel what the process had already loaded."""
    commit = _git("rev-parse", "HEAD") or None
    # tracked results (multirun/, analysis/out/) change as runs train: only code and configs count
    dirty = bool(_git("status", "--porcelain", "--untracked-files=no", "--", ".",
                      ":(exclude)multirun", ":(exclude)analysis/out"))
    return commit, dirty


def provenance() -> dict[str, Any]:
    """Git commit and dirty flag (:func:`code_state`), command line, package versions, host facts."""
    versions = {}
    for name in _PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    commit, dirty = code_state()
    return {
        "git_commit": commit,
        "git_dirty": dirty,
        "command": _command_line(),
        "python": sys.version.split()[0],
        "packages": versions,
        "cpu_count": os.cpu_count(),
    }


def read_meta(root: Path | str) -> dict[str, Any]:
    """The run's ``meta.json`` ({} when absent)."""
    path = RunPaths(Path(root)).meta
    return json.loads(path.read_text()) if path.exists() else {}


def update_meta(root: Path | str, **fields: Any) -> dict[str, Any]:
    """Merge ``fields`` into ``meta.json`` (written atomically); returns the new content."""
    path = RunPaths(Path(root)).meta
    meta = read_meta(root)
    meta.update(_json_safe(fields))
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(meta, indent=2, default=str, allow_nan=False) + "\n")
    tmp.replace(path)
    return meta


def _json_safe(value: Any) -> Any:
    """NaN/inf become null so meta.json stays strict JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: _json_safe(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(item) for item in value]
    return value


def now_iso() -> str:
    """Current UTC time, ISO 8601."""
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def find_runs(roots: Iterable[Path | str]) -> list[Path]:
    """Every finished run directory (one holding ``done``) under the given roots, sorted."""
    runs = set()
    for root in roots:
        root = Path(root)
        if is_done(root):
            runs.add(root)
        runs.update(marker.parent for marker in root.rglob("done") if marker.is_file())
    return sorted(runs)


def extra_evaluations(root: Path | str) -> list[str]:
    """Policies of the run's extra evaluations (``eval_<policy>/trials.csv``), sorted.

    ``eval_at_<steps>*/`` (evaluations before a run was extended) are not among them."""
    found = []
    for trials in Path(root).glob("eval_*/trials.csv"):
        name = trials.parent.name
        if not name.startswith("eval_at_"):
            found.append(name[len("eval_"):])
    return sorted(found)


def load_trials(root: Path | str, policy: Optional[str] = None) -> pd.DataFrame:
    """``eval/trials.csv`` of one run, or ``eval_<policy>/trials.csv`` of an extra evaluation."""
    return pd.read_csv(RunPaths(Path(root)).eval_dir(policy) / "trials.csv")


def load_progress(root: Path | str) -> pd.DataFrame:
    """``train/progress.csv`` (one row per PPO rollout) of one run."""
    return pd.read_csv(RunPaths(Path(root)).progress)


def load_monitor(root: Path | str) -> pd.DataFrame:
    """``train/monitor.csv`` (one row per training episode) of one run."""
    return pd.read_csv(RunPaths(Path(root)).monitor)


def summarize_trials(trials: pd.DataFrame) -> dict[str, float]:
    """Thesis-style row: mean final pose [m], mean goal time [s] (NaN if none), success rate."""
    reached = trials["reached_goal"].astype(bool)
    return {
        "mean_final_x_m": float(trials["final_x_m"].mean()),
        "mean_goal_time_s": float(trials.loc[reached, "goal_time_s"].mean()) if reached.any() else float("nan"),
        "success_rate": float(reached.mean()),
        "trials": int(len(trials)),
    }


def read_config(root: Path | str) -> dict[str, Any]:
    """The run's resolved ``config.yaml`` as a plain nested dict ({} when absent); no validation."""
    import yaml  # PyYAML, installed with omegaconf; kept local so writers do not need it

    path = RunPaths(Path(root)).config
    return (yaml.safe_load(path.read_text()) or {}) if path.exists() else {}


def load_trace(root: Path | str, policy: Optional[str] = None) -> pd.DataFrame:
    """``eval/trace.csv`` (one row per control step of one recorded trial) of one run, or of
    its extra evaluation ``eval_<policy>/``."""
    return pd.read_csv(RunPaths(Path(root)).eval_dir(policy) / "trace.csv")
