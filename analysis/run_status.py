"""How far the runs the open issues ask for have got (``analysis/planned_runs.yaml``).

    python analysis/run_status.py            # -> analysis/out/run_status.md and .csv, and stdout
    python -m analysis.run_status            # the same, as a module (from the repository root)

Every run directory under the roots (finished or not: any directory with ``meta.json`` and
``config.yaml``) is matched to a planned cell by its config: ``experiment_name``, ``env.name``,
``method.name``, ``algo.name`` and ``seed`` (and ``variant``, the ablation row, where the cell names
one). A cell shows its furthest run: evaluated (``done``),
trained but not evaluated, or resumable from its newest checkpoint, with the training hours left
at the mean speed of the runs of the same env, vision setting and algorithm measured here, and
how its training episodes ended over its last 250,000 timesteps (``train/monitor.csv``), so a
run that spans sessions shows whether it is learning before it is evaluated.
"""

from __future__ import annotations

import argparse
import functools
import itertools
import statistics
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Optional, Sequence

import pandas as pd
import yaml

if __name__ == "__main__" and not __package__:  # started as a file: rerun as `python -m analysis.run_status`
    from as_module import rerun_as_module  # noqa: E402  (this file's folder, analysis/, is sys.path[0])
    rerun_as_module(__file__)

from analysis.collect import DEFAULT_OUT, DEFAULT_ROOTS  # noqa: E402
from analysis.formatting import fmt_int, markdown_table  # noqa: E402
from analysis.studies.slope_screen import window_numbers  # noqa: E402
from gaitlab import runs  # noqa: E402

PLAN = Path(__file__).resolve().parent / "planned_runs.yaml"
CELL_KEYS = ("experiment", "env", "method", "algo", "seed", "variant")
TRAINING_WINDOW_STEPS = 250_000


@dataclass(frozen=True)
class Cell:
    """One planned run."""

    issue: int
    title: str
    experiment: str
    env: str
    method: str
    algo: str
    seed: int
    variant: Optional[str] = None  # the ablation row (config's ``variant``); None: any


@dataclass
class RunState:
    """What a run directory says about its progress."""

    root: Path
    experiment: str
    env: str
    vision: bool
    method: str
    algo: str
    seed: int
    variant: str
    done: bool
    status: str
    timesteps: int  # what a resume starts from: the newest checkpoint, or the trained steps
    budget: int
    steps_per_s: Optional[float]
    evaluations: dict[str, dict[str, Any]]
    training: Optional[dict[str, float]] = None  # :func:`training_window` of its monitor

    @property
    def key(self) -> tuple[str, str, str, str, int]:
        return (self.experiment, self.env, self.method, self.algo, self.seed)


def _as_list(value: Any) -> list[Any]:
    return list(value) if isinstance(value, (list, tuple)) else [value]


def load_plan(path: Path = PLAN) -> list[Cell]:
    """The planned cells, in the file's order; a malformed entry is a ValueError naming it."""
    entries = yaml.safe_load(path.read_text()) or []
    cells: list[Cell] = []
    for number, entry in enumerate(entries, start=1):
        missing = [key for key in ("issue", "title", "experiment", "env", "method", "seed") if key not in entry]
        unknown = sorted(set(entry) - {"issue", "title", *CELL_KEYS})
        if missing or unknown:
            raise ValueError(f"{path}: entry {number} ({entry.get('title', '?')}): "
                             + (f"missing {', '.join(missing)}" if missing else f"unknown keys {', '.join(unknown)}")
                             + f"; each entry takes issue, title and {', '.join(CELL_KEYS)}")
        for env, method, algo, variant, seed in itertools.product(
                _as_list(entry["env"]), _as_list(entry["method"]), _as_list(entry.get("algo", "ppo")),
                _as_list(entry.get("variant")), _as_list(entry["seed"])):
            cells.append(Cell(int(entry["issue"]), str(entry["title"]), str(entry["experiment"]), str(env),
                              str(method), str(algo), int(seed), variant))
    return cells


def _get(config: dict[str, Any], dotted: str, default: Any = None) -> Any:
    node: Any = config
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return default
        node = node[part]
    return node


def training_window(root: Path, window: int = TRAINING_WINDOW_STEPS) -> Optional[dict[str, float]]:
    """How the run's training episodes that ended in its last ``window`` logged timesteps ended
    (:func:`analysis.studies.slope_screen.window_numbers`, plus ``to_timesteps``); None without episodes."""
    monitor = runs.RunPaths(root).monitor
    episodes = runs.load_monitor(root) if monitor.is_file() and monitor.stat().st_size else None
    if episodes is None or episodes.empty or "timesteps" not in episodes:
        return None
    end = int(episodes["timesteps"].max())
    return {**window_numbers(episodes, end, window), "to_timesteps": end}


