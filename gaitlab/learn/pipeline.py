"""Train a run, evaluate every policy it asks for, and mark it done: ``task=train``'s whole job."""

from __future__ import annotations

import dataclasses
import logging
from pathlib import Path
from typing import Any

from gaitlab.config import Config
from gaitlab.learn.evaluate import evaluate, format_summary
from gaitlab.learn.train import train
from gaitlab.runs import mark_done, update_meta

log = logging.getLogger(__name__)


def train_and_evaluate(cfg: Config, root: Path) -> dict[str, dict[str, Any]]:
    """Train (or resume) the run in ``root``, evaluate it, mark it done; returns the evaluation
    summaries, the main policy's first."""
    cfg = dataclasses.replace(cfg, run_dir=str(root))
    train(cfg, root)
    summaries = evaluate(cfg, root)
    update_meta(root, status="finished", evaluation=next(iter(summaries.values())), evaluations=summaries)
    mark_done(root)
    for one in summaries.values():
        log.info(f"{cfg.env.name}-{cfg.method.name} seed={cfg.seed}: {format_summary(one)}")
    log.info(f"run directory: {root}")
    return summaries
