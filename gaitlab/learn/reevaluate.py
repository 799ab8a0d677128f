"""``task=evaluate``: evaluate an existing run again, or complete one whose own evaluation was
cut short, keeping the evaluations it already holds and its ``meta.json`` books."""

from __future__ import annotations

import dataclasses
import json
import logging
from pathlib import Path

import pandas as pd

from gaitlab.config import Config, ConfigError
from gaitlab.learn.evaluate import evaluate, evaluation_policies, format_summary, perturbation_settings, trials_summary
from gaitlab.learn.policy import load_run_config, resolve_model_choice
from gaitlab.runs import RunPaths, mark_done, provenance, read_meta, update_meta

log = logging.getLogger(__name__)


def mark_evaluated(root: Path) -> None:
    """A run whose training finished but whose own evaluation did not (a crash, a kill) is
    complete once ``task=evaluate`` has given it every policy: mark it done for analysis."""
    update_meta(root, status="finished")
    mark_done(root)
    log.info(f"{root}: training and evaluation complete, marked done")


def own_evaluation_differences(cfg: Config, root: Path) -> list[str]:
    """``eval.*`` keys (process count aside) where this command differs from the run's own
    evaluation settings in its config.yaml."""
    own, asked = dataclasses.asdict(load_run_config(root).eval), dataclasses.asdict(cfg.eval)
    return [f"eval.{key}={asked[key]!r} (the run's: {own[key]!r})"
            for key in sorted(own) if key != "n_workers" and asked.get(key) != own[key]]


def evaluate_run(cfg: Config, root: Path, command_line_keys: set[str]) -> dict[str, float]:
    """Evaluate an existing run with this command's ``eval.*`` settings: the policies it lacks
    (all of them with ``overwrite=true``), into the run directory or ``eval.out_dir``. A run
    whose own evaluation was cut short (status ``trained``) takes every ``eval.*`` key the
    command line leaves unset (``command_line_keys``: the ones it sets) from its config.yaml, so
    ``task=evaluate run_dir=...`` completes it."""
    own = load_run_config(root)
    if not cfg.eval.out_dir and cfg.eval.tag is None and read_meta(root).get("status") == "trained":
        asked = command_line_keys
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
    if unfinished and (differences := own_evaluation_differences(cfg, root)):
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
            mark_evaluated(root)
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
            mark_evaluated(root)
    for one in summaries.values():
        log.info(f"{run_cfg.env.name}-{run_cfg.method.name} seed={run_cfg.seed}: {format_summary(one)}")
    if out_root is not None:
        log.info(f"evaluation written to {out_root}")
    return main