def read_run(root: Path) -> Optional[RunState]:
    """The state of the run in ``root`` (None when it is not a training run)."""
    config, meta = runs.read_config(root), runs.read_meta(root)
    if _get(config, "task") != "train":
        return None
    checkpoint = runs.latest_checkpoint(root)
    timesteps = max(int(meta.get("timesteps_done") or 0), checkpoint[0] if checkpoint else 0)
    evaluations = meta.get("evaluations") or ({meta["evaluation"]["policy"]: meta["evaluation"]}
                                              if (meta.get("evaluation") or {}).get("policy") else {})
    return RunState(
        root=root, experiment=str(_get(config, "experiment_name", "")), env=str(_get(config, "env.name", "")),
        vision=bool(_get(config, "env.vision", False)), method=str(_get(config, "method.name", "")),
        algo=str(_get(config, "algo.name", "ppo")), seed=int(_get(config, "seed", 0)),
        variant=str(_get(config, "variant", "default")), done=runs.is_done(root),
        status=str(meta.get("status", "")), timesteps=timesteps,
        budget=int(meta.get("total_timesteps") or _get(config, "train.total_timesteps", 0) or 0),
        steps_per_s=float(meta["mean_steps_per_s"]) if meta.get("mean_steps_per_s") else None,
        evaluations=evaluations, training=training_window(root))


def scan_runs(roots: Iterable[Path]) -> list[RunState]:
    """Every training run directory under ``roots`` (``.hydra`` copies skipped)."""
    found = []
    for base in roots:
        for meta in sorted(Path(base).rglob("meta.json")):
            if ".hydra" in meta.parts or not (meta.parent / "config.yaml").exists():
                continue
            state = read_run(meta.parent)
            if state is not None:
                found.append(state)
    return found


def _rank(state: RunState, base: Optional[Path]) -> tuple[bool, bool, bool, int]:
    """Furthest first, preferring the preset's own sweep directory (``<root>/<experiment>/``) over a
    copy filed elsewhere (``budget_1e7/`` holds Table 4.7's run extended past its budget)."""
    own = base is not None and state.root.is_relative_to(base / state.experiment)
    return (own, state.done, state.status == "trained", state.timesteps)


def speed_for(env: str, vision: bool, algo: str, measured: Sequence[RunState]) -> tuple[Optional[float], bool]:
    """Mean training steps/s of the measured runs of this env, vision setting and algorithm, and
    whether it is exact; else of this algorithm on this env, else anywhere (an estimate)."""
    for exact, same in ((True, lambda s: (s.env, s.vision, s.algo) == (env, vision, algo)),
                        (False, lambda s: (s.env, s.algo) == (env, algo)),
                        (False, lambda s: s.algo == algo)):
        speeds = [s.steps_per_s for s in measured if s.steps_per_s and same(s)]
        if speeds:
            return statistics.fmean(speeds), exact
    return None, False


def _evaluation_text(state: RunState) -> str:
    parts = []
    for policy, summary in sorted(state.evaluations.items()):
        rate, trials = summary.get("success_rate"), summary.get("trials")
        if rate is None or not trials:
            continue
        parts.append(f"{policy} {round(rate * trials)}/{trials}, {summary.get('mean_final_x_m', float('nan')):.2f} m")
    return "; ".join(parts) or "—"


def _training_text(numbers: Optional[dict[str, float]]) -> str:
    if not numbers:
        return "—"
    return (f"to {numbers['to_timesteps']:,}: {numbers['episodes']} episodes, {numbers['mean_final_x_m']:.2f} m "
            f"(farthest {numbers['max_final_x_m']:.2f}), {100 * numbers['fell_share']:.0f} % fell, "
            f"{100 * numbers['reached_goal_share']:.0f} % at the goal")


def status_rows(cells: Sequence[Cell], states: Sequence[RunState], planned: dict[Cell, tuple[int, bool]],
                base: Optional[Path] = None) -> list[dict[str, Any]]:
    """One row per planned cell: its furthest run's state, or not started; ``planned`` holds each
    cell's preset budget and vision setting."""
    rows = []
    for cell in cells:
        matches = [s for s in states if s.key == (cell.experiment, cell.env, cell.method, cell.algo, cell.seed)
                   and cell.variant in (None, s.variant)]
        state = max(matches, key=lambda s: _rank(s, base), default=None)
        budget, vision = planned[cell]
        row: dict[str, Any] = {"issue": cell.issue, "title": cell.title, "experiment": cell.experiment,
                               "variant": cell.variant or "", "env": cell.env, "method": cell.method,
                               "algo": cell.algo, "seed": cell.seed,
                               "state": "not started", "run_dir": "", "timesteps": 0, "budget": budget,
                               "evaluation": "—", "training": "—"}
        if state is not None:
            if state.done:
                label = "evaluated"
            elif state.status == "trained" or (state.budget and state.timesteps >= state.budget):
                label = "trained, not evaluated"
            else:
                label = f"resumable at {state.timesteps:,}" if state.timesteps else "started, no checkpoint"
            budget, vision = (state.budget or budget), state.vision
            row.update(state=label, run_dir=str(state.root.relative_to(base)) if base else str(state.root),
                       timesteps=state.timesteps, budget=budget, evaluation=_evaluation_text(state),
                       training=_training_text(state.training))
        left = 0 if row["state"] == "evaluated" else max(budget - row["timesteps"], 0)
        speed, exact = speed_for(cell.env, vision, cell.algo, states)
        row["hours_left"] = left / speed / 3600.0 if (left and speed) else (0.0 if not left else None)
        row["speed_estimated"] = bool(left and speed and not exact)
        rows.append(row)
    return rows


