"""Vision against blind: does seeing the path through the VAE latent buy distance or
success over the same policy trained blind?

A *blind* group (every run ``env.vision`` false) is set beside the *seeing* group of the same
table, method, algorithm, evaluation policy and model whose runs' comparable configs equal its
own but for ``env.vision`` (``experiment=vision_ablation`` against Table 4.7's PPO+CPG+mod, and
``vision_ablation_code_env`` against ``table_4_7_code_env``). Trial k of every evaluation of a
table walks the path generated from its trials.csv ``seed``, so the two sides' trials pair by
path: they are joined on that column, and a run pair whose seeds differ is left out with a message.

- seed by seed (one blind seed against one seeing seed): the paths on which the seeing policy's
  base ended farther along x (``final_x_m``), the ties, and the two-sided Wilcoxon signed-rank p
  of the paired final x (``scipy.stats.wilcoxon``; none when every pair ties);
- pooled: per path, the mean final x over each side's seeds, compared by the same test over the
  paths every run walked; the success rates pooled over seeds, compared by Fisher's exact test;
  and the seeds' own mean final x, compared by the exact Mann-Whitney test: the only one of the
  three whose samples are training seeds.

Each test compares the policies trained here, with their few training seeds; it is not a test
of vision in general.
"""

from __future__ import annotations

import math
import sys
from typing import Any, Optional, Sequence

import numpy as np
import pandas as pd
from scipy import stats

from analysis.studies.ablation import seeds_rank_p
from analysis.collect import Run
from analysis.grouping import Group, is_ablation, sweep_directory
from analysis.formatting import fmt, fmt_p, markdown_table, provenance, seeds_text
from analysis.labels import method_label

VISION_KEY = "env.vision"


def _config_without_vision(group: Group) -> dict[str, Any]:
    return {key: value for key, value in group.runs[0].flat.items() if key != VISION_KEY}


def _sees(group: Group) -> Optional[bool]:
    """True / False when every run of the group has vision on / off; None when they are mixed."""
    values = {bool(run.get(VISION_KEY, True)) for run in group.runs}
    return values.pop() if len(values) == 1 else None


def vision_pairs(groups: Sequence[Group]) -> list[tuple[Group, Group]]:
    """(blind, seeing) groups of one table that differ in ``env.vision`` alone, in the order given."""
    found = []
    for blind in groups:
        if _sees(blind) is not False:
            continue
        for seeing in groups:
            if (_sees(seeing) and (seeing.table, seeing.key, seeing.algo, seeing.policy, seeing.model)
                    == (blind.table, blind.key, blind.algo, blind.policy, blind.model)
                    and _config_without_vision(seeing) == _config_without_vision(blind)):
                found.append((blind, seeing))
    return found


def _final_x(run: Run) -> pd.Series:
    """The run's final x [m] per path (indexed by trials.csv's seed)."""
    trials = run.trials()
    if trials["seed"].duplicated().any():
        raise ValueError(f"{run.name}: trials.csv repeats a seed; its trials cannot be matched by path")
    return trials.set_index("seed")["final_x_m"].astype(float)


def wilcoxon_p(seeing: np.ndarray, blind: np.ndarray) -> float:
    """Two-sided Wilcoxon signed-rank p of paired samples; NaN when every pair ties."""
    if len(seeing) == 0 or np.all(seeing == blind):
        return math.nan
    return float(stats.wilcoxon(seeing, blind).pvalue)


def _listed(seed_means: pd.Series) -> str:
    return ", ".join(f"{value:.2f}" for value in seed_means)


def _compared(seeing: np.ndarray, blind: np.ndarray) -> dict[str, Any]:
    return {
        "paths": len(seeing), "blind_mean_final_x_m": float(np.mean(blind)) if len(blind) else math.nan,
        "seeing_mean_final_x_m": float(np.mean(seeing)) if len(seeing) else math.nan,
        "seeing_farther": int(np.sum(seeing > blind)), "ties": int(np.sum(seeing == blind)),
        "wilcoxon_p": wilcoxon_p(seeing, blind),
    }


