"""A VAE run's files (Table 3.2, Figures 3.3 / 3.4): not in ``gaitlab.runs.RunPaths``, read here."""

from __future__ import annotations

import json
from typing import Any

import pandas as pd

from analysis.collect import Run


def vae_losses(run: Run) -> pd.DataFrame:
    """``losses.csv`` of a VAE run (one row per epoch)."""
    return pd.read_csv(run.root / "losses.csv")


def vae_metrics(run: Run) -> dict[str, Any]:
    """``metrics.json`` of a VAE run ({} when absent)."""
    path = run.root / "metrics.json"
    return json.loads(path.read_text()) if path.exists() else {}


def vae_probe(run: Run) -> dict[str, Any]:
    """The latent probe of a VAE run's encoder (``probe-<data dir>.json``, written by
    ``task=probe vae.checkpoint=<run>/encoder.pt``; the first by name when there are several),
    or {} when none was run."""
    found = sorted(run.root.glob("probe-*.json"))
    return json.loads(found[0].read_text()) if found else {}
