"""Hydra entry point: validate the config, seed, dispatch ``task``."""

from __future__ import annotations

import dataclasses
import json
import logging
import sys
from pathlib import Path
from typing import Optional

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from gaitlab.config import CONF_DIR, Config, ConfigError, register_configs, to_config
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
    from gaitlab.learn.train import wants_more_steps
    from gaitlab.runs import is_done

    root = resolve_run_dir(cfg)
    if in_sweep() and is_done(root) and not cfg.overwrite and not wants_more_steps(cfg, root):
        log.info(f"skipping finished run {root} (add overwrite=true to redo it)")
        return {}
    return next(iter(train_and_evaluate(cfg, root).values()))


def _mark_evaluated(root: Path) -> None:
    """A run whose training finished but whose own evaluation did not (a crash, a kill) is
    complete once ``task=evaluate`` has given it every policy: mark it done for analysis."""
    from gaitlab.runs import mark_done, update_meta

    update_meta(root, status="finished")
    mark_done(root)
    log.info(f"{root}: training and evaluation complete, marked done")


def _own_evaluation_differences(cfg: Config, root: Path) -> list[str]:
    """``eval.*`` keys (process count aside) where this command differs from the run's own
    evaluation settings in its config.yaml."""
    from gaitlab.learn.policy import load_run_config

    own, asked = dataclasses.asdict(load_run_config(root).eval), dataclasses.asdict(cfg.eval)
    return [f"eval.{key}={asked[key]!r} (the run's: {own[key]!r})"
            for key in sorted(own) if key != "n_workers" and asked.get(key) != own[key]]


def _command_line_eval_keys() -> set[str]:
    """The ``eval.*`` keys this command sets on its command line (none outside a Hydra app)."""
    if not HydraConfig.initialized():
        return set()
    keys = (override.split("=", 1)[0].lstrip("+~") for override in HydraConfig.get().overrides.task)
    return {key.split(".", 2)[1] for key in keys if key.startswith("eval.")}


