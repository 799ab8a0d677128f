"""Regenerate the thesis's figures (3.3, 3.4, 3.7, 4.1-4.10) as PNGs from run directories.

    python analysis/make_figures.py                          # the committed multirun/ -> analysis/out/
    python -m analysis.make_figures                          # the same, as a module (from the repository root)
    python analysis/make_figures.py multirun outputs --out /tmp/figs
    python analysis/make_figures.py --only fig_4_1 fig_3_7

Each figure is one function whose inputs are run groups (finished run directories, grouped as
in the tables: one group per method and config). A figure without runs says which command
produces them and is skipped; the exit code stays 0.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import EngFormatter, MaxNLocator  # noqa: E402

if __name__ == "__main__" and not __package__:  # started as a file: rerun as `python -m analysis.make_figures`
    from as_module import rerun_as_module  # noqa: E402  (this file's folder, analysis/, is sys.path[0])
    rerun_as_module(__file__)

from analysis.studies import ablation, slope_screen, vision  # noqa: E402
from analysis.collect import DEFAULT_OUT, DEFAULT_ROOTS, Run, load_runs  # noqa: E402
from analysis.grouping import Group, group_runs  # noqa: E402
from analysis.formatting import fmt_p, seeds_text  # noqa: E402
from analysis.labels import method_colour, method_label  # noqa: E402
from analysis.thesis import TABLES, VAE_COMMAND  # noqa: E402
from analysis.training_logs import reward_curves_over_seeds  # noqa: E402
from analysis.vae_runs import vae_losses  # noqa: E402
from gaitlab import cpg  # noqa: E402  (pure numpy, no simulator: allowed by pyproject.toml's import contract)
from gaitlab import runs  # noqa: E402
from gaitlab.methods import METHOD_NAMES  # noqa: E402

ALGO_COLORS = {"ppo": "tab:green", "sac": "tab:purple", "td3": "tab:orange"}
LEG_COLORS = {"FL": "tab:blue", "FR": "tab:orange", "BL": "tab:green", "BR": "tab:purple"}
RAMP_GREY = "0.82"
ENV_WORDS = {"table_4_3": "plain environment", "table_4_5": "slope environment",
             "table_4_7": "slope environment, smaller policy updates"}

plt.rcParams.update({"font.size": 11, "axes.titlesize": 12, "axes.labelsize": 11, "legend.fontsize": 9,
                     "figure.dpi": 110, "savefig.dpi": 110, "axes.grid": True, "grid.alpha": 0.3})


REFERENCE = Path(__file__).resolve().parent / "reference" / "thesis_code_plain_curves.csv"
# The thesis code's own training curves (analysis/reference/README.md says where they come from).
THESIS_CODE_CURVES = pd.read_csv(REFERENCE) if REFERENCE.exists() else None
# All three of the author's plain cpg tries and the code's env re-trained here (same README).
TRIES = REFERENCE.with_name("thesis_code_plain_cpg_tries.csv")
THESIS_CODE_TRIES = pd.read_csv(TRIES) if TRIES.exists() else None


class Skip(Exception):
    """A figure has no data; the message says which command produces it."""


def _save(fig: plt.Figure, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
    return path


def _color(group: Group) -> str:
    return method_colour(group.key)


LINE_STYLES = ("-", "--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3)), (0, (8, 3)))


def _line_style(index: int) -> str | tuple:
    return LINE_STYLES[index % len(LINE_STYLES)]


# ------------------------------------------------------------------------------------------
# Figures 3.3 / 3.4: the VAE


def best_vae_run(groups: Sequence[Group], need_png: bool = False) -> tuple[Run, float]:
    """The finished VAE run with the lowest validation loss (thesis def.), optionally with a PNG."""
    best: Optional[tuple[Run, float]] = None
    for group in groups:
        for run in group.runs:
            if need_png and not (run.root / "reconstructions.png").exists():
                continue
            loss = float(vae_losses(run)["val_loss_thesis_def"].min())
            if best is None or loss < best[1]:
                best = (run, loss)
    if best is None:
        raise Skip(f"no finished VAE run{' with reconstructions.png' if need_png else ''}; "
                   f"produce them with: {VAE_COMMAND}")
    return best


def fig_3_3(groups: Sequence[Group], path: Path) -> Path:
    """Figure 3.3: validation inputs (left) and their reconstructions (right) of the best VAE."""
    run, loss = best_vae_run(groups, need_png=True)
    image = plt.imread(run.root / "reconstructions.png")
    height, width = image.shape[:2]
    pair_w = 128 * 2 + 4  # reconstruction_grid: input | 4 px | reconstruction, columns 12 px apart
    columns = max(1, (width + 12) // (pair_w + 12))
    fig, ax = plt.subplots(figsize=(max(4.0, width / 70), max(2.6, height / 70) + 0.8))
    ax.imshow(image, interpolation="nearest")
    ticks, labels = [], []
    for c in range(columns):
        left = c * (pair_w + 12)
        ticks += [left + 64, left + 128 + 4 + 64]
        labels += ["input", "reconstruction"]
    ax.set_xticks(ticks, labels)
    ax.xaxis.tick_top()
    ax.set_yticks([])
    ax.grid(False)
    ax.set_title(f"Figure 3.3: validation images and VAE reconstructions (from mu)\n"
                 f"{run.name}, lowest val. loss {loss:.1f} (thesis def.)", fontsize=10)
    return _save(fig, path)


def fig_3_4(groups: Sequence[Group], path: Path) -> Path:
    """Figure 3.4: training and validation loss per epoch of the best VAE run (full range, zoom)."""
    run, _ = best_vae_run(groups)
    losses = vae_losses(run)
    best = losses.loc[losses["val_loss_per_image"].idxmin()]
    values = pd.concat([losses["train_loss_per_image"], losses["val_loss_per_image"]]).to_numpy(dtype=float)
    finite = values[np.isfinite(values)]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    for ax, zoom in zip(axes, (False, True)):
        ax.plot(losses["epoch"], losses["train_loss_per_image"], label="training loss", color="tab:blue")
        ax.plot(losses["epoch"], losses["val_loss_per_image"], label="validation loss", color="tab:orange")
        ax.axvline(best["epoch"], color="0.4", ls=":", label=f"best epoch {int(best['epoch'])}")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel("epoch")
        if zoom:  # linear, around the best validation loss: spikes clipped
            ax.set_ylim(0, 4 * float(best["val_loss_per_image"]))
            ax.set_title("zoom, linear scale (spikes clipped)", fontsize=10)
        else:
            if len(finite) and (finite > 0).all() and finite.max() / finite.min() > 30:
                ax.set_yscale("log")
            ax.set_title("full range", fontsize=10)
            ax.set_ylabel("loss per image [Eq 3.1: summed squared\npixel error + kld weight x KL]")
            ax.legend(loc="upper right")
    bad = int((~np.isfinite(values)).sum())
    if bad:
        axes[0].text(0.01, 0.01, f"{bad} non-finite loss value(s) not drawn", transform=axes[0].transAxes, fontsize=8)
    fig.suptitle(f"Figure 3.4: VAE training and validation loss, {run.name} (lr {run.get('vae.lr')}, "
                 f"kld {run.get('vae.kld_weight')}, batch {run.get('vae.batch_size')}, "
                 f"{run.get('vae.output_activation')})", fontsize=11)
    fig.tight_layout()
    return _save(fig, path)


# ------------------------------------------------------------------------------------------
# Figure 3.7: the CPG itself


FIG_3_7_PARAMS = {"f": 4.0, "A_h": 0.3, "A_st": 0.1, "A_sw": 0.5, "d": 0.75, "o_h": 0.0, "o_k": 0.0}


def fig_3_7(path: Path, dt_s: float = 1.0 / 500.0) -> Path:
    """Figure 3.7: hip and knee commands of the FL leg over two cycles, stance/swing shaded."""
    params = FIG_3_7_PARAMS
    periods = 2
    t = np.arange(0.0, periods / params["f"] + dt_s / 2, dt_s)
    master = np.mod(2.0 * math.pi * params["f"] * t, 2.0 * math.pi)  # Eq 3.4 at constant f
    leg_phase = np.array([cpg.leg_phases(p)[0] for p in master])  # FL: offset 0
    hip, knee = cpg.pattern(leg_phase, params)
    stance = leg_phase < 2.0 * math.pi * params["d"]  # Eq 3.5: warped phase < pi
    fig, axes = plt.subplots(2, 1, figsize=(8, 5.2), sharex=True)
    for ax, values, name in ((axes[0], hip, "hip"), (axes[1], knee, "knee")):
        _shade(ax, t, stance, {True: ("#b9e4b0", "stance"), False: ("#fbe7a1", "swing")})
        ax.plot(t, values, color="k", lw=1.8)
        ax.set_ylabel(f"{name} angle [rad]")
    axes[1].set_xlabel("time [s]")
    fig.legend(handles=[Line2D([], [], color="k", lw=1.8, label="motor command (thesis convention)"),
                        Patch(color="#b9e4b0", label="stance"), Patch(color="#fbe7a1", label="swing")],
               loc="lower center", ncol=3, bbox_to_anchor=(0.5, -0.04))
    axes[0].set_title(
        "Figure 3.7: CPG motor commands of one leg (FL), two cycles, from gaitlab.cpg\n"
        "f = 4 Hz, d = 0.75, A_h = 0.3, A_st = 0.1, A_sw = 0.5 rad; o_h = o_k = 0 (not given in the thesis)",
        fontsize=10,
    )
    return _save(fig, path)


def _shade(ax: plt.Axes, t: np.ndarray, labels: np.ndarray, styles: dict) -> None:
    """Colour contiguous spans of ``labels`` along time ``t`` (styles: label -> (colour, name))."""
    labels = np.asarray(labels)
    if len(t) == 0:
        return
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    start = 0
    for i in range(1, len(labels) + 1):
        if i == len(labels) or labels[i] != labels[start]:
            style = styles.get(labels[start].item() if hasattr(labels[start], "item") else labels[start])
            if style is not None:
                ax.axvspan(t[start] - dt / 2, t[i - 1] + dt / 2, color=style[0], lw=0, zorder=0)
            start = i


# ------------------------------------------------------------------------------------------
# Figures 4.1 / 4.5 / 4.9: training reward


def _hours_axis(ax: plt.Axes, groups: Sequence[Group]) -> None:
    """Secondary x axis in simulated hours (timesteps x action_repeat / sim.frequency_hz / 3600)."""
    factors = {run.sim_hours_per_timestep for g in groups for run in g.runs}
    if len(factors) != 1:
        ax.text(0.99, 1.01, "no hours axis: runs differ in control.action_repeat or sim.frequency_hz",
                transform=ax.transAxes, ha="right", va="bottom", fontsize=8)
        return
    factor = factors.pop()
    top = ax.secondary_xaxis("top", functions=(lambda x: x * factor, lambda h: h / factor))
    top.set_xlabel("simulated time [h]")


def _of_experiment(group: Group, experiment: str) -> bool:
    """Whether every run of ``group`` was made by ``experiment=<experiment>`` (not another sweep of its values)."""
    return all(run.get("experiment_name") == experiment for run in group.runs)


def _own_experiment_first(groups: Sequence[Group], table: str) -> tuple[list[Group], list[Group]]:
    """(the groups made by ``experiment=<table>``, all groups with those first); every group counts as the
    table's own when none was made by that experiment."""
    own = [g for g in groups if _of_experiment(g, table)] or list(groups)
    return own, own + [g for g in groups if g not in own]