def short_label(group: Group) -> str:
    """The method and where its runs come from: an ablation run's row (``variant``), else its sweep
    directory. Both sides of a pair differ in env.vision alone, which the long split label would spell
    out key by key."""
    sources = ", ".join(sorted({str(run.get("variant", "default")) if is_ablation(run) else sweep_directory(run)
                                for run in group.runs}))
    return f"{method_label(group.key, group.algo)} ({sources})"


def _header(blind: Group, seeing: Group) -> dict[str, Any]:
    return {"table": blind.table, "method": blind.key, "algo": blind.algo, "policy": blind.policy,
            "model": blind.model, "blind": short_label(blind), "seeing": short_label(seeing)}


def seed_rows(blind: Group, seeing: Group) -> list[dict[str, Any]]:
    """One row per (blind seed, seeing seed) whose trials walked the same paths."""
    rows = []
    for blind_run in blind.runs:
        blind_x = _final_x(blind_run)
        for seeing_run in seeing.runs:
            seeing_x = _final_x(seeing_run)
            if set(seeing_x.index) != set(blind_x.index):
                print(f"analysis: {blind_run.name} and {seeing_run.name} walked different paths (trials.csv seeds "
                      f"differ); not compared", file=sys.stderr)
                continue
            paired = pd.concat({"seeing": seeing_x, "blind": blind_x}, axis=1)
            row = _header(blind, seeing)
            row.update({"blind_seed": blind_run.seed, "seeing_seed": seeing_run.seed,
                        **_compared(paired["seeing"].to_numpy(), paired["blind"].to_numpy()),
                        "runs": f"{blind_run.name};{seeing_run.name}"})
            rows.append(row)
    return rows


def _successes(group: Group) -> tuple[int, int]:
    tables = [run.trials() for run in group.runs]
    return sum(int(t["reached_goal"].astype(bool).sum()) for t in tables), sum(len(t) for t in tables)


def _final_x_by_seed(group: Group) -> pd.DataFrame:
    """Final x [m] per path (rows, trials.csv's seed) and training seed (columns) of a group's runs."""
    return pd.concat({run.seed: _final_x(run) for run in group.runs}, axis=1)


def path_means(blind: Group, seeing: Group) -> pd.DataFrame:
    """Per path walked by every run of both groups: each side's mean final x over its seeds
    (columns ``blind`` and ``seeing``, indexed by the path's seed)."""
    blind_x, seeing_x = _final_x_by_seed(blind), _final_x_by_seed(seeing)
    shared = blind_x.dropna().index.intersection(seeing_x.dropna().index)
    unshared = len(blind_x.index.union(seeing_x.index)) - len(shared)
    if unshared:
        print(f"analysis: {short_label(blind)} vs {short_label(seeing)} ({blind.policy}): {unshared} path(s) not "
              f"walked by every run; compared on the {len(shared)} shared ones", file=sys.stderr)
    return pd.DataFrame({"blind": blind_x.loc[shared].mean(axis=1), "seeing": seeing_x.loc[shared].mean(axis=1)})


def pooled_row(blind: Group, seeing: Group) -> dict[str, Any]:
    """Both sides' seeds pooled: per-path mean final x, and success counts with Fisher's exact p."""
    means = path_means(blind, seeing)
    blind_x, seeing_x = _final_x_by_seed(blind).loc[means.index], _final_x_by_seed(seeing).loc[means.index]
    seeing_mean, blind_mean = means["seeing"].to_numpy(), means["blind"].to_numpy()
    (blind_ok, blind_n), (seeing_ok, seeing_n) = _successes(blind), _successes(seeing)
    fisher = stats.fisher_exact([[seeing_ok, seeing_n - seeing_ok], [blind_ok, blind_n - blind_ok]]).pvalue
    row = _header(blind, seeing)
    blind_seed_means, seeing_seed_means = blind_x.mean(), seeing_x.mean()
    row.update({"blind_seeds": seeds_text(blind.seeds), "seeing_seeds": seeds_text(seeing.seeds),
                **_compared(seeing_mean, blind_mean),
                "blind_seed_means_m": _listed(blind_seed_means), "seeing_seed_means_m": _listed(seeing_seed_means),
                "seed_mannwhitney_p": seeds_rank_p(seeing_seed_means.tolist(), blind_seed_means.tolist()),
                "blind_successes": blind_ok, "blind_trials": blind_n,
                "seeing_successes": seeing_ok, "seeing_trials": seeing_n, "fisher_p": float(fisher)})
    blind_source, seeing_source = provenance(blind), provenance(seeing)
    row["runs"] = f"{blind_source['runs']};{seeing_source['runs']}"
    commits = {commit for source in (blind_source, seeing_source) for commit in source["commits"].split(";")}
    row["commits"] = ";".join(sorted(commits))
    return row


