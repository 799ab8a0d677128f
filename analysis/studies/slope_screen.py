"""The slope env screen (``experiment=ablation_slope_screen``): which switch of code_env_slope matters?

Each screen row is ``ablation=code_env_slope`` with one of its five env switches put back to
gaitlab's default, trained for a short budget. Its two references are the screen's own
``code_env_slope`` (all five switches) and ``gaitlab_env_slope`` (none of them) rows of the seed,
or where the screen has none, a longer run of the same seed cut to that budget
(``ablation_slope/code_env_slope``, Table 4.7's own run). With a constant learning rate and clip
range a run's first N steps do not depend on its total budget, so a cut run is what the reference
would have done; the screen's own row is preferred because it was evaluated at the budget.

The measurement is the training episodes of the budget's last window: how far down the path
the base got, how often it fell, how often it reached 10 m. "Kept" places a row between the two
references on mean final x: 1 is as far as the whole bundle, 0 as far as gaitlab's defaults, so
a switch whose row keeps little is one the bundle needs.
"""

from __future__ import annotations

import math
from typing import Any, Optional, Sequence

import pandas as pd

from analysis.studies.ablation import seeds_fisher_p, seeds_rank_p
from analysis.collect import Run
from analysis.formatting import fmt, fmt_int, fmt_p, markdown_table
from analysis.grouping import comparable_config, format_value
from analysis.training_episodes import slope_training_runs
from gaitlab import runs

SCREEN_EXPERIMENT = "ablation_slope_screen"
# The two references, as the (experiment_name, variant) pairs searched in order for each: all five switches
# (code_env_slope, "the bundle" in the tables), and none of them (gaitlab's slope defaults). A seed's own screen
# row comes first (it was evaluated at the screen's budget); a longer run of the same seed, cut to the budget,
# takes its place where the screen has none (Table 4.7's seed 0, code_env_slope's seed 0)
ALL_SWITCHES_REFERENCE = ((SCREEN_EXPERIMENT, "code_env_slope"), ("ablation_slope", "code_env_slope"))
# (the screen's own reference is ablation=gaitlab_env_slope: ablation=default there kept env=slope's Table 4.4
# PPO values where code_env_slope has Table 4.6's, so its runs are a row of their own, not this reference;
# screen_groups also rejects any candidate whose PPO hyperparameters differ from the all-switches run's)
DEFAULTS_REFERENCE = ((SCREEN_EXPERIMENT, "gaitlab_env_slope"), ("table_4_7", "default"))
# screen rows whose variant name alone would mislead
VARIANT_LABELS = {"default": "default (gaitlab's slope env with Table 4.4's PPO values)"}
# longer runs of other experiments counted as a screen row on their seed, cut to the budget as the references
# are: (experiment_name, variant) -> the screen row (blind code_env_slope's seed 0 trained 5e6 steps)
LONGER_RUNS_AS_ROWS = {("vision_ablation_code_env", "code_env_slope"): "code_env_slope_blind"}
ROLES = {"bundle": "all five switches (code_env_slope)", "gaitlab": "none (gaitlab's slope defaults, Table 4.7)"}
WINDOW_STEPS = 500_000
# a seed "escaped" the fall-at-the-start basin when fewer than half of its window's episodes fell
# (Table 4.7's seed 0 fell in 95 %, code_env_slope's learning seeds 0 and 2 in 28 % and 18 %)
ESCAPE_FELL_SHARE = 0.5
CURVE_BUCKET_STEPS = 100_000
# a seed "stood" when in some 250,000-step window at least this share of its training episodes lasted the
# time limit (fixed on 2026-12-21 after seeds 0-4, before the bundle's and gaitlab's seeds 5-9 ended):
# the bundle's non-walking seeds 3 and 4 stood still where gaitlab's defaults kept falling (at most 5 %)
STOOD_TIME_LIMIT_SHARE = 0.1