def reward_curves(groups: Sequence[Group], table: str, figure: str, path: Path) -> Path:
    """Mean training reward (rollout/ep_rew_mean) over seeds with a min-max band, per method."""
    groups = [g for g in groups if g.table == table]
    if not groups:
        raise Skip(f"no finished {table} runs; produce them with: {TABLES[table].command}")
    own, groups = _own_experiment_first(groups, table)  # the table's own sweep in front and first in the legend
    fig, ax = plt.subplots(figsize=(9.5, 4.8))
    plotted = 0
    for index, group in enumerate(groups):
        curves = reward_curves_over_seeds(group.runs)
        if curves is None:
            continue
        grid, stacked = curves
        style = _line_style(sum(1 for g in groups[:index] if g.key == group.key))
        label = f"{group.label} ({len(stacked)} seed{'s' if len(stacked) > 1 else ''})"
        emphasis = group in own
        ax.plot(grid, stacked.mean(axis=0), color=_color(group), ls=style, lw=2.2 if emphasis else 1.0,
                alpha=1.0 if emphasis else 0.55, label=label, zorder=3 if emphasis else 2)
        if len(stacked) > 1:
            ax.fill_between(grid, stacked.min(axis=0), stacked.max(axis=0), color=_color(group),
                            alpha=0.2 if emphasis else 0.07, lw=0)
        plotted += 1
    if not plotted:
        plt.close(fig)
        raise Skip(f"{table} runs have no rollout/ep_rew_mean in train/progress.csv yet")
    ax.set_xlabel("timesteps")
    ax.set_ylabel("mean training episode reward")
    ax.xaxis.set_major_formatter(EngFormatter(sep=""))  # 500k, 2M, 10M
    _hours_axis(ax, groups)
    legend_title = "line: mean over seeds\nband: min-max over seeds"
    if len(own) < len(groups):
        legend_title += f"\nbold: experiment={table}; thin: other\nexperiments with its env and PPO values"
    ax.legend(title=legend_title, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title(f"Figure {figure}: training reward, {ENV_WORDS[table]} (Table {table[6]}.{table[8:]} runs)",
                 fontsize=11)
    return _save(fig, path)


# ------------------------------------------------------------------------------------------
# Figures 4.2 / 4.6 / 4.10: final positions


HISTOGRAM_COLUMNS = 4  # panels per row of the final-position figures


def final_position_histograms(groups: Sequence[Group], table: str, figure: str, path: Path) -> Path:
    """One histogram per method of the evaluation trials' final x, trials pooled over seeds."""
    groups = [g for g in groups if g.table == table and all(runs.RunPaths(r.root).trials.exists() for r in g.runs)]
    if not groups:
        raise Skip(f"no finished {table} runs; produce them with: {TABLES[table].command}")
    own, groups = _own_experiment_first(groups, table)
    finals = [pd.concat([run.trials()["final_x_m"] for run in g.runs]).to_numpy() for g in groups]
    goal = float(groups[0].runs[0].get("env.goal_m", 10.0))
    low = min(0.0, math.floor(min(f.min() for f in finals)))
    high = max(goal + 1.0, math.ceil(max(f.max() for f in finals)))
    width = 0.5 if high - low > 4 else (high - low) / 20
    bins = np.arange(low, high + width, width)
    columns = min(len(groups), HISTOGRAM_COLUMNS)
    rows = math.ceil(len(groups) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.4 * rows + 0.6), sharey=True, squeeze=False)
    for ax in axes.flat[len(groups):]:
        ax.set_visible(False)
    for ax, group, values in zip(axes.flat, groups, finals):
        ax.hist(values, bins=bins, color=_color(group), edgecolor="white")
        ax.axvline(goal, color="k", ls="--", lw=1)
        ax.text(goal, 0.98, f" goal {goal:g} m", transform=ax.get_xaxis_transform(), rotation=90,
                ha="right", va="top", fontsize=9)
        marker = "" if group in own else " [other sweep]"
        ax.set_title(f"{group.label}{marker}\n{len(values)} trials, {len(group.runs)} seed(s), {group.policy}",
                     fontsize=10)
        ax.set_xlabel("final position x [m]")
    for row in axes:
        row[0].set_ylabel("trials")
    axes[0][0].yaxis.set_major_locator(MaxNLocator(integer=True))
    fig.suptitle(f"Figure {figure}: final position of the evaluation trials, {ENV_WORDS[table]}", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.5 / fig.get_figheight()))  # room for the suptitle
    return _save(fig, path)


