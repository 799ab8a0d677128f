"""Regenerate the thesis's tables (3.2, 4.3, 4.5, 4.7), a sample-efficiency table and the extra
tables (ablations, robustness, algorithm comparison, falls by terrain) from runs.

    python analysis/make_tables.py                      # the committed multirun/
    python -m analysis.make_tables                      # the same, as a module (from the repository root)
    python analysis/make_tables.py multirun outputs --out /tmp/tables
    python analysis/make_tables.py --reward-threshold 20000 --success-threshold 0.8

Markdown goes to stdout and ``<out>/<table>.md``; the numbers to ``<out>/<table>.csv``. Only
runs with ``done`` are read. Each row pools the seeds of one method whose configs agree on
everything but the seed (and bookkeeping keys, see ``grouping.IGNORED_KEYS``); runs that
disagree become separate rows labelled by the differing keys. Runs of several learning
algorithms (``algo.name``) become rows of their own ("SAC+CPG+mod"), and the tables gain an
Algorithm column (markdown and csv) only when they hold more than one. Statistics:

- means (final pose, goal time, lowest VAE loss, timesteps to a threshold): the mean over seeds
  of each seed's value, with a 95 % percentile bootstrap interval over seeds
  (``scipy.stats.bootstrap``, fixed seed, so the output is reproducible); one seed: no interval;
- success rate: trials pooled over seeds, with a 95 % Wilson interval.

Sample efficiency (the thesis argues it but never tabulates it), per seed:
- reward: the first ``time/total_timesteps`` in ``train/progress.csv`` whose
  ``rollout/ep_rew_mean`` (SB3's mean over the last 100 training episodes) reaches
  ``--reward-threshold``;
- success: the ``timesteps`` of the first training episode in ``train/monitor.csv`` at which
  the rolling rate of ``reached_goal`` over the last ``--success-window`` episodes reaches
  ``--success-threshold``. Training episodes are shorter than evaluation trials (10 s plain,
  20 s slope, against 40 s), so this is a training-time proxy of the evaluation success rate;
- simulated hours = timesteps x ``control.action_repeat`` / ``sim.frequency_hz`` (500 Hz) / 3600.

``studies/algorithms.py`` compares algorithms (when a table and method has runs of two or more),
``gaits.py`` tabulates the gait of every evaluated CPG policy (speed, drift, CPG parameters and
which sit on a bound), ``terrain_gaits.py`` how it differs between platforms and ramps, and ``falls.py`` says where failed slope trials end (``--fall-margin``);
``studies/vision.py`` sets each blind row (``env.vision=false``) beside its seeing row, trials matched by path;
``training_episodes.py`` buckets each slope run's training episodes by timestep (``--episode-bucket``),
and ``studies/slope_screen.py`` sets each leave-one-out row of ``experiment=ablation_slope_screen`` between
code_env_slope's run and Table 4.7's, cut to the screen's budget, and writes how each run's training
episodes ended per 250,000 timesteps (``slope_screen_history``); their notes say how.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any, Optional, Sequence

import pandas as pd

if __name__ == "__main__" and not __package__:  # started as a file: rerun as `python -m analysis.make_tables`
    from as_module import rerun_as_module  # noqa: E402  (this file's folder, analysis/, is sys.path[0])
    rerun_as_module(__file__)

from analysis import falls, gaits, terrain_gaits, training_episodes  # noqa: E402
from analysis.studies import ablation, algorithms, pairs, robustness, slope_screen, vision  # noqa: E402
from analysis.collect import DEFAULT_OUT, DEFAULT_ROOTS, Run, load_runs  # noqa: E402
from analysis.grouping import Group, group_runs  # noqa: E402
from analysis.labels import algo_label  # noqa: E402
from analysis.summary_stats import bootstrap_ci, finite_mean, median_cost_of_transport, wilson_ci  # noqa: E402
from analysis.thesis import RL_TABLES, VAE_COMMAND, TableSpec, reference_numbers, thesis_rows_3_2  # noqa: E402
from analysis.training_logs import first_reward_crossing, first_success_episode  # noqa: E402
from analysis.vae_runs import vae_losses, vae_probe  # noqa: E402
from analysis.formatting import (  # noqa: E402
    fmt, fmt_ci, fmt_int, fmt_range, fmt_success, markdown_table, provenance, seeds_text, several_algorithms,
    without_single_algorithm,
)

DEFAULT_REWARD_THRESHOLD = 10_000.0  # ~2 m of net forward progress per training episode (5000 per metre)
DEFAULT_SUCCESS_THRESHOLD = 0.5
DEFAULT_SUCCESS_WINDOW = 100
POSE_PROBES = ("base_y_m", "yaw_deg")  # the keys of a probe file's "pose" (gaitlab/vision/probe.py)

STATS_NOTE = (
    "Values are means over seeds of each seed's mean over its trials; [low, high] is a 95 % percentile "
    "bootstrap interval over seeds (scipy.stats.bootstrap, 9999 resamples, fixed seed; none with one seed). "
    "Goal time averages successful trials only. Success rates pool the trials of all seeds, with a 95 % "
    "Wilson interval. The thesis reports one run of 10^7 timesteps, 50 trials."
)


# ------------------------------------------------------------------------------------------
# Row helpers (cell formatting: analysis/formatting.py)


def timestep_span(group: Group) -> dict[str, Optional[int]]:
    """Fewest and most training timesteps (meta.json's timesteps_done) among the group's runs."""
    known = [run.timesteps for run in group.runs if run.timesteps is not None]
    return {"timesteps_min": min(known) if known else None, "timesteps_max": max(known) if known else None}


def fmt_span(row: dict[str, Any]) -> str:
    return fmt_range([row["timesteps_min"], row["timesteps_max"]])


ALGORITHM_NOTE = (
    "Algorithm: the runs' algo.name, stable-baselines3's PPO (the thesis's algorithm) or SAC / TD3 with the "
    "hyperparameters of conf/algo/; runs saved before the algo group existed are PPO."
)


def with_algorithm_column(rows: Sequence[dict[str, Any]], headers: list[str],
                          body: list[list[str]]) -> tuple[list[str], list[list[str]]]:
    """Headers and cells with an "Algorithm" column after the first, when the rows hold several
    algorithms; unchanged otherwise."""
    if not several_algorithms(rows):
        return headers, body
    labels = [algo_label(r["algo"]) for r in rows]
    return ([headers[0], "Algorithm", *headers[1:]],
            [[cells[0], label, *cells[1:]] for cells, label in zip(body, labels)])


# ------------------------------------------------------------------------------------------
# Tables 4.3 / 4.5 / 4.7


def rl_row(group: Group, spec: TableSpec) -> dict[str, Any]:
    """Numbers of one row: per-seed means, intervals, pooled success, thesis values."""
    final_x, drift, goal_time, successes, trials, tables = [], [], [], 0, 0, []
    for run in group.runs:
        table = run.trials()
        tables.append(table)
        reached = table["reached_goal"].astype(bool)
        final_x.append(float(table["final_x_m"].mean()))
        drift.append(float(table["final_y_m"].abs().mean()) if "final_y_m" in table else math.nan)
        goal_time.append(float(table.loc[reached, "goal_time_s"].mean()) if reached.any() else math.nan)
        successes += int(reached.sum())
        trials += int(len(table))
    n = len(group.runs)
    x_low, x_high = bootstrap_ci(final_x)
    goal_seeds = [g for g in goal_time if math.isfinite(g)]
    g_low, g_high = bootstrap_ci(goal_seeds)
    s_low, s_high = wilson_ci(successes, trials)
    thesis = spec.thesis.get(group.key, (math.nan, None, math.nan))
    return {
        "table": spec.key,
        "method": group.key,
        "algo": group.algo,
        "label": group.label,
        "split": group.split,
        "policy": group.policy,
        "model": group.model,
        "seeds": seeds_text(group.seeds),
        "n_seeds": n,
        "trials": trials,
        **timestep_span(group),
        "mean_final_x_m": finite_mean(final_x),
        "mean_final_x_m_ci_low": x_low,
        "mean_final_x_m_ci_high": x_high,
        "thesis_mean_final_x_m": thesis[0],
        "mean_abs_final_y_m": finite_mean(drift),
        "median_cost_of_transport": median_cost_of_transport(tables),
        "mean_goal_time_s": finite_mean(goal_seeds),
        "mean_goal_time_s_ci_low": g_low,
        "mean_goal_time_s_ci_high": g_high,
        "seeds_with_success": len(goal_seeds),
        "thesis_mean_goal_time_s": math.nan if thesis[1] is None else thesis[1],
        "successes": successes,
        "success_rate": successes / trials if trials else math.nan,
        "success_rate_ci_low": s_low,
        "success_rate_ci_high": s_high,
        "thesis_success_rate": thesis[2],
        **provenance(group),
    }


def rl_markdown(spec: TableSpec, rows: list[dict[str, Any]]) -> str:
    """Markdown for one of Tables 4.3 / 4.5 / 4.7."""
    headers = [
        "Method", "Eval policy", "Seeds", "Trials", "Timesteps",
        "Mean final pose [m] [95% CI]", "Thesis", "Mean lateral drift [m]", "Mean goal time [s] [95% CI]", "Thesis",
        "Success rate [95% Wilson]", "Thesis", "Median CoT",
    ]
    body = []
    for r in rows:
        goal = fmt_ci(r["mean_goal_time_s"], r["mean_goal_time_s_ci_low"], r["mean_goal_time_s_ci_high"],
                      r["seeds_with_success"], of=r["n_seeds"])
        body.append([
            r["label"], f"{r['policy']}, {r['model']} model", r["seeds"], str(r["trials"]), fmt_span(r),
            fmt_ci(r["mean_final_x_m"], r["mean_final_x_m_ci_low"], r["mean_final_x_m_ci_high"], r["n_seeds"]),
            fmt(r["thesis_mean_final_x_m"]), fmt(r["mean_abs_final_y_m"]),
            goal, fmt(r["thesis_mean_goal_time_s"]),
            fmt_success(r), f"{100 * r['thesis_success_rate']:.0f}%", fmt(r["median_cost_of_transport"]),
        ])
    headers, body = with_algorithm_column(rows, headers, body)
    policies = sorted({f"{r['policy']}, {r['model']} model" for r in rows})
    notes = (f"Evaluation policy: {'; '.join(policies)} (deterministic: the Gaussian's mean, SB3's convention; "
             f"stochastic: sampled, as the thesis code's rollout script; expected: E[clip(mu + sigma eps)]; "
             f"best model: the best mean training reward, as the thesis code kept; older runs: final). "
             f"Lateral drift: mean |final_y_m|; CoT: cost of transport, energy / (m g distance) with energy "
             f"the sum of |tau omega| dt over the 8 motors, median over the pooled trials that moved more than "
             f"0.1 m (the thesis reports neither). {STATS_NOTE}")
    if several_algorithms(rows):
        notes += f" {ALGORITHM_NOTE} The thesis columns are its PPO numbers, beside every algorithm's row."
    mixed = [r["label"] for r in rows if ";" in r["commits"]]
    if mixed:
        notes += f" Rows pooling runs of several code versions (see the csv's commits): {', '.join(mixed)}."
    return "\n\n".join([f"### {spec.title}", markdown_table(headers, body), notes])


# ------------------------------------------------------------------------------------------
# Table 3.2


def vae_row(group: Group) -> dict[str, Any]:
    """Lowest validation loss over epochs per seed (thesis definition and Eq 3.1 per image)."""
    lowest, per_image, best_epochs, epochs = [], [], [], []
    for run in group.runs:
        losses = vae_losses(run)
        lowest.append(float(losses["val_loss_thesis_def"].min()))
        best = losses.loc[losses["val_loss_per_image"].idxmin()]
        per_image.append(float(best["val_loss_per_image"]))
        best_epochs.append(int(best["epoch"]))
        epochs.append(int(losses["epoch"].max()))
    first = group.runs[0]
    rows = thesis_rows_3_2(first)
    probes = [probe for probe in map(vae_probe, group.runs) if probe]
    ahead = [probe["labels"]["ramp_ahead"] for probe in probes]
    low, high = bootstrap_ci(lowest)
    p_low, p_high = bootstrap_ci(per_image)
    return {
        "table": "table_3_2",
        "row": group.key,
        "split": group.split,
        "thesis_rows": ";".join(str(r) for r in rows),
        "lr": first.get("vae.lr"),
        "kld_weight": first.get("vae.kld_weight"),
        "batch_size": first.get("vae.batch_size"),
        "output_activation": first.get("vae.output_activation"),
        "seeds": seeds_text(group.seeds),
        "n_seeds": len(group.runs),
        "epochs": fmt_range(epochs),
        "lowest_val_loss_thesis_def": finite_mean(lowest),
        "lowest_val_loss_thesis_def_ci_low": low,
        "lowest_val_loss_thesis_def_ci_high": high,
        "thesis_lowest_loss": ";".join(f"{reference_numbers().table_3_2[r - 1][4]:.2f}" for r in rows),
        "val_loss_per_image": finite_mean(per_image),
        "val_loss_per_image_ci_low": p_low,
        "val_loss_per_image_ci_high": p_high,
        "best_epochs": ";".join(str(e) for e in best_epochs),
        "probe_seeds": len(probes),
        "probe_data_dirs": ";".join(sorted({Path(str(probe["data_dir"])).name for probe in probes})),
        "probe_ramp_ahead_accuracy": finite_mean([float(a["latent_accuracy"]) for a in ahead]),
        "probe_ramp_ahead_majority": finite_mean([float(a["majority_rate"]) for a in ahead]),
        **{f"probe_{name}_r2": finite_mean([float(p["pose"][name]["latent_r2"]) for p in probes if "pose" in p])
           for name in POSE_PROBES},
        **provenance(group),
    }


def vae_markdown(rows: list[dict[str, Any]]) -> str:
    """Markdown for Table 3.2."""
    headers = [
        "Row", "lr", "kld weight", "batch size", "output activation", "Seeds", "Epochs",
        "Lowest val. loss (thesis def.) [95% CI]", "Thesis", "Val. loss per image, Eq 3.1 [95% CI]", "Best epoch",
    ]
    probed = any(r["probe_seeds"] for r in rows)
    posed = any(math.isfinite(r[f"probe_{name}_r2"]) for r in rows for name in POSE_PROBES)
    if probed:
        headers.append("Latent probe: ramp 1 m ahead (majority class)")
    if posed:
        headers.append("Latent probe R²: lateral offset / heading")
    body = []
    for r in rows:
        thesis_rows = [int(x) for x in r["thesis_rows"].split(";") if x]
        thesis = r["thesis_lowest_loss"].replace(";", " / ") or "N/A"
        if len(thesis_rows) > 1:
            thesis += f" (rows {', '.join(map(str, thesis_rows))})"
        label = r["row"] + (f" ({r['split']})" if r["split"] else "")
        body.append([
            label, str(r["lr"]), str(r["kld_weight"]), str(r["batch_size"]), str(r["output_activation"]),
            r["seeds"], r["epochs"],
            fmt_ci(r["lowest_val_loss_thesis_def"], r["lowest_val_loss_thesis_def_ci_low"],
                   r["lowest_val_loss_thesis_def_ci_high"], r["n_seeds"]),
            thesis,
            fmt_ci(r["val_loss_per_image"], r["val_loss_per_image_ci_low"], r["val_loss_per_image_ci_high"],
                   r["n_seeds"]),
            r["best_epochs"].replace(";", ", "),
        ])
        if probed:
            body[-1].append(f"{100 * r['probe_ramp_ahead_accuracy']:.1f} % ({100 * r['probe_ramp_ahead_majority']:.1f} %)"
                            if r["probe_seeds"] else "not run")
        if posed:
            pose = [r[f"probe_{name}_r2"] for name in POSE_PROBES]
            body[-1].append(" / ".join(fmt(v) for v in pose) if all(math.isfinite(v) for v in pose) else "not run")
    probe_note = (
        " Latent probe (issue 11): held-out accuracy of a logistic regression from the encoder's 16-d mu to "
        "\"ramp 1 m ahead of the eye\" (`python -m gaitlab task=probe env=slope vae.checkpoint=<run>/encoder.pt "
        "vae.data_dir=<images>`, the probe-<images>.json in the run directory), mean over the seeds probed, beside the "
        "majority-class rate of those images."
    ) if probed else ""
    if posed:
        probe_note += (" Pose probe: held-out R² of a ridge regression from mu to the base's lateral offset and heading "
                       "(index.csv's base_y_m, yaw_deg; 0 = no better than their mean), which steering on the 2-m path "
                       "needs and Table 3.3's observation lacks.")
    return "\n\n".join([
        "### Table 3.2: VAE hyperparameters and their lowest validation loss",
        markdown_table(headers, body),
        "Lowest loss: the minimum over epochs of losses.csv's val_loss_thesis_def (the original code's "
        "definition: squared error summed over a batch of batch_size validation images on [0, 1] pixels, plus "
        "kld weight x the batch-mean KL), averaged over seeds; per image: Eq 3.1 at the epoch of lowest "
        "val_loss_per_image. " + STATS_NOTE.split(". ")[0].replace("each seed's mean over its trials",
                                                                    "each seed's value") + "." + probe_note,
    ])


# ------------------------------------------------------------------------------------------
# Sample efficiency


def first_success_crossing(run: Run, threshold: float, window: int) -> Optional[int]:
    """Timesteps of the first training episode where the rolling ``reached_goal`` rate >= threshold."""
    episode = first_success_episode(run, threshold, window)
    return None if episode is None else int(episode["timesteps"])


def efficiency_row(group: Group, reward: float, success: float, window: int) -> dict[str, Any]:
    """Timesteps and simulated hours to the reward and success thresholds, over seeds."""
    row: dict[str, Any] = {
        "table": group.table, "method": group.key, "algo": group.algo, "label": group.label, "split": group.split,
        "seeds": seeds_text(group.seeds), "n_seeds": len(group.runs),
        **timestep_span(group),
        "reward_threshold": reward, "success_threshold": success, "success_window": window,
    }
    for name, crossings in (
        ("reward", [first_reward_crossing(run, reward) for run in group.runs]),
        ("success", [first_success_crossing(run, success, window) for run in group.runs]),
    ):
        steps = [float(c) for c in crossings if c is not None]
        hours = [c * run.sim_hours_per_timestep for c, run in zip(crossings, group.runs) if c is not None]
        low, high = bootstrap_ci(steps)
        h_low, h_high = bootstrap_ci(hours)
        row.update({
            f"{name}_seeds_reached": len(steps),
            f"{name}_timesteps": finite_mean(steps),
            f"{name}_timesteps_ci_low": low,
            f"{name}_timesteps_ci_high": high,
            f"{name}_sim_hours": finite_mean(hours),
            f"{name}_sim_hours_ci_low": h_low,
            f"{name}_sim_hours_ci_high": h_high,
            f"{name}_per_seed": ";".join("never" if c is None else str(c) for c in crossings),
        })
    row.update(provenance(group))
    return row


def efficiency_markdown(spec: TableSpec, rows: list[dict[str, Any]], reward: float, success: float,
                        window: int) -> str:
    """Markdown of the sample-efficiency rows of one thesis table's runs."""
    headers = [
        "Method", "Seeds", "Budget [timesteps]",
        f"ep_rew_mean >= {reward:g}: seeds", "timesteps [95% CI]", "sim. hours",
        f"success rate >= {success:g}: seeds", "timesteps [95% CI]", "sim. hours",
    ]
    body = []
    for r in rows:
        cells = [r["label"], r["seeds"], fmt_span(r)]
        for name in ("reward", "success"):
            reached, n = r[f"{name}_seeds_reached"], r["n_seeds"]
            steps = r[f"{name}_timesteps"]
            if reached == 0:
                cells += [f"0/{n}", "never", "N/A"]
                continue
            text = fmt_int(steps)
            if reached >= 2 and math.isfinite(r[f"{name}_timesteps_ci_low"]):
                text += f" [{fmt_int(r[f'{name}_timesteps_ci_low'])}, {fmt_int(r[f'{name}_timesteps_ci_high'])}]"
            cells += [f"{reached}/{n}", text, f"{r[f'{name}_sim_hours']:.3g}"]
        body.append(cells)
    headers, body = with_algorithm_column(rows, headers, body)
    return "\n\n".join([
        f"### Sample efficiency: {spec.title.split(':')[0]} runs ({spec.env}, ppo={spec.ppo})",
        markdown_table(headers, body),
    ])


EFFICIENCY_NOTE = (
    "Timesteps to first reach each threshold, mean over the seeds that reached it, with a 95 % percentile "
    "bootstrap interval over those seeds. Reward: train/progress.csv's rollout/ep_rew_mean (SB3's mean over the "
    "last 100 training episodes). Success: rolling rate of train/monitor.csv's reached_goal over the last {window} "
    "training episodes (training episodes are 10 s on plain and 20 s on slope, shorter than the 40 s evaluation "
    "trials: a lower bound on the evaluation success rate). Simulated hours = timesteps x control.action_repeat / "
    "sim.frequency_hz / 3600."
)


# ------------------------------------------------------------------------------------------
# Driver


def write(out: Path, key: str, markdown: str, rows: Optional[list[dict[str, Any]]]) -> None:
    """Write ``<key>.md`` and ``<key>.csv`` (a stale csv goes when there are no rows; the csv has
    an ``algo`` column only when its rows hold several algorithms)."""
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{key}.md").write_text(markdown + "\n")
    csv = out / f"{key}.csv"
    if rows:
        pd.DataFrame(without_single_algorithm(rows)).to_csv(csv, index=False, float_format="%.6g")
    elif csv.exists():
        csv.unlink()


def no_runs(title: str, command: str) -> str:
    return f"### {title}\n\nNo finished runs yet. Produce them with:\n\n    {command}"


def build_tables(roots: Sequence[Path], out: Path, reward: float = DEFAULT_REWARD_THRESHOLD,
                 success: float = DEFAULT_SUCCESS_THRESHOLD, window: int = DEFAULT_SUCCESS_WINDOW,
                 fall_margin_m: float = falls.FALL_MARGIN_M,
                 episode_bucket: int = training_episodes.BUCKET_STEPS) -> str:
    """Compute every table from the runs under ``roots``, write them to ``out``; returns the markdown."""
    loaded = load_runs(roots)
    grouped = group_runs(loaded)
    training = group_runs(loaded, training_only=True)
    sections = []

    vae_groups = grouped.get("table_3_2", [])
    title = "Table 3.2: VAE hyperparameters and their lowest validation loss"
    if vae_groups:
        ordered = sorted(vae_groups, key=lambda g: (min(thesis_rows_3_2(g.runs[0]) or [99]), g.key, g.split))
        rows = [vae_row(g) for g in ordered]
        markdown = vae_markdown(rows)
    else:
        rows, markdown = [], no_runs(title, VAE_COMMAND)
    write(out, "table_3_2", markdown, rows)
    sections.append(markdown)

    efficiency_sections, efficiency_rows, evaluated = [], [], []
    for spec in RL_TABLES:
        groups = grouped.get(spec.key, [])
        if groups:
            rows = [rl_row(g, spec) for g in groups]
            evaluated += list(zip(groups, rows))
            markdown = rl_markdown(spec, rows)
            eff = [efficiency_row(g, reward, success, window) for g in training.get(spec.key, [])]
            efficiency_sections.append(efficiency_markdown(spec, eff, reward, success, window))
            efficiency_rows += eff
        else:
            rows, markdown = [], no_runs(spec.title, spec.command)
        write(out, spec.key, markdown, rows)
        sections.append(markdown)

    if efficiency_sections:
        note = EFFICIENCY_NOTE.format(window=window)
        if several_algorithms(efficiency_rows):
            note += f" {ALGORITHM_NOTE}"
        markdown = "\n\n".join(efficiency_sections + [note])
    else:
        markdown = no_runs("Sample efficiency", "python -m gaitlab --multirun experiment=table_4_3   (or table_4_5, table_4_7)")
    write(out, "sample_efficiency", markdown, efficiency_rows)
    sections.append(markdown)

    for experiment, markdown, rows in ablation.build_ablation_tables(loaded, reward):
        write(out, experiment, markdown, rows)
        sections.append(markdown)

    rows = robustness.robustness_rows(loaded)
    if rows:
        by_seed = robustness.robustness_pivot_markdown(
            robustness.robustness_rows(loaded, by_seed=True), title="Robustness seed by seed",
            note="As above, one line per seed: whether a run learns at all depends on its seed (RESULTS.md §2), "
                 "which pooled rates hide.")
        markdown = "\n\n".join([robustness.robustness_pivot_markdown(rows), by_seed, robustness.robustness_markdown(rows)])
        write(out, "robustness", markdown, rows)
        sections.append(markdown)

    rows = pairs.paired_rows(loaded)
    if rows:
        markdown = pairs.paired_markdown(rows)
        write(out, "issue13_pairs", markdown, rows)
        sections.append(markdown)

    rows = algorithms.algorithm_rows(evaluated, reward, success, window)
    if rows:
        verdicts = algorithms.verdict_rows(rows)
        markdown = algorithms.algorithms_markdown(rows)
        if verdicts:
            markdown += "\n\n" + algorithms.verdicts_markdown(verdicts)
        write(out, "algorithms", markdown, rows)
        sections.append(markdown)

    # an evaluation with neither trace.csv nor gait_summary.csv is left out, and its table says so
    policy_groups = [g for key, groups in grouped.items() if key != "table_3_2" for g in groups]
    rows = gaits.gait_rows(policy_groups)
    untraced = gaits.untraced_evaluations(policy_groups)
    if untraced:
        print(f"analysis: {len(untraced)} CPG evaluation(s) have neither trace.csv nor gait_summary.csv here; "
              "the gait tables leave them out", file=sys.stderr)
    if rows:
        markdown = gaits.gaits_markdown(rows, untraced)
        write(out, "gaits", markdown, rows)
        sections.append(markdown)

    rows = terrain_gaits.terrain_gait_rows(policy_groups)
    if rows:  # plain runs never cross a ramp: only slope evaluations are missed
        untraced_slope = gaits.untraced_evaluations(policy_groups, env="slope")
        markdown = terrain_gaits.terrain_gaits_markdown(rows, untraced_slope)
        write(out, "terrain_gaits", markdown, rows)
        sections.append(markdown)

    rows = falls.falls_rows([g for groups in grouped.values() for g in groups], fall_margin_m)
    if rows:
        markdown = falls.falls_markdown(rows)
        write(out, "falls_by_terrain", markdown, rows)
        sections.append(markdown)

    pooled, by_seed = vision.vision_rows([g for groups in grouped.values() for g in groups])
    if pooled:
        markdown = vision.pooled_markdown(pooled)
        write(out, "vision_vs_blind", markdown, pooled)
        sections.append(markdown)
        write(out, "vision_vs_blind_seeds", vision.seeds_markdown(by_seed), by_seed)  # its own file, not stdout

    rows = slope_screen.screen_rows(loaded)
    if rows:
        markdown = slope_screen.screen_markdown(rows)
        write(out, "slope_screen", markdown, rows)
        sections.append(markdown)
        history = slope_screen.screen_history(loaded)  # a row per run and window: its own file, not stdout
        write(out, "slope_screen_history", slope_screen.history_markdown(history), history)
        summary = slope_screen.seed_summary(rows, history=history)
        markdown = slope_screen.seed_summary_markdown(summary)
        write(out, "slope_screen_seeds", markdown, summary)
        sections.append(markdown)

    rows = training_episodes.episode_rows(loaded, episode_bucket)
    if rows:
        markdown = training_episodes.episodes_markdown(rows, episode_bucket)
        write(out, "training_episodes", markdown, rows)
        sections.append(markdown)
    return "\n\n".join(sections) + "\n"


def parse_args(argv: Optional[Sequence[str]] = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("roots", nargs="*", type=Path, default=list(DEFAULT_ROOTS),
                        help="directories searched for finished runs (default: the repository's multirun/)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output directory (analysis/out)")
    parser.add_argument("--reward-threshold", type=float, default=DEFAULT_REWARD_THRESHOLD,
                        help="mean training episode reward for the sample-efficiency table (default 10000)")
    parser.add_argument("--success-threshold", type=float, default=DEFAULT_SUCCESS_THRESHOLD,
                        help="rolling training success rate in [0, 1] (default 0.5)")
    parser.add_argument("--success-window", type=int, default=DEFAULT_SUCCESS_WINDOW,
                        help="training episodes in the rolling success rate (default 100)")
    parser.add_argument("--fall-margin", type=float, default=falls.FALL_MARGIN_M, metavar="METRES",
                        help="falls table: distance from a ramp's start or end within which a failed slope trial "
                             f"counts as ending there (default {falls.FALL_MARGIN_M:g} m)")
    parser.add_argument("--episode-bucket", type=int, default=training_episodes.BUCKET_STEPS, metavar="TIMESTEPS",
                        help="training-episodes table: timesteps per bucket of a slope run's training episodes "
                             f"(default {training_episodes.BUCKET_STEPS:,})")
    args = parser.parse_args(argv)
    if args.episode_bucket < 1:
        parser.error("--episode-bucket must be a positive number of timesteps")
    if not 0.0 <= args.success_threshold <= 1.0:
        parser.error("--success-threshold must be in [0, 1]")
    if args.success_window < 1:
        parser.error("--success-window must be >= 1")
    if not args.fall_margin >= 0:
        parser.error("--fall-margin must be >= 0 metres")
    return args


def main(argv: Optional[Sequence[str]] = None) -> int:
    """CLI entry; returns the exit code (0 even when some tables have no runs yet)."""
    args = parse_args(argv)
    for root in args.roots:
        if not root.exists():
            print(f"analysis: {root} does not exist; no runs from it", file=sys.stderr)
    print(f"analysis: reading finished runs under {', '.join(map(str, args.roots))}", file=sys.stderr)
    markdown = build_tables(args.roots, args.out, args.reward_threshold, args.success_threshold, args.success_window,
                            args.fall_margin, args.episode_bucket)
    sys.stdout.write(markdown)
    print(f"analysis: tables written to {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