def _stands_for(run: Run, like: Run, budget: int) -> bool:
    """Whether ``run`` has ``like``'s method, seed and algorithm and trained from scratch to at least
    ``budget`` steps (a fork's early steps are another run's), so it can be cut to ``like``'s budget."""
    return (run.seed == like.seed and run.get("method.name") == like.get("method.name") and run.algo == like.algo
            and (run.timesteps or 0) >= budget and not (run.meta.get("copied_from") or {}))


def ppo_settings(run: Run) -> dict[str, Any]:
    """The PPO hyperparameters that shape a run's first steps: its ``ppo`` section without the
    preset's name and its default budget (``train.total_timesteps`` is the budget trained)."""
    return {key: value for key, value in (run.get("ppo") or {}).items() if key not in ("name", "total_timesteps")}


def _reference(candidates: Sequence[Run], like: Run, which: Sequence[tuple[str, str]], budget: int,
               ppo_of: Optional[Run] = None) -> Optional[Run]:
    """The first run of ``which``'s (experiment, variant) pairs with ``like``'s method, seed and
    algorithm trained at least ``budget`` steps from scratch (a fork's early steps are another run's)
    and, given ``ppo_of``, its PPO hyperparameters: a reference trained with other ones would set
    them against the env switches (as the screen's ``default`` runs did)."""
    for experiment_variant in which:
        matches = [run for run in candidates
                   if (run.get("experiment_name"), run.get("variant", "default")) == experiment_variant
                   and _stands_for(run, like, budget)
                   and (ppo_of is None or ppo_settings(run) == ppo_settings(ppo_of))]
        if matches:
            return sorted(matches, key=lambda run: run.name)[0]
    return None


def row_label(run: Run) -> str:
    """The screen row a run is: its variant, or the row a longer run counts as (LONGER_RUNS_AS_ROWS)."""
    variant = str(run.get("variant", "default"))
    return LONGER_RUNS_AS_ROWS.get((str(run.get("experiment_name")), variant), VARIANT_LABELS.get(variant, variant))


def _longer_runs_as_rows(candidates: Sequence[Run], like: Run, budget: int, present: set[str]) -> list[Run]:
    """The LONGER_RUNS_AS_ROWS runs of ``like``'s method, seed and algorithm trained from scratch to at least
    ``budget`` steps, one per row the screen lacks on that seed (``present``)."""
    found: dict[str, Run] = {}
    for run in sorted(candidates, key=lambda r: r.name):
        pair = (str(run.get("experiment_name")), str(run.get("variant", "default")))
        row = LONGER_RUNS_AS_ROWS.get(pair)
        if row is not None and row not in present and row not in found and _stands_for(run, like, budget):
            found[row] = run
    return list(found.values())


def screen_groups(loaded: Sequence[Run]) -> list[tuple[int, Optional[Run], Optional[Run], list[Run]]]:
    """Per (method, seed, algorithm) of the screen: its budget, the bundle's and gaitlab's
    reference runs (None when missing) and its other rows (longer runs as rows included), ordered by row."""
    candidates = slope_training_runs(loaded)
    screen = [run for run in candidates if run.get("experiment_name") == SCREEN_EXPERIMENT]
    groups = []
    for key in sorted({(str(run.get("method.name")), run.seed, run.algo) for run in screen}):
        members = [run for run in screen if (str(run.get("method.name")), run.seed, run.algo) == key]
        budget = max(int(run.get("train.total_timesteps")) for run in members)
        bundle = _reference(candidates, members[0], ALL_SWITCHES_REFERENCE, budget)
        gaitlab = _reference(candidates, members[0], DEFAULTS_REFERENCE, budget, ppo_of=bundle)
        references = {run.root for run in (bundle, gaitlab) if run is not None}
        rows = [run for run in members if run.root not in references]
        rows += _longer_runs_as_rows(candidates, members[0], budget, {row_label(run) for run in rows})
        rows.sort(key=row_label)
        groups.append((budget, bundle, gaitlab, rows))
    return groups