# ------------------------------------------------------------------------------------------
# Figures 4.3 / 4.7 (CPG parameters) and 4.4 / 4.8 (motor positions) of a cpg_mod trace


TRACE_METHODS = ("cpg_mod", "cpg")  # the thesis shows PPO+CPG+mod; PPO+CPG when only it succeeded


def best_trace(groups: Sequence[Group], tables: Sequence[str]) -> tuple[Run, pd.DataFrame, bool]:
    """The recorded trial the thesis's gait figures show: a PPO+CPG+mod trial that reached the goal
    if any table has one (the first such table in ``tables``, then the fastest); else a PPO+CPG
    trial that did (same order); else PPO+CPG+mod's longest trial."""
    candidates = []
    for table in tables:
        for group in groups:
            if group.table != table or group.key not in TRACE_METHODS:
                continue
            for run in group.runs:
                paths = runs.RunPaths(run.root)
                if not (paths.trace.exists() and paths.trials.exists()):
                    continue
                trials = run.trials()
                reached = trials["reached_goal"].astype(bool)
                if group.key != "cpg_mod" and not reached.any():
                    continue  # PPO+CPG stands in only with a success
                # evaluate.py records the fastest successful trial if any, else the longest
                goal_time = float(trials.loc[reached, "goal_time_s"].min()) if reached.any() else math.inf
                duration = float(trials["duration_s"].max())
                rank = (not reached.any(), TRACE_METHODS.index(group.key), tables.index(table), goal_time, -duration,
                        run.name)
                candidates.append((rank, run))
    if not candidates:
        commands = " or ".join(TABLES[t].command for t in tables)
        raise Skip(f"no finished cpg_mod run with eval/trace.csv; produce them with: {commands}")
    key, run = min(candidates, key=lambda c: c[0])
    return run, run.trace(), not key[0]