def run_evaluate(cfg: Config) -> dict[str, float]:
    """Evaluate an existing run with this command's ``eval.*`` settings: the policies it lacks
    (all of them with ``overwrite=true``), into the run directory or ``eval.out_dir``. A run
    whose own evaluation was cut short (status ``trained``) takes every ``eval.*`` key the
    command line leaves unset from its config.yaml, so ``task=evaluate run_dir=...`` completes it."""
    from gaitlab.learn.evaluate import (
        evaluate, evaluation_policies, format_summary, load_run_config, perturbation_settings, resolve_model_choice,
        trials_summary,
    )
    from gaitlab.runs import RunPaths, provenance, read_meta, update_meta
    import pandas as pd

    root = resolve_run_dir(cfg)
    own = load_run_config(root)
    if not cfg.eval.out_dir and cfg.eval.tag is None and read_meta(root).get("status") == "trained":
        asked = _command_line_eval_keys()
        cfg = dataclasses.replace(cfg, eval=dataclasses.replace(
            own.eval, **{key: getattr(cfg.eval, key) for key in asked}))
    run_cfg = dataclasses.replace(own, eval=cfg.eval, run_dir=str(root))
    out_root = Path(cfg.eval.out_dir) if cfg.eval.out_dir else None
    if cfg.eval.tag is not None and out_root is None:  # a robustness evaluation kept with the run
        out_root = RunPaths(root).robustness(cfg.eval.tag)
    summary_file = out_root / "evaluation.json" if out_root else None
    if summary_file is not None:
        recorded = json.loads(summary_file.read_text()) if summary_file.exists() else {}
    else:
        recorded = read_meta(root)
    paths = RunPaths(out_root or root)
    policies = evaluation_policies(run_cfg)
    previous = recorded.get("evaluation") or {}
    held = previous.get("policy") or ("stochastic" if previous.get("deterministic") is False else "deterministic")
    if paths.trials.exists() and held != policies[0] and not cfg.overwrite:
        raise ConfigError(
            f"run_dir: {paths.root}/eval holds the {held} evaluation; add overwrite=true to replace it with the "
            f"{policies[0]} one, or keep it and list {policies[0]} in eval.extra_policies"
        )
    trials_of = {p: paths.eval_dir(None if i == 0 else p) / "trials.csv" for i, p in enumerate(policies)}
    done = [p for p in policies if trials_of[p].exists()]
    unfinished = out_root is None and recorded.get("status") == "trained"  # trained, evaluation cut short
    if unfinished and (differences := _own_evaluation_differences(cfg, root)):
        log.warning(f"{root}: training finished but its own evaluation did not; this command's settings differ from "
                    f"the run's ({'; '.join(differences)}), so the run stays unmarked. Rerun task=evaluate without "
                    f"these eval.* overrides to complete it")
        unfinished = False
    kept: dict[str, dict] = {}  # the evaluations this command keeps, with their summaries
    if not cfg.overwrite:
        model_choice = resolve_model_choice(root, run_cfg.eval.model)
        for policy in done:  # an evaluation that died after some policies left their trials without summaries
            kept[policy] = (recorded.get("evaluations") or {}).get(policy) or trials_summary(
                pd.read_csv(trials_of[policy]), root, policy, model_choice, run_cfg.eval.normalizer)
    if done and not cfg.overwrite:
        if len(done) == len(policies) and unfinished:
            update_meta(root, evaluation=kept[policies[0]], evaluations={**(recorded.get("evaluations") or {}), **kept})
            _mark_evaluated(root)
            return kept[policies[0]]
        if len(done) == len(policies):
            raise ConfigError(
                f"run_dir: {paths.root} already has the evaluations {', '.join(done)}; add overwrite=true to replace "
                f"them, or name another policy in eval.extra_policies"
            )
        log.info(f"keeping the existing evaluations {', '.join(done)} (overwrite=true redoes them)")
    summaries = evaluate(run_cfg, root, skip=() if cfg.overwrite else tuple(done), out_root=out_root)
    merged = {**(recorded.get("evaluations") or {}), **kept, **summaries}
    main = merged.get(policies[0]) or next(iter(summaries.values()))
    if summary_file is not None:
        summary_file.parent.mkdir(parents=True, exist_ok=True)
        made_by = {key: value for key, value in provenance().items() if key in ("git_commit", "git_dirty", "command")}
        summary_file.write_text(json.dumps({"run_dir": str(root), "tag": cfg.eval.tag, **made_by,
                                            "settings": perturbation_settings(run_cfg),
                                            "evaluation": main, "evaluations": merged},
                                           indent=2, default=str) + "\n")
    else:
        update_meta(root, evaluation=main, evaluations=merged)
        if unfinished and all(p in merged for p in policies):
            _mark_evaluated(root)
    for one in summaries.values():
        log.info(f"{run_cfg.env.name}-{run_cfg.method.name} seed={run_cfg.seed}: {format_summary(one)}")
    if out_root is not None:
        log.info(f"evaluation written to {out_root}")
    return main


def run_task(cfg: Config) -> Optional[float]:
    """Run ``cfg.task``. Train and evaluate log their summaries (console and the run's
    ``gaitlab.log``); ``search`` returns its score (the Optuna sweeper's objective); the other
    tasks print one JSON result to stdout for scripts."""
    if cfg.task == "train":
        run_train(cfg)
    elif cfg.task == "evaluate":
        run_evaluate(cfg)
    elif cfg.task == "rollout":
        from gaitlab.rollout import run_rollout

        print(json.dumps(run_rollout(cfg)))
    elif cfg.task == "bench":
        from gaitlab.bench import run_bench

        run_bench(cfg)
    elif cfg.task == "collect":  # vision (issue 4)
        from gaitlab.vision.collect import collect

        print(json.dumps(collect(cfg)))
    elif cfg.task == "probe":  # issue 11: does the latent carry the terrain?
        from gaitlab.vision.probe import run_probe

        print(json.dumps(run_probe(cfg), indent=2))
    elif cfg.task == "video":
        from gaitlab.video import run_video

        print(json.dumps(run_video(cfg)))
    elif cfg.task == "fork":
        from gaitlab.fork import fork_run

        print(json.dumps(fork_run(cfg, resolve_run_dir(cfg))))
    elif cfg.task == "search":
        from gaitlab.search import run_search_trial

        overrides = HydraConfig.get().overrides.task if HydraConfig.initialized() else ()
        return run_search_trial(cfg, resolve_run_dir(cfg), overrides)
    elif cfg.task == "vae":  # vision (issue 4)
        from gaitlab.vision.train import train_vae

        print(json.dumps(train_vae(cfg)))
    else:
        raise ConfigError(f"task: task={cfg.task!r} is not available in this version; use train, evaluate, rollout or bench")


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
    from gaitlab.runs import code_state

    code_state()  # the commit this process loaded, before a sweep's later jobs could see a newer one
    register_configs()
    _hydra_main()