def episodes_until(run: Run, budget: int) -> pd.DataFrame:
    """The run's training episodes that ended by ``budget`` timesteps."""
    episodes = runs.load_monitor(run.root)
    return episodes[episodes["timesteps"] <= budget]


def window_numbers(episodes: pd.DataFrame, budget: int, window: int) -> dict[str, float]:
    """Count, mean and farthest final x, goal and fall shares, mean return of the episodes that ended
    in the last ``window`` timesteps before ``budget``."""
    last = episodes[episodes["timesteps"] > budget - window]
    if last.empty:
        return {"episodes": 0, "mean_final_x_m": math.nan, "max_final_x_m": math.nan,
                "reached_goal_share": math.nan, "fell_share": math.nan, "mean_return": math.nan}
    return {"episodes": int(len(last)), "mean_final_x_m": float(last["x_m"].mean()),
            "max_final_x_m": float(last["x_m"].max()),
            "reached_goal_share": float(last["reached_goal"].astype(bool).mean()),
            "fell_share": float(last["fell"].astype(bool).mean()), "mean_return": float(last["r"].mean())}


def restored_keys(row: Run, bundle: Optional[Run]) -> str:
    """``key=value`` for each training key in which a screen row differs from the bundle's run
    (the budget aside): the switch it puts back."""
    if bundle is None:
        return "?"
    mine = comparable_config(row, ("eval",))
    theirs = comparable_config(bundle, ("eval",))
    keys = sorted(k for k in set(mine) | set(theirs) if k != "train.total_timesteps" and mine.get(k) != theirs.get(k))
    return ", ".join(f"{k}={format_value(mine.get(k))}" for k in keys) or "nothing"


def replayed_steps(run: Run, bundle: Optional[Run]) -> float:
    """Timesteps through which ``run``'s training episodes are the bundle's, episode for episode (length
    and final x): a switch that acts late leaves the same seed's run identical until it first acts.
    0 when the first episodes differ, NaN without a bundle."""
    if bundle is None:
        return math.nan
    mine, theirs = runs.load_monitor(run.root), runs.load_monitor(bundle.root)
    shared = min(len(mine), len(theirs))
    columns = ["l", "x_m"]
    same = (mine[columns].iloc[:shared].to_numpy() == theirs[columns].iloc[:shared].to_numpy()).all(axis=1)
    identical = shared if same.all() else int(same.argmin())
    return float(mine["timesteps"].iloc[identical - 1]) if identical else 0.0


NO_EVALUATION = {"eval_policy": "", "eval_successes": 0, "eval_trials": 0, "eval_mean_final_x_m": math.nan}


def _evaluation(run: Run) -> dict[str, Any]:
    """Success and mean final x of the run's main evaluation (NO_EVALUATION without one)."""
    if not runs.RunPaths(run.root).trials.exists():
        return dict(NO_EVALUATION)
    trials = run.trials()
    return {"eval_policy": run.policy, "eval_successes": int(trials["reached_goal"].astype(bool).sum()),
            "eval_trials": int(len(trials)), "eval_mean_final_x_m": float(trials["final_x_m"].mean())}


def _row(run: Run, role: str, budget: int, window: int, restores: str, evaluated: bool,
         replays_bundle_until: float = math.nan) -> dict[str, Any]:
    numbers = window_numbers(episodes_until(run, budget), budget, window)
    row = {"row": role, "run": run.name, "method": run.get("method.name"), "seed": run.seed, "restores": restores,
           "budget": budget, "window_from": budget - window, **numbers, "commit": run.commit,
           "replays_bundle_until": replays_bundle_until}
    return {**row, **(_evaluation(run) if evaluated else NO_EVALUATION)}