def _terrain_background(ax: plt.Axes, trace: pd.DataFrame) -> None:
    _shade(ax, trace["t_s"].to_numpy(), (trace["terrain"].astype(str) == "ramp").to_numpy(),
           {True: (RAMP_GREY, "ramp")})


def _terrain_legend(trace: pd.DataFrame) -> list:
    return [Patch(facecolor="white", edgecolor="0.5", label="platform (flat)"),
            Patch(facecolor=RAMP_GREY, label="ramp")] if (trace["terrain"].astype(str) == "ramp").any() else []


def _trace_title(figure: str, what: str, run: Run, success: bool, env_words: str) -> str:
    status = "successful trial" if success else "no successful trial: the longest one"
    method = method_label(str(run.get("method.name")), run.algo)
    if method != "PPO+CPG+mod":
        status += "; no PPO+CPG+mod trial reached the goal"
    return f"Figure {figure}: {what}, {method}, {env_words}\n{run.name} ({status})"


def cpg_parameters(groups: Sequence[Group], tables: Sequence[str], figure: str, path: Path) -> Path:
    """The 7 filtered CPG parameters over time, in three panels (frequency, amplitudes, d and offsets)."""
    run, trace, success = best_trace(groups, tables)
    panels = (
        (("f",), "frequency [Hz]"),
        (("A_h", "A_st", "A_sw"), "amplitude [rad]"),
        (("d", "o_h", "o_k"), "d [-], offsets [rad]"),
    )
    names = {"f": "f", "A_h": "A_h (hip)", "A_st": "A_st (knee stance)", "A_sw": "A_sw (knee swing)",
             "d": "d (duty factor)", "o_h": "o_h (hip offset)", "o_k": "o_k (knee offset)"}
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for ax, (columns, ylabel) in zip(axes, panels):
        _terrain_background(ax, trace)
        for column in columns:
            ax.plot(trace["t_s"], trace[column], lw=1.4, label=names[column])
        ax.set_ylabel(ylabel)
        ax.legend(handles=ax.lines + _terrain_legend(trace), loc="upper left", bbox_to_anchor=(1.01, 1.0),
                  fontsize=8)
    axes[-1].set_xlabel("time [s]")
    env_words = "plain environment" if run.get("env.name") == "plain" else "slope environment"
    axes[0].set_title(_trace_title(figure, "CPG parameters over time", run, success, env_words), fontsize=10)
    return _save(fig, path)


