"""``task=fork``: copy a finished run into a new run directory, to train the copy further.

A longer budget on the copy (``train.total_timesteps``) extends it from its final model while
the source stays as it is, so both budgets remain in the tables. Checkpoints are not copied
(the extension starts from ``model.zip``); ``meta.json``'s ``copied_from`` records the source,
its timesteps, the commit and why.
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

from gaitlab.config import Config, ConfigError
from gaitlab.runs import RunPaths, is_done, provenance, read_meta, update_meta

log = logging.getLogger(__name__)

NOT_COPIED = ("checkpoints", ".hydra")  # the copy's own .hydra/fork/ records this command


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
    shutil.copytree(source, dest, ignore=shutil.ignore_patterns(*NOT_COPIED), dirs_exist_ok=True)
    copied_from = {
        "run_dir": str(cfg.fork.source),
        "timesteps": read_meta(source).get("timesteps_done"),
        "at_commit": (provenance()["git_commit"] or "")[:7] or None,
        "why": cfg.fork.why,
    }
    update_meta(dest, copied_from=copied_from)
    log.info(f"copied {source} to {dest} ({copied_from['timesteps']:,} timesteps); raise train.total_timesteps "
             f"with run_dir={dest} to extend the copy")
    return copied_from


__all__ = ["fork_run"]