def kept_share(x: float, bundle_x: float, gaitlab_x: float) -> float:
    """Where ``x`` lies from gaitlab's defaults (0) to the whole bundle (1); NaN without a gap."""
    gap = bundle_x - gaitlab_x
    if not all(math.isfinite(v) for v in (x, bundle_x, gaitlab_x)) or gap <= 0:
        return math.nan
    return (x - gaitlab_x) / gap


def screen_rows(loaded: Sequence[Run], window: int = WINDOW_STEPS) -> list[dict[str, Any]]:
    """Per (method, seed) of the screen: the bundle's and gaitlab's references cut to the screen's
    budget, then one row per screen variant."""
    if window < 1:
        raise ValueError(f"window must be a positive number of timesteps, not {window}")
    rows: list[dict[str, Any]] = []
    for budget, bundle, gaitlab, members in screen_groups(loaded):
        group = []
        for run, role, restores in ((bundle, "bundle", "—"), (gaitlab, "gaitlab", "all five")):
            if run is not None:  # a reference trained to the screen's budget was evaluated there too
                own = run.get("experiment_name") == SCREEN_EXPERIMENT
                group.append(_row(run, ROLES[role], budget, window, restores, own))
        for run in members:  # a longer run counted as a row was evaluated at its own, longer budget
            own = run.get("experiment_name") == SCREEN_EXPERIMENT
            group.append(_row(run, row_label(run), budget, window, restored_keys(run, bundle), own,
                              replayed_steps(run, bundle)))
        bundle_x = group[0]["mean_final_x_m"] if bundle is not None else math.nan
        gaitlab_x = group[1 if bundle is not None else 0]["mean_final_x_m"] if gaitlab is not None else math.nan
        for row in group:
            row["kept"] = kept_share(row["mean_final_x_m"], bundle_x, gaitlab_x)
        rows += group
    return rows


def screen_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """Markdown of :func:`screen_rows`."""
    headers = ["Row", "Switch put back (vs code_env_slope)", "Seed", "Episodes", "Mean final x [m]", "Kept",
               "Farthest [m]", "Reached 10 m", "Fell", "Mean return", "Evaluation (sampled)",
               "The bundle's run until"]
    body = []
    for r in rows:
        evaluation = (f"{r['eval_successes']}/{r['eval_trials']}, {fmt(r['eval_mean_final_x_m'])} m"
                      if r["eval_trials"] else "—")
        body.append([r["row"], r["restores"], str(r["seed"]), fmt_int(r["episodes"]), fmt(r["mean_final_x_m"]),
                     fmt(r["kept"]), fmt(r["max_final_x_m"]), f"{100 * r['reached_goal_share']:.0f} %",
                     f"{100 * r['fell_share']:.0f} %", fmt_int(r["mean_return"]), evaluation,
                     "—" if math.isnan(r["replays_bundle_until"]) else fmt_int(r["replays_bundle_until"])])
    window = (rows[0]["budget"] - rows[0]["window_from"]) if rows else WINDOW_STEPS
    budget = rows[0]["budget"] if rows else 0
    note = (f"Training episodes (train/monitor.csv) that ended in the last {window:,} of the screen's {budget:,} "
            f"timesteps; the two references are the screen's own code_env_slope and gaitlab_env_slope rows of the "
            f"seed, or for a seed without them longer runs of the same seed cut to that budget (a constant "
            f"learning rate makes their first steps independent of their length; gaitlab's reference must have the "
            f"bundle's PPO hyperparameters); code_env_slope_blind's seed 0 is likewise "
            f"vision_ablation_code_env's run. Kept: mean final x placed from gaitlab's defaults (0) "
            f"to code_env_slope (1), per seed; a row that keeps little names a switch the bundle needs, or, "
            f"the budget being short, one without which it learns later. "
            f"Evaluation: the screen's own sampled trials of its best model (references trained longer: see their "
            f"own tables, evaluated at their full budget). The bundle's run until: the timesteps through which the "
            f"row's training episodes are the same seed's bundle run's, episode for episode (0: from the first).")
    return "\n\n".join(["### Slope env screen: code_env_slope with one switch put back", markdown_table(headers, body),
                        note])