def motor_positions(groups: Sequence[Group], tables: Sequence[str], figure: str, path: Path) -> Path:
    """Measured hip and knee angles over time, front and back legs in separate panels."""
    run, trace, success = best_trace(groups, tables)
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for ax, legs, title in ((axes[0], ("FL", "FR"), "front legs"), (axes[1], ("BL", "BR"), "back legs")):
        _terrain_background(ax, trace)
        for leg in legs:
            ax.plot(trace["t_s"], trace[f"angle_hip_{leg}"], color=LEG_COLORS[leg], lw=1.4, label=f"hip {leg}")
            ax.plot(trace["t_s"], trace[f"angle_knee_{leg}"], color=LEG_COLORS[leg], lw=1.4, ls="--",
                    label=f"knee {leg}")
        ax.set_ylabel(f"{title}: angle [rad]")
        ax.legend(handles=ax.lines + _terrain_legend(trace), loc="upper left", bbox_to_anchor=(1.01, 1.0),
                  fontsize=8)
    axes[-1].set_xlabel("time [s]")
    env_words = "plain environment" if run.get("env.name") == "plain" else "slope environment"
    axes[0].set_title(
        _trace_title(figure, "measured motor positions (URDF angles)", run, success, env_words), fontsize=10)
    return _save(fig, path)


# ------------------------------------------------------------------------------------------
# Training reward per algorithm (PPO, SAC, TD3), against timesteps and against wall-clock


def _own_group(table: str, candidates: Sequence[Group]) -> Group:
    """An algorithm's curve for a table and method: the table's own preset (a group not split off
    by its config, or split off under the table's own sweep directory), then the most seeds."""
    return max(candidates, key=lambda g: (g.tag == table or not (g.tag or g.split), len(g.runs)))


def _rolling_reward_over_time(run: Run, window: int = 100) -> Optional[pd.DataFrame]:
    """(wall-clock hours, mean reward of the last ``window`` training episodes) from train/monitor.csv,
    whose t is seconds since training started, carried over resumes."""
    if not runs.RunPaths(run.root).monitor.exists():
        return None
    monitor = runs.load_monitor(run.root).sort_values("t", kind="stable")
    if monitor.empty:
        return None
    return pd.DataFrame({"hours": monitor["t"] / 3600.0,
                         "reward": monitor["r"].rolling(window, min_periods=1).mean()})


def algorithm_curves(groups: Sequence[Group], path: Path) -> Path:
    """Every table and method trained with two or more algorithms: mean training reward over seeds
    (band: min-max) against timesteps (top), and each seed's against training wall-clock (bottom)."""
    panels: dict[tuple[str, str], dict[str, list[Group]]] = {}
    for group in groups:
        panels.setdefault((group.table, group.key), {}).setdefault(group.algo, []).append(group)
    panels = {key: by_algo for key, by_algo in panels.items() if len(by_algo) > 1}
    if not panels:
        raise Skip("no table and method has runs of two algorithms; produce them with: "
                   "python -m gaitlab --multirun experiment=offpolicy")
    fig, axes = plt.subplots(2, len(panels), figsize=(6.6 * len(panels), 8.4), squeeze=False)
    for column, ((table, method), by_algo) in enumerate(sorted(panels.items())):
        steps_ax, clock_ax = axes[0, column], axes[1, column]
        for algo in sorted(by_algo, key=lambda a: list(ALGO_COLORS).index(a) if a in ALGO_COLORS else 99):
            group = _own_group(table, by_algo[algo])
            color = ALGO_COLORS.get(algo, "tab:gray")
            curves = reward_curves_over_seeds(group.runs)
            if curves is not None:
                grid, stacked = curves
                steps_ax.plot(grid, stacked.mean(axis=0), color=color, lw=1.8,
                              label=f"{group.label} ({len(stacked)} seed{'s' if len(stacked) > 1 else ''})")
                if len(stacked) > 1:
                    steps_ax.fill_between(grid, stacked.min(axis=0), stacked.max(axis=0), color=color, alpha=0.2, lw=0)
            for index, run in enumerate(group.runs):
                clock = _rolling_reward_over_time(run)
                if clock is not None:
                    clock_ax.plot(clock["hours"], clock["reward"], color=color, lw=1.2, alpha=0.8,
                                  label=group.label if index == 0 else None)
        words = ENV_WORDS.get(table, table)
        steps_ax.set_title(f"{method_label(method)}, {words}", fontsize=10)
        steps_ax.set_xlabel("timesteps")
        steps_ax.xaxis.set_major_formatter(EngFormatter(sep=""))
        steps_ax.set_ylabel("mean training episode reward")
        steps_ax.legend(loc="best", fontsize=8, title="line: mean over seeds, band: min-max", title_fontsize=8)
        clock_ax.set_xlabel("training wall-clock [h] (machine load differed between runs)")
        clock_ax.set_ylabel("mean reward, last 100 episodes")
        clock_ax.legend(loc="best", fontsize=8, title="one line per seed", title_fontsize=8)
    fig.suptitle("Training reward per algorithm (issue 14)", fontsize=12)
    return _save(fig, path)


# ------------------------------------------------------------------------------------------
# Vision against blind: the same policy trained with and without the VAE latent

POLICY_COLORS = {"deterministic": "tab:blue", "expected": "tab:orange", "stochastic": "tab:green"}
NO_BLIND_RUNS = ("no blind run beside a seeing run of the same config; produce them with: "
                 "python -m gaitlab --multirun experiment=vision_ablation seed=0,1,2")