def _hours(row: dict[str, Any]) -> str:
    if row["hours_left"] is None:
        return "N/A"
    if row["hours_left"] == 0:
        return "—"
    return ("≈ " if row["speed_estimated"] else "") + f"{row['hours_left']:.1f}"


def status_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """The status table, with the training hours still to run per issue."""
    table = markdown_table(
        ["Issue", "Runs", "Method", "Algo", "Seed", "State", "Timesteps", "Budget",
         f"Training episodes, last {TRAINING_WINDOW_STEPS:,} steps (mean final x)", "Evaluation (success, mean final x)",
         "Training h left"],
        [[str(r["issue"]), r["title"] + (f" (`ablation={r['variant']}`)" if r["variant"] else ""), r["method"],
          r["algo"], str(r["seed"]), r["state"], fmt_int(r["timesteps"]),
          fmt_int(r["budget"]), r["training"], r["evaluation"],
          _hours(r)] for r in rows])
    totals = []
    for issue in sorted({r["issue"] for r in rows}):
        mine = [r for r in rows if r["issue"] == issue]
        known = [r["hours_left"] for r in mine if r["hours_left"] is not None]
        totals.append(f"issue {issue}: {sum(r['state'] == 'evaluated' for r in mine)} of {len(mine)} evaluated, "
                      f"{sum(known):.1f} h of training left in the {len(known)} cells with a measured speed")
    note = ("One row per run the open issues ask for (`analysis/planned_runs.yaml`), matched to run directories by "
            "experiment_name, env, method, algorithm and seed (and the ablation row where one is named); a cell shows its furthest run. Timesteps: where a "
            "resume starts (the newest checkpoint) or the trained steps. Training episodes: those of train/monitor.csv "
            f"that ended in the last {TRAINING_WINDOW_STEPS:,} timesteps it logged (a live run's go past its "
            "checkpoint). Training h left: the budget still to train "
            "at the mean steps/s (meta.json) of this env's runs with the same vision setting and algorithm, on this "
            "machine, one run per core (≈: no such run measured yet, the same algorithm on this env or elsewhere); evaluation (about 40 min for 50 trials of three policies on slope) not "
            "included. " + "; ".join(totals) + ".")
    return "### Run status: the runs the open issues ask for\n\n" + table + "\n\n" + note


def planned_setup(cell: Cell) -> tuple[int, bool]:
    """The budget and vision setting the cell's preset composes to (``conf/``, as the command would)."""
    return _composed_setup(cell.experiment, cell.env, cell.method, cell.algo, cell.variant)


@functools.lru_cache(maxsize=None)
def _composed_setup(experiment: str, env: str, method: str, algo: str, variant: Optional[str] = None) -> tuple[int, bool]:
    from gaitlab.config import load_config

    overrides = [f"experiment={experiment}", f"env={env}", f"method={method}", f"algo={algo}"]
    cfg = load_config(overrides + ([f"ablation={variant}"] if variant else []))
    return int(cfg.train.total_timesteps), bool(cfg.env.vision)


def build_status(roots: Sequence[Path], plan: Path = PLAN) -> tuple[str, list[dict[str, Any]]]:
    """The status markdown and rows for the plan against the runs under ``roots``."""
    states = scan_runs(roots)
    base = Path(roots[0]) if len(roots) == 1 else None
    cells = load_plan(plan)
    rows = status_rows(cells, states, {cell: planned_setup(cell) for cell in cells}, base)
    return status_markdown(rows), rows


def main(argv: Optional[Sequence[str]] = None) -> int:
    """CLI entry: print the status table and write it to ``--out``."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("roots", nargs="*", type=Path, default=list(DEFAULT_ROOTS),
                        help="directories searched for run directories (default: the repository's multirun/)")
    parser.add_argument("--plan", type=Path, default=PLAN, help=f"the planned runs (default {PLAN.name})")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output directory (analysis/out)")
    args = parser.parse_args(argv)
    if not args.plan.is_file():
        parser.error(f"--plan: {args.plan} does not exist; pass a YAML list of planned runs (see {PLAN})")
    try:
        markdown, rows = build_status(args.roots, args.plan)
    except ValueError as error:
        parser.error(str(error))
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "run_status.md").write_text(markdown + "\n")
    pd.DataFrame(rows).to_csv(args.out / "run_status.csv", index=False, float_format="%.6g")
    sys.stdout.write(markdown + "\n")
    print(f"analysis: run status written to {args.out}", file=sys.stderr)
    return 0


__all__ = ["Cell", "RunState", "build_status", "load_plan", "read_run", "scan_runs", "speed_for", "status_markdown",
           "status_rows", "training_window"]


if __name__ == "__main__":
    sys.exit(main())