def escaped(row: dict[str, Any], fell_share: float = ESCAPE_FELL_SHARE) -> bool:
    """Whether a screen row's seed left the fall basin: fewer than ``fell_share`` of its window's episodes fell."""
    return bool(row["episodes"]) and row["fell_share"] < fell_share


def _bundle_on_same_seeds(members: Sequence[dict[str, Any]], bundle: Sequence[dict[str, Any]],
                          fell_share: float) -> tuple[int, int]:
    """(seeds of this row the bundle also ran, how many of those the bundle escaped on)."""
    bundle_by_seed = {r["seed"]: escaped(r, fell_share) for r in bundle}
    shared = [bundle_by_seed[r["seed"]] for r in members if r["seed"] in bundle_by_seed]
    return len(shared), sum(shared)


def stood(history: Sequence[dict[str, Any]], time_limit_share: float = STOOD_TIME_LIMIT_SHARE) -> dict[tuple[str, int], bool]:
    """Per (row, seed) of :func:`screen_history`: whether some window's training episodes lasted the time
    limit at least ``time_limit_share`` of the time (the seed learned not to fall, walking or not)."""
    found: dict[tuple[str, int], bool] = {}
    for r in history:
        key = (r["row"], r["seed"])
        found[key] = found.get(key, False) or (r["episodes"] > 0 and r["time_limit_share"] >= time_limit_share)
    return found


def _evaluated_successes(members: Sequence[dict[str, Any]]) -> tuple[int, int]:
    """(seeds whose own evaluation had at least one trial reach 10 m, seeds evaluated at the screen's budget)."""
    evaluated = [r for r in members if r["eval_trials"]]
    return sum(r["eval_successes"] > 0 for r in evaluated), len(evaluated)


def seed_summary(rows: Sequence[dict[str, Any]], fell_share: float = ESCAPE_FELL_SHARE,
                 history: Sequence[dict[str, Any]] = ()) -> list[dict[str, Any]]:
    """Per screen row (the references first): its seeds, how many escaped the fall basin, the two-sided
    Fisher exact p of that count against the bundle's (seeds are the unit), and how often the bundle escaped
    on the row's own seeds (the leave-one-out rows run where it did); the rank p of its mean final x is taken
    against the bundle's seeds and against gaitlab's defaults' seeds (the "none" row), and the seeds whose own
    evaluation had a success are counted and tested against gaitlab's evaluated seeds. With the runs' ``history``
    (:func:`screen_history`) also how many seeds :func:`stood`, with that count's Fisher p."""
    standing = stood(history)
    by_row: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        by_row.setdefault(row["row"], []).append(row)
    order = [ROLES["bundle"], ROLES["gaitlab"]]
    labels = [r for r in order if r in by_row] + sorted(r for r in by_row if r not in order)
    bundle = by_row.get(ROLES["bundle"], [])
    gaitlab_x = [r["mean_final_x_m"] for r in by_row.get(ROLES["gaitlab"], [])]
    bundle_escaped = sum(escaped(r, fell_share) for r in bundle)
    gaitlab_succeeded, gaitlab_evaluated = _evaluated_successes(by_row.get(ROLES["gaitlab"], []))
    summary = []
    for label in labels:
        members = sorted(by_row[label], key=lambda r: r["seed"])
        count = sum(escaped(r, fell_share) for r in members)
        compared = bool(bundle) and label != ROLES["bundle"]
        p = seeds_fisher_p(count, len(members), bundle_escaped, len(bundle)) if compared else math.nan
        shared, bundle_escaped_on_shared = _bundle_on_same_seeds(members, bundle, fell_share) if compared else (0, 0)
        summary.append({"row": label, "seeds": ", ".join(str(r["seed"]) for r in members),
                        "escaped_seeds": ", ".join(str(r["seed"]) for r in members if escaped(r, fell_share)),
                        "escaped": count, "n_seeds": len(members),
                        "mean_final_x_m": float(pd.Series([r["mean_final_x_m"] for r in members]).mean()),
                        "fisher_p_vs_bundle": p, "rank_p_vs_bundle": seeds_rank_p(
                            [r["mean_final_x_m"] for r in members], [r["mean_final_x_m"] for r in bundle])
                        if compared else math.nan,
                        "rank_p_vs_gaitlab": seeds_rank_p([r["mean_final_x_m"] for r in members], gaitlab_x)
                        if label != ROLES["gaitlab"] else math.nan, "shared_seeds": shared,
                        "bundle_escaped_on_shared": bundle_escaped_on_shared,
                        "replaying_seeds": sum(r["replays_bundle_until"] > 0 for r in members)})
        succeeded, evaluated = _evaluated_successes(members)
        summary[-1].update({"succeeded_seeds": succeeded, "evaluated_seeds": evaluated,
                            "success_fisher_p_vs_gaitlab": seeds_fisher_p(
                                succeeded, evaluated, gaitlab_succeeded, gaitlab_evaluated)
                            if label != ROLES["gaitlab"] and evaluated and gaitlab_evaluated else math.nan})
        if standing:
            stood_count = sum(standing.get((label, r["seed"]), False) for r in members)
            bundle_stood = sum(standing.get((r["row"], r["seed"]), False) for r in bundle)
            summary[-1].update({"stood": stood_count, "stood_fisher_p_vs_bundle": seeds_fisher_p(
                stood_count, len(members), bundle_stood, len(bundle)) if compared else math.nan})
    return summary


