"""A run directory's lifecycle: preparing it, resuming, extending, the config it may resume
under, and the segments of timesteps each process trained (``meta.json``'s ``segments``).

Re-running the same command on an unfinished run continues from its newest checkpoint to the
same total; a finished run is refused unless ``overwrite=true`` (deleted and trained again) or
its budget grew (extended from its final model).
"""

from __future__ import annotations

import csv
import logging
import shutil
from pathlib import Path
from typing import Optional

from omegaconf import OmegaConf

from gaitlab.config import EVAL_POLICIES, EXECUTION_ONLY_KEYS, Config, ConfigError, complete_saved_config, flatten, to_config
from gaitlab.runs import RunPaths, is_done, latest_checkpoint, now_iso, read_meta, update_meta

log = logging.getLogger(__name__)

# Keys that may differ between the first launch of a run and its resumption.
# A budget may grow on resume (extending an unfinished run); everything that shapes learning must match.
# Training clips (train.video_*, drawn with video.*) only watch the policy.
RESUMABLE_DIFFERENCES = (
    "task", "overwrite", "run_dir", "eval", "rollout", "bench", "video", "search",
    "train.total_timesteps", "ppo.total_timesteps", *EXECUTION_ONLY_KEYS,
)


RUN_FILES = ("config.yaml", "meta.json", "train", "tb", "checkpoints", "model.zip", "vecnormalize.pkl",
             "best_model.zip", "best_vecnormalize.pkl", "eval", "video", "done")


def total_timesteps(cfg: Config) -> int:
    """Training budget: ``train.total_timesteps`` or the table's ``ppo.total_timesteps``."""
    return cfg.train.total_timesteps or cfg.ppo.total_timesteps


def config_differences(saved_yaml: str, cfg: Config) -> list[str]:
    """Keys (outside RESUMABLE_DIFFERENCES) whose values differ between a saved and a new config."""
    completed = complete_saved_config(OmegaConf.to_container(OmegaConf.create(saved_yaml), resolve=False))
    saved = to_config(OmegaConf.merge(OmegaConf.structured(Config), completed))
    old, new = flatten(saved), flatten(cfg)
    differing = []
    for key in sorted(set(old) | set(new)):
        if any(key == skip or key.startswith(skip + ".") for skip in RESUMABLE_DIFFERENCES):
            continue
        if old.get(key) != new.get(key):
            differing.append(f"{key}: {old.get(key)!r} -> {new.get(key)!r}")
    return differing


def refuse_if_config_differs(paths: RunPaths, cfg: Config, what: str) -> None:
    differences = config_differences(paths.config.read_text(), cfg)
    if differences:
        raise ConfigError(
            f"run_dir: {paths.root} holds {what} with a different config ("
            + "; ".join(differences)
            + "); rerun with the same settings, pick another run_dir=, or add overwrite=true"
        )


def wants_more_steps(cfg: Config, root: Path) -> bool:
    """Whether ``cfg``'s budget exceeds the timesteps the run in ``root`` has done."""
    return total_timesteps(cfg) > int(read_meta(root).get("timesteps_done") or 0)


def extension_point(cfg: Config, paths: RunPaths) -> Optional[tuple[int, Path, Path]]:
    """For a finished run asked for a larger budget: its final model as the resume point."""
    if not wants_more_steps(cfg, paths.root) or not (paths.model.exists() and paths.vecnormalize.exists()):
        return None
    done_steps = int(read_meta(paths.root)["timesteps_done"])
    refuse_if_config_differs(paths, cfg, "a finished run")
    return done_steps, paths.model, paths.vecnormalize


