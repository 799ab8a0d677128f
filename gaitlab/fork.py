"""``task=fork``: copy a finished run into a new run directory, to train the copy further.

A longer budget on the copy (``train.total_timesteps``) extends it from its final model while
the source stays as it is, so both budgets remain in the tables. Checkpoints are not copied
(the extension starts from ``model.zip``); ``meta.json``'s ``copied_from`` records the source,
its timesteps, the commit and why.

``fork.adopt=true`` files a run under another experiment whose training setup it already is
(e.g. an ablation row that is a table preset's run): the copy takes this command's config,
which must train exactly as the source's did (bookkeeping and ``eval.*`` aside), and none of the
source's evaluations; it is left ``trained``, for ``task=evaluate`` to evaluate with its own
``eval.*`` settings and mark done.
"""

from __future__ import annotations

import dataclasses
import logging
import shutil
from pathlib import Path

from gaitlab.config import Config, ConfigError, ForkConfig, to_yaml
from gaitlab.runs.lifecycle import config_differences
from gaitlab.runs import RunPaths, is_done, provenance, read_meta, update_meta

log = logging.getLogger(__name__)

NOT_COPIED = ("checkpoints", ".hydra")  # the copy's own .hydra/fork/ records this command
NOT_ADOPTED = ("eval", "eval_*", "done")  # an adopted copy is evaluated again, with its own settings
# keys an adopted copy may differ in from its source: which sweep it is filed under, and how forked
ADOPTABLE_DIFFERENCES = ("experiment_name", "variant", "fork")


def adoption_differences(source: Path, cfg: Config) -> list[str]:
    """Training keys in which ``cfg`` differs from the run in ``source`` (see ADOPTABLE_DIFFERENCES)."""
    return [d for d in config_differences(RunPaths(source).config.read_text(), cfg)
            if not any(d.startswith((f"{key}:", f"{key}.")) for key in ADOPTABLE_DIFFERENCES)]


def fork_run(cfg: Config, dest: Path) -> dict:
    """Copy the finished run ``cfg.fork.source`` to ``dest``; returns the copy's ``copied_from``."""
    if not cfg.fork.source:
        raise ConfigError("fork.source: name the finished run to copy, e.g. fork.source='multirun/table_4_7/slope-cpg_mod/seed=0'")
    if not cfg.fork.why:
        raise ConfigError("fork.why: say why the copy is made (it is kept in the copy's meta.json), e.g. fork.why='the 10^7 budget'")
    source = Path(cfg.fork.source)
    if not is_done(source):
        raise ConfigError(f"fork.source: {source} is not a finished run (no done marker); finish or evaluate it first")
    if source.resolve() == dest.resolve():
        raise ConfigError("run_dir: the copy needs a directory of its own, not fork.source")
    if RunPaths(dest).meta.exists() or RunPaths(dest).config.exists():
        raise ConfigError(f"run_dir: {dest} already holds a run; choose another directory for the copy")
    if cfg.fork.adopt and (differences := adoption_differences(source, cfg)):
        raise ConfigError(f"fork.adopt: this command trains differently from {source} ({'; '.join(differences)}); "
                          f"adopt only files a run under a setup it already is, so pass the source's settings "
                          f"(or drop fork.adopt to copy it as it is)")
    skipped = (*NOT_COPIED, *NOT_ADOPTED) if cfg.fork.adopt else NOT_COPIED
    shutil.copytree(source, dest, ignore=shutil.ignore_patterns(*skipped), dirs_exist_ok=True)
    copied_from = {
        "run_dir": str(cfg.fork.source),
        "timesteps": read_meta(source).get("timesteps_done"),
        "at_commit": (provenance()["git_commit"] or "")[:7] or None,
        "why": cfg.fork.why,
    }
    if cfg.fork.adopt:
        copied_from["adopted"] = True
        RunPaths(dest).config.write_text(to_yaml(dataclasses.replace(cfg, task="train", fork=ForkConfig())))
        update_meta(dest, copied_from=copied_from, status="trained", evaluation=None, evaluations=None)
        log.info(f"adopted {source} as {dest} ({copied_from['timesteps']:,} timesteps, this command's config); "
                 f"task=evaluate run_dir={dest} evaluates it with its eval.* settings and marks it done")
        return copied_from
    update_meta(dest, copied_from=copied_from)
    log.info(f"copied {source} to {dest} ({copied_from['timesteps']:,} timesteps); raise train.total_timesteps "
             f"with run_dir={dest} to extend the copy")
    return copied_from


__all__ = ["adoption_differences", "fork_run"]