def seed_summary_markdown(summary: Sequence[dict[str, Any]], fell_share: float = ESCAPE_FELL_SHARE) -> str:
    """Markdown of :func:`seed_summary`."""
    headers = ["Row", "Seeds", "Escaped the fall basin", "Seeds escaped", "Mean final x over seeds [m]",
               "Fisher p vs the bundle", "Rank p (mean final x) vs the bundle", "Rank p (mean final x) vs gaitlab's defaults",
               "Bundle on the same seeds",
               "Seeds that began as the bundle's run", "Seeds with an evaluation success",
               "Fisher p (success) vs gaitlab's defaults"]
    body = [[r["row"], r["seeds"], f"{r['escaped']}/{r['n_seeds']}", r["escaped_seeds"] or "—", fmt(r["mean_final_x_m"]),
             fmt_p(r["fisher_p_vs_bundle"]), fmt_p(r["rank_p_vs_bundle"]), fmt_p(r["rank_p_vs_gaitlab"]),
             f"{r['bundle_escaped_on_shared']}/{r['shared_seeds']}" if r["shared_seeds"] else "—",
             str(r["replaying_seeds"]) if r["shared_seeds"] else "—",
             f"{r['succeeded_seeds']}/{r['evaluated_seeds']}" if r["evaluated_seeds"] else "—",
             fmt_p(r["success_fisher_p_vs_gaitlab"])] for r in summary]
    with_stood = bool(summary) and "stood" in summary[0]
    if with_stood:
        headers += ["Stood", "Fisher p (stood)"]
        for cells, r in zip(body, summary):
            cells += [f"{r['stood']}/{r['n_seeds']}", fmt_p(r["stood_fisher_p_vs_bundle"])]
    note = (f"A seed escaped when fewer than {100 * fell_share:.0f} % of the training episodes of its window fell "
            f"(the per-seed table above). Fisher p: two-sided exact test of the escaped counts against all the "
            f"bundle's seeds, seeds as the unit. Rank p: two-sided exact Mann-Whitney U test of the seeds' mean "
            f"final x in the window (the measure 'kept' places) against the bundle's seeds', and against the seeds "
            f"of gaitlab's defaults (the 'none' row: for a row that differs from it only in its PPO values, the "
            f"test of those values). Bundle on the same "
            f"seeds: its escapes on this row's seeds. The "
            f"leave-one-out rows were run on seeds where the bundle escaped, so a same-seed comparison is not a test: "
            f"a switch that acts from the first step (start pose, observation, physics, terrain) makes the run a "
            f"fresh draw that escapes at the bundle's rate even if the switch does nothing, and the seeds were chosen "
            f"for the bundle's escape; a switch that acts later (the time limit) replays the bundle's run until it "
            f"first acts (seeds that began as the bundle's run: the per-seed table's last column is above 0), and "
            f"such a seed counts toward the basin question only if it diverged before the bundle escaped. "
            f"Seeds with an evaluation success: of the seeds evaluated at the screen's budget (a reference "
            f"trained longer was evaluated at its own budget and is left out), those whose best model reached "
            f"10 m in at least one sampled trial; Fisher p: two-sided exact test of that count against gaitlab's "
            f"defaults' evaluated seeds.")
    if with_stood:
        note += (f" Stood: the seeds that in some {HISTORY_WINDOW_STEPS:,}-step window had at least "
                 f"{100 * STOOD_TIME_LIMIT_SHARE:.0f} % of their training episodes last the time limit "
                 f"(slope_screen_history), walking or standing still: a criterion fixed after seeds 0-4, "
                 f"so only the seeds run after it (5 on) test it.")
    return "\n\n".join(["### Slope env screen over seeds: how often each row escapes the fall basin",
                        markdown_table(headers, body), note])