def vision_scatter(groups: Sequence[Group], path: Path) -> Path:
    """Per path, the seeing policy's final x against the blind one's (each side's seeds averaged),
    a panel per blind/seeing pair and a colour per evaluation policy: above the diagonal seeing got farther."""
    panels: dict[tuple[str, str, str], list[tuple[Group, Group]]] = {}
    for blind, seeing in vision.vision_pairs(groups):
        key = (blind.table, vision.short_label(blind), vision.short_label(seeing))
        panels.setdefault(key, []).append((blind, seeing))
    if not panels:
        raise Skip(NO_BLIND_RUNS)
    fig, axes = plt.subplots(1, len(panels), figsize=(4.8 * len(panels), 5.0), squeeze=False)
    for ax, ((table, blind_label, seeing_label), members) in zip(axes[0], panels.items()):
        low, high = 0.0, 1.0
        for blind, seeing in members:
            means = vision.path_means(blind, seeing)
            if means.empty:
                continue
            farther = int((means["seeing"] > means["blind"]).sum())
            p = vision.wilcoxon_p(means["seeing"].to_numpy(), means["blind"].to_numpy())
            ax.scatter(means["blind"], means["seeing"], s=18, alpha=0.75, color=POLICY_COLORS.get(blind.policy, "0.4"),
                       label=f"{blind.policy}: seeing farther on {farther}/{len(means)} (p {fmt_p(p)})")
            low = min(low, float(means.min().min()))
            high = max(high, float(means.max().max()))
        margin = 0.04 * (high - low)
        ax.plot([low - margin, high + margin], [low - margin, high + margin], color="k", lw=1, ls="--")
        ax.set_xlim(low - margin, high + margin)
        ax.set_ylim(low - margin, high + margin)
        ax.set_aspect("equal")
        seeds = f"{seeds_text(members[0][0].seeds)} / {seeds_text(members[0][1].seeds)}"
        ax.set_title(f"{table}: {blind_label}\nagainst {seeing_label} (seeds {seeds})", fontsize=9)
        ax.set_xlabel("blind: final x per path, mean over seeds [m]")
        ax.set_ylabel("seeing: final x per path, mean over seeds [m]")
        ax.legend(loc="upper left", fontsize=7)
    fig.suptitle("Vision against blind: the same evaluation paths, with and without the VAE latent", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return _save(fig, path)


# ------------------------------------------------------------------------------------------
# Driver

@dataclass
class Data:
    """Run groups for the figures: pooled by full config (``evaluated``) or without ``eval`` (``trained``)."""

    evaluated: list[Group]
    trained: list[Group]
    loaded: list[Run]  # every evaluation of every finished run (ablation sweeps group these themselves)


FigureFn = Callable[[Data, Path], Path]
FIGURES: dict[str, FigureFn] = {
    "fig_3_3": lambda d, p: fig_3_3([g for g in d.evaluated if g.table == "table_3_2"], p),
    "fig_3_4": lambda d, p: fig_3_4([g for g in d.evaluated if g.table == "table_3_2"], p),
    "fig_3_7": lambda d, p: fig_3_7(p),
    "fig_4_1": lambda d, p: reward_curves(d.trained, "table_4_3", "4.1", p),
    "fig_4_2": lambda d, p: final_position_histograms(d.evaluated, "table_4_3", "4.2", p),
    "fig_4_3": lambda d, p: cpg_parameters(d.evaluated, ("table_4_3",), "4.3", p),
    "fig_4_4": lambda d, p: motor_positions(d.evaluated, ("table_4_3",), "4.4", p),
    "fig_4_5": lambda d, p: reward_curves(d.trained, "table_4_5", "4.5", p),
    "fig_4_6": lambda d, p: final_position_histograms(d.evaluated, "table_4_5", "4.6", p),
    # Figures 4.7 / 4.8 sit with Table 4.5 in the thesis; Table 4.7's runs stand in when 4.5 has none.
    "fig_4_7": lambda d, p: cpg_parameters(d.evaluated, ("table_4_5", "table_4_7"), "4.7", p),
    "fig_4_8": lambda d, p: motor_positions(d.evaluated, ("table_4_5", "table_4_7"), "4.8", p),
    "fig_4_9": lambda d, p: reward_curves(d.trained, "table_4_7", "4.9", p),
    "fig_4_10": lambda d, p: final_position_histograms(d.evaluated, "table_4_7", "4.10", p),
    "fig_ablation": lambda d, p: ablation_curves(d.loaded, p),
    "fig_algorithms": lambda d, p: algorithm_curves(d.trained, p),
    "fig_slope_screen": lambda d, p: slope_screen_curves(d.loaded, p),
    "fig_slope_screen_standing": lambda d, p: slope_screen_standing(d.loaded, p),
    "fig_vision_vs_blind": lambda d, p: vision_scatter(d.evaluated, p),
}


def _screen_seed_panels(lines: Sequence[dict[str, Any]], y_label: str, title: str, path: Path,
                        threshold: Optional[float] = None) -> Path:
    """One panel per seed of the slope env screen, one line per run (``role``, ``label``, ``seed``, ``x``,
    ``y``): the two references thick (bundle black, gaitlab's defaults grey), the rows coloured by label;
    ``threshold`` a dotted horizontal line."""
    seeds = sorted({line["seed"] for line in lines})
    n_cols = min(3, len(seeds))
    n_rows = math.ceil(len(seeds) / n_cols)
    fig, axes = plt.subplots(n_rows, n_cols, figsize=(5.2 * n_cols, 3.9 * n_rows), sharex=True, sharey=True,
                             squeeze=False)
    rows = sorted({line["label"] for line in lines if line["role"] == "row"})
    palette = [plt.get_cmap("tab10")(i) for i in range(10) if i != 7]  # tab10's grey is the gaitlab reference's
    colors = {"bundle": "black", "gaitlab": "0.5",
              **{label: palette[i % len(palette)] for i, label in enumerate(rows)}}
    handles: dict[str, Any] = {}
    for ax, seed in zip(axes.flat, seeds):
        for line in (line for line in lines if line["seed"] == seed):
            color = colors[line["role"]] if line["role"] != "row" else colors[line["label"]]
            label = line["label"].replace("code_env_slope_minus_", "minus ")
            reference = line["role"] != "row"  # drawn above the rows, which would hide gaitlab's grey
            (drawn,) = ax.plot(line["x"], line["y"], color=color, lw=2.4 if reference else 1.6,
                               zorder=3 if reference else 2)
            handles.setdefault(label, drawn)
        if threshold is not None:
            ax.axhline(threshold, color="0.3", ls=":", lw=1)
        ax.set_title(f"seed {seed}")
        ax.xaxis.set_major_formatter(EngFormatter(sep=""))
        ax.grid(alpha=0.3)
    for index in range(len(seeds), n_rows * n_cols):  # the panel above an empty slot shows the timesteps
        axes.flat[index].set_visible(False)
        axes.flat[index - n_cols].xaxis.set_tick_params(labelbottom=True)
        axes.flat[index - n_cols].set_xlabel("timesteps")
    for ax in axes[-1]:
        ax.set_xlabel("timesteps")
    for ax in axes[:, 0]:
        ax.set_ylabel(y_label)
    fig.suptitle(title)
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=min(4, len(handles)), fontsize=8,
               bbox_to_anchor=(0.5, 0.0))
    legend_inches = 0.35 + 0.18 * math.ceil(len(handles) / 4)
    fig.tight_layout(rect=(0, legend_inches / fig.get_figheight(), 1, 1))
    return _save(fig, path)


