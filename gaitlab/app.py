"""Hydra entry point: validate the config, seed, dispatch ``task``."""

from __future__ import annotations

import json
import logging
import sys
from pathlib import Path
from typing import Callable, Optional

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from gaitlab.config import CONF_DIR, Config, ConfigError, register_configs, to_config
from gaitlab.runs import code_state, is_done
from gaitlab.runs.lifecycle import wants_more_steps
from gaitlab.workers import WorkerError

log = logging.getLogger(__name__)


def in_sweep() -> bool:
    """Whether this process runs one job of a Hydra ``--multirun``."""
    return HydraConfig.initialized() and HydraConfig.get().mode == RunMode.MULTIRUN


def resolve_run_dir(cfg: Config) -> Path:
    """The run directory: Hydra's job dir in a sweep, else ``run_dir``."""
    if in_sweep():
        return Path(HydraConfig.get().runtime.output_dir)
    if not cfg.run_dir:
        raise ConfigError("run_dir: needs a directory (e.g. run_dir=outputs/plain-cpg/seed=0)")
    return Path(cfg.run_dir)


def run_train(cfg: Config) -> dict[str, float]:
    """Train (or resume) one run, evaluate it, mark it done; returns the evaluation summary."""
    from gaitlab.learn.pipeline import train_and_evaluate

    root = resolve_run_dir(cfg)
    if in_sweep() and is_done(root) and not cfg.overwrite and not wants_more_steps(cfg, root):
        log.info(f"skipping finished run {root} (add overwrite=true to redo it)")
        return {}
    return next(iter(train_and_evaluate(cfg, root).values()))


def _command_line_eval_keys() -> set[str]:
    """The ``eval.*`` keys this command sets on its command line (none outside a Hydra app)."""
    if not HydraConfig.initialized():
        return set()
    keys = (override.split("=", 1)[0].lstrip("+~") for override in HydraConfig.get().overrides.task)
    return {key.split(".", 2)[1] for key in keys if key.startswith("eval.")}


def run_evaluate(cfg: Config) -> dict[str, float]:
    """``task=evaluate`` on ``run_dir`` (see :func:`gaitlab.learn.reevaluate.evaluate_run`)."""
    from gaitlab.learn.reevaluate import evaluate_run

    return evaluate_run(cfg, resolve_run_dir(cfg), _command_line_eval_keys())


def _print_json(result: object, indent: Optional[int] = None) -> None:
    print(json.dumps(result, indent=indent))


def _rollout(cfg: Config) -> None:
    from gaitlab.rollout import run_rollout

    _print_json(run_rollout(cfg))


def _bench(cfg: Config) -> None:
    from gaitlab.bench import run_bench

    run_bench(cfg)


def _collect(cfg: Config) -> None:
    from gaitlab.vision.collect import collect

    _print_json(collect(cfg))


def _probe(cfg: Config) -> None:
    from gaitlab.vision.probe import run_probe

    _print_json(run_probe(cfg), indent=2)


def _video(cfg: Config) -> None:
    from gaitlab.video import run_video

    _print_json(run_video(cfg))


def _fork(cfg: Config) -> None:
    from gaitlab.fork import fork_run

    _print_json(fork_run(cfg, resolve_run_dir(cfg)))


def _search(cfg: Config) -> float:
    from gaitlab.search import run_search_trial

    overrides = HydraConfig.get().overrides.task if HydraConfig.initialized() else ()
    return run_search_trial(cfg, resolve_run_dir(cfg), overrides)


def _vae(cfg: Config) -> None:
    from gaitlab.vision.train import train_vae

    _print_json(train_vae(cfg))


# One entry per ``task=``: what runs it. Each imports its module when called, so that a task
# loads only what it needs (torch, the simulator) and ``--help`` stays quick.
TASK_RUNNERS: dict[str, Callable[[Config], object]] = {
    "train": run_train, "evaluate": run_evaluate, "rollout": _rollout, "bench": _bench, "collect": _collect,
    "probe": _probe, "video": _video, "fork": _fork, "search": _search, "vae": _vae,
}


def run_task(cfg: Config) -> Optional[float]:
    """Run ``cfg.task``. Train and evaluate log their summaries (console and the run's
    ``gaitlab.log``); ``search`` returns its score (the Optuna sweeper's objective); the other
    tasks print one JSON result to stdout for scripts."""
    runner = TASK_RUNNERS.get(cfg.task)
    if runner is None:
        raise ConfigError(f"task: unknown task {cfg.task!r}; choose one of {', '.join(TASK_RUNNERS)}")
    result = runner(cfg)
    return result if cfg.task == "search" else None


@hydra.main(version_base="1.3", config_path=str(CONF_DIR), config_name="config")
def _hydra_main(dict_cfg: DictConfig) -> Optional[float]:
    try:
        cfg = to_config(dict_cfg)
        return run_task(cfg)
    except ConfigError as error:
        report_error(f"gaitlab: config error: {error}")
        sys.exit(2)
    except WorkerError as error:
        report_error(f"gaitlab: {error}")
        sys.exit(1)


def report_error(message: str) -> None:
    """``message`` on stderr and in the job's log files (a run's ``gaitlab.log``), without a traceback."""
    print(message, file=sys.stderr)
    record = log.makeRecord(log.name, logging.ERROR, __file__, 0, message, None, None)
    for handler in logging.getLogger().handlers:
        if isinstance(handler, logging.FileHandler):
            handler.handle(record)


def main() -> None:
    """Console entry (``gaitlab`` / ``python -m gaitlab``)."""
    code_state()  # the commit this process loaded, before a sweep's later jobs could see a newer one
    register_configs()
    _hydra_main()