HISTORY_WINDOW_STEPS = 250_000


def time_limit_steps(run: Run) -> int:
    """Training episode length (monitor ``l``, one per action) at which the run's time limit ends an episode."""
    physics_steps = float(run.get("env.time_limit_s")) * int(run.get("sim.frequency_hz"))
    return int(math.ceil(round(physics_steps) / int(run.get("control.action_repeat", 1))))


def episode_ends(episodes: pd.DataFrame, limit_steps: int) -> pd.Series:
    """How each training episode ended: "fell", "goal" (reached 10 m), "time_limit" (lasted the
    training time limit) or "other" (left the path sideways or backed past the start)."""
    fell = episodes["fell"].astype(bool)
    goal = episodes["reached_goal"].astype(bool) & ~fell
    lasted = (episodes["l"] >= limit_steps) & ~fell & ~goal
    ends = pd.Series("other", index=episodes.index)
    ends[fell], ends[goal], ends[lasted] = "fell", "goal", "time_limit"
    return ends


def _history_rows(run: Run, role: str, label: str, budget: int, window: int) -> list[dict[str, Any]]:
    """One row per ``window`` timesteps of ``run``'s training episodes up to ``budget``: :func:`window_numbers`'
    count and final x, and the shares of :func:`episode_ends`."""
    episodes = episodes_until(run, budget).copy()
    episodes["end"] = episode_ends(episodes, time_limit_steps(run))
    rows = []
    for start in range(0, budget, window):
        end = min(start + window, budget)
        part = episodes[(episodes["timesteps"] > start) & (episodes["timesteps"] <= end)]
        numbers = window_numbers(part, end, end - start)
        shares = part["end"].value_counts(normalize=True)
        lasted = part.loc[part["end"] == "time_limit", "x_m"]
        rows.append({"role": role, "row": label, "run": run.name, "seed": run.seed, "from_timesteps": start,
                     "to_timesteps": end, "episodes": numbers["episodes"],
                     "mean_final_x_m": numbers["mean_final_x_m"], "max_final_x_m": numbers["max_final_x_m"],
                     **{f"{kind}_share": float(shares.get(kind, 0.0)) if len(part) else math.nan
                        for kind in ("fell", "time_limit", "goal", "other")},
                     "time_limit_mean_final_x_m": float(lasted.mean()) if len(lasted) else math.nan})
    return rows


