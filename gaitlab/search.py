"""``task=search``: one trial of a hyperparameter search, scored over several seeds.

Under ``--multirun hparams_search=<name>`` the Optuna sweeper draws a setting and this task
trains and evaluates it on every seed of ``search.seeds`` (one run directory each, resumable),
then returns the ``search.quantile`` over seeds of their mean final x: a setting only scores
well if it walks on most seeds, not on one. After each seed the score so far is reported to the
study (``search.storage``), and a trial its pruner stops ends there with the score of the seeds
it trained; ``search.json`` records which.
"""

from __future__ import annotations

import dataclasses
import json
import logging
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np
from hydra.experimental.callback import Callback

from gaitlab.config import Config, SearchConfig
from gaitlab.learn.pipeline import train_and_evaluate
from gaitlab.runs import is_done, read_meta

log = logging.getLogger(__name__)
SCORE_KEY = "mean_final_x_m"
PRUNER_STARTUP_TRIALS = 4  # completed trials before a trial below their median, seed for seed, is stopped


def seed_config(cfg: Config, seed: int) -> Config:
    """The training config of one search seed: ``search.physics_steps`` as whole PPO rollouts of
    policy steps (at least one), a deterministic evaluation on ``search.episodes`` trials."""
    decisions = cfg.search.physics_steps // cfg.control.action_repeat
    rollouts = max(decisions // cfg.ppo.n_steps, 1)
    return dataclasses.replace(
        cfg, seed=seed, task="train",
        train=dataclasses.replace(cfg.train, total_timesteps=rollouts * cfg.ppo.n_steps),
        eval=dataclasses.replace(cfg.eval, episodes=cfg.search.episodes, deterministic=True, extra_policies=[]),
    )


def objective(scores: Sequence[float], quantile: float) -> float:
    """The ``quantile`` of the per-seed scores (linear interpolation, numpy's default)."""
    return float(np.quantile(np.asarray(scores, dtype=np.float64), quantile))


def study_trial(search: SearchConfig, overrides: Sequence[str]) -> Optional[Any]:
    """The running Optuna trial whose parameters are among this job's ``overrides``, or None
    without a study (``search.storage`` null) or outside one."""
    if not (search.storage and search.study_name):
        return None
    import optuna

    pruner = optuna.pruners.MedianPruner(n_startup_trials=PRUNER_STARTUP_TRIALS)
    study = optuna.load_study(study_name=search.study_name, storage=search.storage, pruner=pruner)
    asked = set(overrides)
    for frozen in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
        if frozen.params and {f"{name}={value}" for name, value in frozen.params.items()} <= asked:
            return optuna.trial.Trial(study, frozen._trial_id)
    log.warning(f"no running trial of study {search.study_name!r} matches this job's overrides; not pruning")
    return None


def _seed_score(cfg: Config, root: Path) -> float:
    """The main evaluation's mean final x of the run in ``root``, trained first if not done."""
    if is_done(root):
        return float(read_meta(root)["evaluation"][SCORE_KEY])
    return float(next(iter(train_and_evaluate(cfg, root).values()))[SCORE_KEY])


def run_search_trial(cfg: Config, root: Path, overrides: Sequence[str] = ()) -> float:
    """Train and evaluate ``cfg`` on every search seed under ``root``; returns the trial's score."""
    trial = study_trial(cfg.search, overrides)
    scores: dict[int, float] = {}
    pruned = False
    for step, seed in enumerate(cfg.search.seeds):
        scores[seed] = _seed_score(seed_config(cfg, seed), root / f"seed={seed}")
        value = objective(list(scores.values()), cfg.search.quantile)
        log.info(f"search: seed {seed} scored {scores[seed]:.2f} m; the trial's score so far {value:.2f} m")
        if trial is not None and step + 1 < len(cfg.search.seeds):
            trial.report(value, step)
            pruned = trial.should_prune()
        _write_record(root, cfg.search, scores, value, pruned)
        if pruned:
            log.info(f"search: pruned after {len(scores)} of {len(cfg.search.seeds)} seeds")
            break
    return value


def _write_record(root: Path, search: SearchConfig, scores: dict[int, float], value: float, pruned: bool) -> None:
    root.mkdir(parents=True, exist_ok=True)
    record = {"score": value, "quantile": search.quantile, "score_key": SCORE_KEY,
              "seed_scores": {str(seed): score for seed, score in scores.items()},
              "seeds_planned": list(search.seeds), "pruned": pruned}
    (root / "search.json").write_text(json.dumps(record, indent=2) + "\n")


class ResumeStudy(Callback):
    """Hydra callback of a search sweep: creates the study's folder, and re-queues the trials a
    killed sweep left running (marked failed, their parameters enqueued), so the next batch trains
    them again and their run directories resume from their checkpoints."""

    def __init__(self, storage: str, study_name: str) -> None:
        self.storage, self.study_name = storage, study_name

    def on_multirun_start(self, config: Any, **kwargs: Any) -> None:
        import optuna

        prefix = "sqlite:///"
        if self.storage.startswith(prefix):
            Path(self.storage[len(prefix):]).parent.mkdir(parents=True, exist_ok=True)
        study = optuna.create_study(study_name=self.study_name, storage=self.storage, load_if_exists=True,
                                    direction="maximize")
        requeue_stopped_trials(study)


def requeue_stopped_trials(study: Any) -> list[dict[str, Any]]:
    """Mark the trials a stopped sweep left running as failed and queue their settings again,
    once each, unless a finished or queued trial already holds that setting; returns those queued."""
    import optuna

    states = optuna.trial.TrialState
    held = [t.params for t in study.get_trials(deepcopy=False, states=(states.COMPLETE, states.PRUNED))]
    held += [t.system_attrs.get("fixed_params", t.params)  # a queued trial's setting, before it runs
             for t in study.get_trials(deepcopy=False, states=(states.WAITING,))]
    queued = []
    for frozen in study.get_trials(deepcopy=False, states=(states.RUNNING,)):
        study._storage.set_trial_state(frozen._trial_id, states.FAIL)
        if frozen.params in held:
            continue
        study.enqueue_trial(frozen.params)
        held.append(frozen.params)
        queued.append(frozen.params)
        log.info(f"search: trial {frozen.number} was left running by a stopped sweep; queued again")
    return queued