NO_SCREEN_RUNS = ("no finished slope screen runs; produce them with: "
                  "python -m gaitlab --multirun experiment=ablation_slope_screen seed=0")


def slope_screen_curves(loaded: Sequence[Run], path: Path) -> Path:
    """How far down the slope path the training episodes got, per row of the slope env screen:
    mean final x per 100k timesteps, beside the two references cut to the screen's budget."""
    curves = slope_screen.screen_curves(loaded)
    if not curves:
        raise Skip(NO_SCREEN_RUNS)
    lines = [{**c, "x": c["curve"]["from_timesteps"] + slope_screen.CURVE_BUCKET_STEPS / 2,
              "y": c["curve"]["mean_final_x_m"]} for c in curves]
    return _screen_seed_panels(lines, "mean final x of training episodes [m]",
                               "Slope env screen: code_env_slope with one switch put back (per 100k timesteps)", path)


def slope_screen_standing(loaded: Sequence[Run], path: Path) -> Path:
    """How often each screen run's training episodes lasted the time limit (stood or walked instead of
    falling), per 250k timesteps, with the 'stood' threshold of ``slope_screen_seeds``."""
    history = pd.DataFrame(slope_screen.screen_history(loaded))
    if history.empty:
        raise Skip(NO_SCREEN_RUNS)
    lines = [{"role": role, "label": label, "seed": seed,
              "x": (part["from_timesteps"] + part["to_timesteps"]) / 2, "y": 100 * part["time_limit_share"]}
             for (role, label, seed, _), part in history.groupby(["role", "row", "seed", "run"], sort=False)]
    return _screen_seed_panels(lines, "episodes lasting the time limit [%]",
                               "Slope env screen: training episodes that did not fall before the time limit "
                               f"(per {slope_screen.HISTORY_WINDOW_STEPS // 1000}k timesteps; "
                               f"dotted: 'stood' from {100 * slope_screen.STOOD_TIME_LIMIT_SHARE:.0f} %)", path,
                               threshold=100 * slope_screen.STOOD_TIME_LIMIT_SHARE)