def vision_rows(groups: Sequence[Group]) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """(pooled rows, seed-by-seed rows) of every blind/seeing pair among ``groups``."""
    pairs = vision_pairs(groups)
    return [pooled_row(*pair) for pair in pairs], [row for pair in pairs for row in seed_rows(*pair)]


def _farther(row: dict[str, Any]) -> str:
    ties = f", {row['ties']} tied" if row["ties"] else ""
    return f"{row['seeing_farther']}/{row['paths']}{ties}"


NOTE = ("Each blind row (env.vision=false) beside the row of the same table, method, evaluation policy and model "
        "whose configs differ from it in env.vision alone; rows are named by their runs' ablation row (variant) or "
        "sweep directory. "
        "Trials pair by path (trials.csv's seed: trial k of every run walks the same generated path). Pooled: per "
        "path, the mean final x over each side's seeds, compared by the two-sided Wilcoxon signed-rank test over "
        "paths; successes pooled over seeds, compared by Fisher's exact test. Both take the trials as the samples, "
        "so neither counts how training seeds differ: the seed means, compared by the exact two-sided Mann-Whitney "
        "test (which cannot go below p = 0.2 with two seeds against three, 0.1 with three against three), do. "
        "Seed by seed "
        "(vision_vs_blind_seeds.md): one blind seed's final x against one seeing seed's on the same paths, same test. "
        "Each test compares the policies trained here, with their few training seeds, not vision in general.")


def pooled_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """Markdown of the pooled comparison with its note."""
    headers = ["Table", "Blind", "Seeing", "Eval policy", "Seeds (blind / seeing)", "Success blind", "Success seeing",
               "Fisher p", "Mean final pose blind [m]", "Seeing [m]", "Paths where seeing got farther", "Wilcoxon p",
               "Seed means blind / seeing [m]", "Mann-Whitney p (seeds)"]
    body = [[r["table"], r["blind"], r["seeing"], f"{r['policy']}, {r['model']} model",
             f"{r['blind_seeds']} / {r['seeing_seeds']}", f"{r['blind_successes']}/{r['blind_trials']}",
             f"{r['seeing_successes']}/{r['seeing_trials']}", fmt_p(r["fisher_p"]), fmt(r["blind_mean_final_x_m"]),
             fmt(r["seeing_mean_final_x_m"]), _farther(r), fmt_p(r["wilcoxon_p"]),
             f"{r['blind_seed_means_m']} / {r['seeing_seed_means_m']}", fmt_p(r["seed_mannwhitney_p"])] for r in rows]
    return "\n\n".join(["### Vision against blind: the same policy with and without the VAE latent",
                        markdown_table(headers, body), NOTE])


def seeds_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """Markdown of the seed-by-seed comparison."""
    headers = ["Table", "Blind", "Seeing", "Eval policy", "Blind seed", "Seeing seed", "Mean final pose blind [m]",
               "Seeing [m]", "Paths where seeing got farther", "Wilcoxon p"]
    body = [[r["table"], r["blind"], r["seeing"], r["policy"], str(r["blind_seed"]), str(r["seeing_seed"]),
             fmt(r["blind_mean_final_x_m"]), fmt(r["seeing_mean_final_x_m"]), _farther(r), fmt_p(r["wilcoxon_p"])]
            for r in rows]
    return "\n\n".join(["### Vision against blind, seed by seed", markdown_table(headers, body),
                        "One blind training seed against one seeing seed on the paths both walked; see "
                        "vision_vs_blind.md for the pooled rows and how trials pair."])


__all__ = ["path_means", "pooled_markdown", "pooled_row", "seed_rows", "seeds_markdown", "short_label", "vision_pairs",
           "vision_rows", "wilcoxon_p"]