def prepare_run_dir(cfg: Config, root: Path) -> Optional[tuple[int, Path, Path]]:
    """Check the run dir before any long work; returns the checkpoint to resume from, if any.

    A finished run is refused, unless ``overwrite=true`` (deleted and retrained) or the
    budget grew (extended from its final model; its old evaluation moves to
    ``eval_at_<steps>/``).
    """
    paths = RunPaths(root)
    if is_done(root) and not cfg.overwrite:
        extension = extension_point(cfg, paths)
        if extension is None:
            raise ConfigError(
                f"run_dir: {root} already holds a finished run; evaluate it with task=evaluate "
                f"run_dir={root}, raise train.total_timesteps to extend it, or add overwrite=true "
                f"to delete it and train again"
            )
        steps = extension[0]
        for policy in (None, *EVAL_POLICIES):
            if paths.eval_dir(policy).is_dir():
                suffix = "" if policy is None else f"_{policy}"
                paths.eval_dir(policy).rename(root / f"eval_at_{steps}{suffix}")
        paths.done.unlink()
        update_meta(root, status="extending", extended_from=steps)
        log.info(f"extending finished run {root} from {steps:,} to {total_timesteps(cfg):,} timesteps")
        truncate_logs(paths, steps)
        return extension
    if is_done(root):
        for name in (*RUN_FILES, *(f"eval_{policy}" for policy in EVAL_POLICIES)):
            target = root / name
            if target.is_dir():
                shutil.rmtree(target)
            elif target.exists():
                target.unlink()
    checkpoint = latest_checkpoint(root)
    extended_from = read_meta(root).get("extended_from")
    if extended_from is not None and (checkpoint is None or checkpoint[0] < extended_from) and paths.model.exists():
        # an extension that died before its first checkpoint restarts from the final model it
        # extends, not from scratch nor from an older checkpoint of the first budget
        checkpoint = (int(extended_from), paths.model, paths.vecnormalize)
    meta = read_meta(root)
    if meta.get("status") == "trained" and paths.model.exists() and paths.vecnormalize.exists():
        final = int(meta.get("timesteps_done") or 0)
        if final and (checkpoint is None or checkpoint[0] < final):
            # training finished (an adopted copy, task=fork fork.adopt=true, keeps no checkpoints): its final
            # model is where a larger budget resumes, and nothing of the run is thrown away
            checkpoint = (final, paths.model, paths.vecnormalize)
    if (checkpoint is not None or paths.model.exists()) and paths.config.exists():
        refuse_if_config_differs(paths, cfg, "an unfinished run")
    if checkpoint is None:
        # Nothing to resume: logs of an attempt that died before its first checkpoint go.
        for name in ("train", "tb", "eval", *(f"eval_{policy}" for policy in EVAL_POLICIES)):
            if (root / name).is_dir():
                shutil.rmtree(root / name)
        for path in (paths.best_model, paths.best_vecnormalize):
            path.unlink(missing_ok=True)
    else:
        truncate_logs(paths, checkpoint[0])
        note_best_model_past_checkpoint(paths, checkpoint[0])
    return checkpoint


def note_best_model_past_checkpoint(paths: RunPaths, steps: int) -> None:
    """A best model saved after the checkpoint a run resumes from was trained in steps whose logs were
    just dropped: it is kept (a policy of this run), and meta.json's best_model records the checkpoint."""
    best = read_meta(paths.root).get("best_model") or {}
    if not paths.best_model.exists() or int(best.get("timesteps") or 0) <= steps:
        return
    update_meta(paths.root, best_model={**best, "after_resumed_checkpoint": steps})
    log.warning(f"best_model.zip ({int(best['timesteps']):,} timesteps) comes from the killed process's steps past "
                f"the checkpoint at {steps:,}; it is kept, and stays the bar a resumed best model must beat")


def truncate_logs(paths: RunPaths, steps: int) -> None:
    """Drop log rows written after the checkpoint at ``steps`` (they will be written again)."""
    for path, column in ((paths.progress, "time/total_timesteps"), (paths.monitor, "timesteps")):
        if not path.exists() or path.stat().st_size == 0:
            continue
        with path.open(newline="") as handle:
            rows = list(csv.reader(handle))
        header, body = rows[0], rows[1:]
        index = header.index(column)
        kept = [row for row in body if row[index] == "" or int(float(row[index])) <= steps]
        if len(kept) != len(body):
            with path.open("w", newline="") as handle:
                csv.writer(handle).writerows([header, *kept])


def record_segment(paths: RunPaths, from_steps: int, to_steps: int) -> None:
    """Append this process's span of timesteps and its code version to meta.json's segments."""
    meta = read_meta(paths.root)
    segment = segment_entry(meta, from_steps, to_steps)
    update_meta(paths.root, segments=[*meta.get("segments", []), segment], open_segment=None)


def segment_entry(meta: dict, from_steps: int, to_steps: int) -> dict:
    """One span of timesteps with the code version (meta.json's provenance) that trained it."""
    return {"from_timesteps": from_steps, "to_timesteps": to_steps, "git_commit": meta.get("git_commit"),
            "git_dirty": meta.get("git_dirty"), "ended": now_iso()}


def note_open_segment(paths: RunPaths, from_steps: int, checkpoint_steps: int, train_seconds: float) -> None:
    """After each checkpoint: this process's span so far and the training time up to it, so a
    process that dies without recording its stop (SIGKILL, a lost machine) leaves both behind."""
    segment = segment_entry(read_meta(paths.root), from_steps, checkpoint_steps)
    update_meta(paths.root, open_segment=segment, train_seconds=round(train_seconds, 1))


def close_killed_segment(paths: RunPaths, resume_steps: int) -> dict:
    """On resume: a span left open by a process that died is closed at the checkpoint resumed
    from and marked ``killed``; returns the updated meta.json content."""
    meta = read_meta(paths.root)
    segment = meta.get("open_segment")
    if not segment:
        return meta
    segment = {**segment, "to_timesteps": resume_steps, "killed": True}
    log.warning(f"the process that trained {segment['from_timesteps']:,}-{resume_steps:,} timesteps "
                f"(at {str(segment['git_commit'])[:7]}) died without recording its stop; resuming from its last checkpoint")
    return update_meta(paths.root, segments=[*meta.get("segments", []), segment], open_segment=None)