def ablation_curves(loaded: Sequence[Run], path: Path) -> Path:
    """Training reward of every ablation variant, one panel per method; band: min-max over seeds."""
    sweeps = ablation.ablation_groups(loaded)
    if not sweeps:
        raise Skip("no finished ablation runs; produce them with: python -m gaitlab --multirun experiment=ablation_cpg")
    sweeps = {name: [*ablation.baseline_groups(name, sweep, loaded), *sweep] for name, sweep in sweeps.items()}
    groups = [g for sweep in sweeps.values() for g in sweep if g.policy == "deterministic" or len(sweep) == 1]
    seen, unique = set(), []
    for group in groups or [g for sweep in sweeps.values() for g in sweep]:
        if (group.experiment, group.variant, group.method, group.budget) not in seen:  # one curve per training config
            seen.add((group.experiment, group.variant, group.method, group.budget))
            unique.append(group)
    methods = [m for m in METHOD_NAMES if any(g.method == m for g in unique)]
    experiments = sorted({g.experiment for g in unique})
    envs = {g.experiment: str(g.runs[0].get("env.name")) for g in unique}  # a sweep trains in one env
    variants = sorted({g.variant for g in unique}, key=lambda v: (v != ablation.REFERENCE_VARIANT, v))
    colors = {v: plt.get_cmap("tab20")(i % 20) for i, v in enumerate(variants)}
    fig, axes = plt.subplots(len(experiments), len(methods), figsize=(6.2 * len(methods), 4.6 * len(experiments)),
                             squeeze=False, sharey=True)
    for ax, (experiment, method) in zip(axes.flat, [(e, m) for e in experiments for m in methods]):
        panel = [g for g in unique if g.method == method and g.experiment == experiment]
        if not panel:  # this sweep has no run of this method
            ax.set_axis_off()
            continue
        env = envs[experiment]
        budgets = {v: sorted({g.budget for g in panel if g.variant == v}, key=ablation.budget_order) for v in variants}
        for group in panel:
            curves = reward_curves_over_seeds(group.runs)
            if curves is None:
                continue
            grid, stacked = curves
            width = 2.4 if group.variant == ablation.REFERENCE_VARIANT else 1.5
            extended = group.budget != budgets[group.variant][0]  # a longer budget of the same variant: dashed
            budget = f", {group.budget:,} steps" if len(budgets[group.variant]) > 1 else ""
            ax.plot(grid, stacked.mean(axis=0), color=colors[group.variant], lw=width, ls="--" if extended else "-",
                    label=f"{group.variant}{budget} ({len(stacked)} seed{'s' if len(stacked) > 1 else ''})")
            if len(stacked) > 1:
                ax.fill_between(grid, stacked.min(axis=0), stacked.max(axis=0), color=colors[group.variant], alpha=0.15, lw=0)
        ax.set_title(f"{experiment}: {method_label(method)}, {env} environment")
        ax.set_xlabel("timesteps")
        ax.xaxis.set_major_formatter(EngFormatter(sep=""))
        ax.legend(loc="upper left", fontsize=8)
        if env != "plain":  # the thesis code's curves below are its plain-env runs
            continue
        reference = THESIS_CODE_CURVES[THESIS_CODE_CURVES["method"] == method] if THESIS_CODE_CURVES is not None else None
        if reference is not None and len(reference):
            shown = reference[reference["timesteps"] <= ax.get_xlim()[1]]
            ax.plot(shown["timesteps"], shown["ep_rew_mean"], color="black", ls="--", lw=1.2,
                    label="thesis code's run (1 env)")
            ax.legend(loc="upper left", fontsize=8)
        tries = THESIS_CODE_TRIES[THESIS_CODE_TRIES["method"] == method] if THESIS_CODE_TRIES is not None else None
        for source, curve in (tries.groupby("source", sort=False) if tries is not None else ()):
            rerun = "rerun" in source
            ax.plot(curve["timesteps"], curve["ep_rew_mean"], color="0.2" if rerun else "0.6", lw=1.0,
                    ls=":" if rerun else "--", label=source if rerun else None)
        if tries is not None and len(tries):
            ax.plot([], [], color="0.6", ls="--", lw=1.0, label="the author's other tries")
            ax.legend(loc="upper left", fontsize=7)
    for row in axes:  # a hidden panel would take the shared y labels with it
        shown = [ax for ax in row if ax.axison]
        for ax in shown:
            ax.tick_params(labelleft=True)
        if shown:
            shown[0].set_ylabel("mean training episode reward (last 100)")
    fig.suptitle("Ablation: training reward per variant (line: mean over seeds, band: min-max)", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.98))  # x labels clear of the next row's titles
    return _save(fig, path)


def make_figures(roots: Sequence[Path], out: Path, only: Optional[Sequence[str]] = None) -> dict[str, Optional[Path]]:
    """Draw the selected figures; returns name -> PNG path (None when skipped for lack of data)."""
    loaded = load_runs(roots)
    data = Data(*([g for table in group_runs(loaded, training_only=t).values() for g in table]
                  for t in (False, True)), loaded=loaded)
    made: dict[str, Optional[Path]] = {}
    for name in only or FIGURES:
        try:
            made[name] = FIGURES[name](data, out / f"{name}.png")
            print(f"analysis: wrote {made[name]}", file=sys.stderr)
        except Skip as reason:
            made[name] = None
            stale = out / f"{name}.png"
            if stale.exists():  # an older PNG would pass for this data's figure
                stale.unlink()
            print(f"analysis: skipped {name}: {reason}", file=sys.stderr)
    return made


def main(argv: Optional[Sequence[str]] = None) -> int:
    """CLI entry; returns the exit code (0 even when figures are skipped for lack of runs)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("roots", nargs="*", type=Path, default=list(DEFAULT_ROOTS),
                        help="directories searched for finished runs (default: the repository's multirun/)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output directory (analysis/out)")
    parser.add_argument("--only", nargs="+", metavar="FIG", help=f"figures to draw, of: {' '.join(FIGURES)}")
    args = parser.parse_args(argv)
    only = [name for item in (args.only or []) for name in item.split(",") if name]
    unknown = [name for name in only if name not in FIGURES]
    if unknown:
        parser.error(f"unknown figure(s) {', '.join(unknown)}; choose from {', '.join(FIGURES)}")
    made = make_figures(args.roots, args.out, only or None)
    print(f"analysis: {sum(p is not None for p in made.values())} of {len(made)} figures written to {args.out}",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
