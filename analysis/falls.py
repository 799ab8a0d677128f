"""Falls by terrain (slope reproduction): where on the path do failed slope trials end?

Each failed trial (``reached_goal`` false in trials.csv) is placed by the base's final x
(``final_x_m``) against the terrain changes of the path it walked: within ``margin_m`` of a
platform->ramp change it ended at a *ramp start*, within ``margin_m`` of a ramp->platform change
at a *ramp end* (either side of the change, the nearer change deciding), else in the *ramp
middle*, on a *platform*, or on the *start pad* (before the first ramp). How it ended is counted
beside: it fell (trials.csv's ``fell``), or it *left the path*: it did not fall and its final |y|
is past ``env.corridor_half_width_m`` (the slope path's edge), which ends a trial; the rest ran
out of time or walked backwards.

The path is regenerated exactly: ``LocomotionEnv.reset(seed)`` seeds gymnasium's RNG with the
trial's seed (trials.csv's ``seed``) and draws the path from it first (``terrain.slope_path``,
with ``env.terrain`` of config.yaml, which evaluation never overrides; segment lengths do not
depend on the ramp pitch range, so an evaluation's ramp-pitch randomisation leaves them as they
are). The recorded trace of each evaluation (eval/trace.csv, one trial) checks it: the terrain
column must agree with the regenerated path at every step. Where it does not, only the traced
trial is placed, from the terrain changes its trace shows, and the other failed trials of that
run are counted as *unplaced*.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any, Optional, Sequence

import numpy as np
import pandas as pd

from analysis.collect import Run
from analysis.grouping import Group
from analysis.formatting import markdown_table, provenance, seeds_text
from gaitlab.gaits import RAMP  # trace.csv's terrain column

FALL_MARGIN_M = 0.5
START_PAD, RAMP_START, RAMP_MIDDLE, RAMP_END = "start pad", "ramp start", "ramp middle", "ramp end"
PLATFORM = "platform"
PLACES = (START_PAD, RAMP_START, RAMP_MIDDLE, RAMP_END, PLATFORM)
UNPLACED = "unplaced"
TRACE_X_TOLERANCE_M = 1e-4  # trace.csv keeps 6 significant digits: steps this close to a change may read either kind
TRACE_MATCH_TOLERANCE = 1e-3  # |x| [m] and |t| [s] between a trial's end and the trace's last step
OFF_PATH_TOLERANCE_M = 1e-4  # trials.csv keeps final_y_m to 0.1 mm


@dataclass(frozen=True)
class Change:
    """A terrain change along the path at ``x_m``: ``lower`` kind before it (smaller x), ``upper`` after."""

    x_m: float
    lower: str
    upper: str

    @property
    def place(self) -> str:
        """The place a trial ending near this change has: ramp start or ramp end."""
        return RAMP_START if self.upper == RAMP else RAMP_END


def path_changes(segments: Sequence[Any]) -> list[Change]:
    """The terrain changes of a path of ``terrain.Segment``s (where consecutive kinds differ)."""
    return [Change(after.start_x_m, before.kind, after.kind)
            for before, after in zip(segments, segments[1:]) if before.kind != after.kind]


def trace_changes(trace: pd.DataFrame) -> list[Change]:
    """The terrain changes a trace shows: between consecutive steps whose terrain differs, at the
    midpoint of their x, oriented by x (a backward crossing gives the same change)."""
    x, kind = trace["x_m"].to_numpy(dtype=float), trace["terrain"].astype(str).to_numpy()
    changes = []
    for i in np.flatnonzero(kind[1:] != kind[:-1]):
        forward = x[i + 1] >= x[i]
        lower, upper = (kind[i], kind[i + 1]) if forward else (kind[i + 1], kind[i])
        changes.append(Change(float((x[i] + x[i + 1]) / 2), str(lower), str(upper)))
    return changes


def place_of(x_m: float, changes: Sequence[Change], margin_m: float = FALL_MARGIN_M) -> str:
    """Where on the path a trial ending at ``x_m`` ended (one of :data:`PLACES`)."""
    near = [c for c in changes if abs(x_m - c.x_m) <= margin_m]
    if near:
        return min(near, key=lambda c: abs(x_m - c.x_m)).place
    behind = [c for c in changes if c.x_m <= x_m]
    if not behind:
        return START_PAD
    return RAMP_MIDDLE if max(behind, key=lambda c: c.x_m).upper == RAMP else PLATFORM


def regenerated_path(terrain_cfg: dict[str, Any], seed: int) -> tuple[Any, ...]:
    """The slope path (``terrain.Segment``s) that an evaluation trial with ``seed`` walked."""
    from gymnasium.utils import seeding

    from gaitlab.sim import terrain  # imports pybullet (the path description itself is pure numpy)

    rng, _ = seeding.np_random(int(seed))  # what gymnasium's Env.reset(seed=seed) sets as np_random
    return terrain.slope_path(rng, SimpleNamespace(**terrain_cfg))


def path_matches_trace(segments: Sequence[Any], trace: pd.DataFrame) -> bool:
    """Whether the trace's terrain column is the regenerated path's kind at every step (steps within
    :data:`TRACE_X_TOLERANCE_M` of a change excepted)."""
    from gaitlab.sim import terrain

    x = trace["x_m"].to_numpy(dtype=float)
    expected = terrain.kinds_at(segments, x)
    changes = np.array([c.x_m for c in path_changes(segments)])
    near = (np.abs(x[:, None] - changes[None, :]) < TRACE_X_TOLERANCE_M).any(axis=1) if len(changes) else False
    return bool(np.all((expected == trace["terrain"].astype(str).to_numpy()) | near))


def traced_trial(trials: pd.DataFrame, trace: pd.DataFrame) -> Optional[Any]:
    """Index in ``trials`` of the trial the trace recorded (its end matches the trace's last step), or None."""
    if trace.empty:
        return None
    last = trace.iloc[-1]
    gap_x = (trials["final_x_m"] - float(last["x_m"])).abs()
    gap_t = (trials["duration_s"] - float(last["t_s"])).abs()
    matching = gap_x[(gap_x <= TRACE_MATCH_TOLERANCE) & (gap_t <= TRACE_MATCH_TOLERANCE)]
    return None if matching.empty else matching.idxmin()


@dataclass
class RunPlaces:
    """Where one run's failed trials ended."""

    trials: int
    places: list[str]  # one per failed trial, in trial order
    fell: int  # failed trials that ended in a fall (trials.csv's fell)
    checked: Optional[bool]  # the recorded trace agreed with the regenerated path (None: no trace to check)
    off_path: int = 0  # failed trials that did not fall and ended beyond the corridor (they left the path)


def corridor_of(run: Run) -> Optional[float]:
    """The half-width [m] beyond which the run's evaluation trials ended (None: no corridor ended them)."""
    if run.get("eval.ignore_corridor", False):
        return None
    half_width = run.get("env.corridor_half_width_m")
    return None if half_width is None else float(half_width)


def left_the_path(failed: pd.DataFrame, half_width_m: Optional[float]) -> int:
    """Failed trials that did not fall and ended beyond the corridor: the env ends a trial the step
    |y| passes ``half_width_m``, so its final |y| is past it (trials.csv rounds to 0.1 mm)."""
    if half_width_m is None or failed.empty:
        return 0
    beyond = failed["final_y_m"].abs() >= half_width_m - OFF_PATH_TOLERANCE_M
    return int((beyond & ~failed["fell"].astype(bool)).sum())


def run_places(run: Run, margin_m: float = FALL_MARGIN_M) -> RunPlaces:
    """Place every failed trial of one slope run's evaluation (see the module docstring)."""
    trials = run.trials()
    failed = trials[~trials["reached_goal"].astype(bool)]
    terrain_cfg = run.get("env.terrain")
    if not isinstance(terrain_cfg, dict):
        raise ValueError(f"{run.name}: config.yaml has no env.terrain section; cannot regenerate its slope paths")
    trace_file = run.eval_dir / "trace.csv"
    trace = run.trace() if trace_file.exists() else None
    traced = traced_trial(trials, trace) if trace is not None else None
    checked = None
    if traced is not None:
        checked = path_matches_trace(regenerated_path(terrain_cfg, trials.at[traced, "seed"]), trace)
    fell = int(failed["fell"].astype(bool).sum())
    off_path = left_the_path(failed, corridor_of(run))
    if checked is False:
        print(f"analysis: {run.name}: the recorded trace disagrees with the slope path regenerated from its seed; "
              f"placing only the traced trial", file=sys.stderr)
        own = place_of(float(trace["x_m"].iloc[-1]), trace_changes(trace), margin_m)
        return RunPlaces(len(trials), [own if index == traced else UNPLACED for index in failed.index], fell, checked,
                         off_path)
    places = [place_of(float(row.final_x_m), path_changes(regenerated_path(terrain_cfg, row.seed)), margin_m)
              for row in failed.itertuples()]
    return RunPlaces(len(trials), places, fell, checked, off_path)


def falls_row(group: Group, margin_m: float = FALL_MARGIN_M) -> dict[str, Any]:
    """Failed trials of one group (table, method, algorithm, evaluation policy), pooled over seeds, per place."""
    placed = [run_places(run, margin_m) for run in group.runs]
    places = [place for one in placed for place in one.places]
    failed = len(places)
    row: dict[str, Any] = {
        "table": group.table, "method": group.key, "algo": group.algo, "label": group.label, "split": group.split,
        "policy": group.policy, "model": group.model, "seeds": seeds_text(group.seeds), "n_seeds": len(group.runs),
        "trials": sum(one.trials for one in placed), "failed": failed,
        "fell": sum(one.fell for one in placed), "off_path": sum(one.off_path for one in placed), "margin_m": margin_m,
    }
    for place in (*PLACES, UNPLACED):
        count = places.count(place)
        column = place.replace(" ", "_")
        row[column] = count
        row[f"{column}_fraction"] = count / failed if failed else math.nan
    row["traces_checked"] = sum(one.checked is True for one in placed)
    row["traces_disagreeing"] = sum(one.checked is False for one in placed)
    row.update(provenance(group))
    return row


def is_slope(group: Group) -> bool:
    """Whether a group holds slope training runs (not Table 3.2's VAE runs)."""
    return group.table != "table_3_2" and all(run.get("env.name") == "slope" for run in group.runs)


def falls_rows(groups: Sequence[Group], margin_m: float = FALL_MARGIN_M) -> list[dict[str, Any]]:
    """One row per slope group, in the order given; [] without slope runs."""
    return [falls_row(group, margin_m) for group in groups if is_slope(group)]


def _count(row: dict[str, Any], column: str) -> str:
    count, fraction = row[column], row[f"{column}_fraction"]
    return f"{count} ({100 * fraction:.0f}%)" if math.isfinite(fraction) else str(count)


def falls_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """Markdown of the falls-by-terrain table."""
    headers = ["Table", "Method", "Eval policy", "Seeds", "Trials", "Failed (fell / left the path)",
               *(place.capitalize() for place in PLACES), "Unplaced"]
    columns = [place.replace(" ", "_") for place in (*PLACES, UNPLACED)]
    body = [[r["table"], r["label"], f"{r['policy']}, {r['model']} model", r["seeds"], str(r["trials"]),
             f"{r['failed']} ({r['fell']} / {r['off_path']})", *(_count(r, column) for column in columns)]
            for r in rows]
    margin = rows[0]["margin_m"] if rows else FALL_MARGIN_M
    checked, disagreeing = sum(r["traces_checked"] for r in rows), sum(r["traces_disagreeing"] for r in rows)
    note = (
        f"Failed trials (reached_goal false; in brackets those that fell, and those that left the path: did not "
        f"fall and ended beyond env.corridor_half_width_m, the path's edge, which ends a trial) of every slope "
        f"evaluation, seeds pooled, "
        f"placed by the base's final x (trials.csv's final_x_m) on the path the trial walked: ramp start / ramp end "
        f"within {margin:g} m (either side) of a platform->ramp / ramp->platform change, the nearer change deciding; "
        f"else ramp middle, platform, or start pad (before the first ramp). Percentages are of the failed trials. "
        f"Paths are regenerated from each trial's seed and config.yaml's env.terrain, as LocomotionEnv.reset(seed) "
        f"draws them; the recorded trace (eval*/trace.csv, one trial per evaluation) of {checked} run evaluation(s) "
        f"agreed with its regenerated path at every step"
    )
    if disagreeing:
        note += (f", {disagreeing} disagreed: there only the traced trial is placed (from the terrain changes its "
                 f"trace shows) and the run's other failed trials are unplaced")
    return "\n\n".join(["### Falls by terrain: where failed slope trials end", markdown_table(headers, body),
                        note + "."])


__all__ = ["FALL_MARGIN_M", "PLACES", "corridor_of", "falls_markdown", "falls_rows", "left_the_path", "place_of",
           "run_places"]