def screen_history(loaded: Sequence[Run], window: int = HISTORY_WINDOW_STEPS) -> list[dict[str, Any]]:
    """Per screen run and reference (:func:`screen_runs`), its training episodes per ``window``
    timesteps up to the screen's budget: count, mean and farthest final x, and how they ended
    (:func:`episode_ends`), with the mean final x of those that lasted the time limit."""
    if window < 1:
        raise ValueError(f"window must be a positive number of timesteps, not {window}")
    return [row for budget, role, label, run in screen_runs(loaded)
            for row in _history_rows(run, role, label, budget, window)]


def _percent(share: float) -> str:
    return "—" if math.isnan(share) else f"{100 * share:.0f} %"


def history_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """Markdown of :func:`screen_history`."""
    headers = ["Row", "Seed", "Timesteps", "Episodes", "Mean final x [m]", "Farthest [m]", "Fell",
               "Lasted the time limit (their mean x)", "Reached 10 m", "Other ends"]
    body = []
    for r in rows:
        lasted = _percent(r["time_limit_share"])
        if r["time_limit_share"] > 0:
            lasted += f" ({fmt(r['time_limit_mean_final_x_m'])} m)"
        body.append([r["row"], str(r["seed"]), f"{r['from_timesteps']:,}–{r['to_timesteps']:,}",
                     fmt_int(r["episodes"]), fmt(r["mean_final_x_m"]), fmt(r["max_final_x_m"]),
                     _percent(r["fell_share"]), lasted, _percent(r["goal_share"]), _percent(r["other_share"])])
    note = ("Training episodes (train/monitor.csv) by the window of timesteps in which they ended. Lasted the time "
            "limit: neither fell nor reached 10 m in the training episode's time limit (env.time_limit_s), with "
            "the mean final x of those episodes (standing or shuffling in place shows as a high share near 0-1 m). "
            "Other ends: left the path sideways or backed past the start.")
    return "\n\n".join(["### Slope env screen: how each run's training episodes ended, window by window",
                        markdown_table(headers, body), note])


def screen_runs(loaded: Sequence[Run]) -> list[tuple[int, str, str, Run]]:
    """Every run of the screen with its references, per seed: (budget, role — bundle, gaitlab or row —,
    label, run), the references first."""
    found = []
    for budget, bundle, gaitlab, members in screen_groups(loaded):
        found += [(budget, role, ROLES[role], run) for role, run in (("bundle", bundle), ("gaitlab", gaitlab))
                  if run is not None]
        found += [(budget, "row", row_label(run), run) for run in members]
    return found


def screen_curves(loaded: Sequence[Run], bucket_steps: int = CURVE_BUCKET_STEPS) -> list[dict[str, Any]]:
    """Per screen run and reference: its ``role`` (bundle, gaitlab or row), ``label``, ``seed`` and
    ``curve``, the mean final x of its training episodes per ``bucket_steps`` up to the screen's
    budget (columns from_timesteps, mean_final_x_m)."""
    curves = []
    for budget, role, label, run in screen_runs(loaded):
        episodes = episodes_until(run, budget).copy()
        episodes["from_timesteps"] = (episodes["timesteps"] // bucket_steps) * bucket_steps
        curve = (episodes.groupby("from_timesteps", as_index=False)["x_m"].mean()
                 .rename(columns={"x_m": "mean_final_x_m"}))
        curves.append({"role": role, "label": label, "seed": run.seed, "run": run.name, "curve": curve})
    return curves


__all__ = ["ESCAPE_FELL_SHARE", "HISTORY_WINDOW_STEPS", "SCREEN_EXPERIMENT", "STOOD_TIME_LIMIT_SHARE",
           "WINDOW_STEPS", "episode_ends", "escaped", "history_markdown", "kept_share", "ppo_settings",
           "row_label", "screen_curves", "screen_groups", "screen_history", "screen_markdown", "screen_rows",
           "screen_runs", "seed_summary", "seed_summary_markdown", "stood", "time_limit_steps", "window_numbers"]
