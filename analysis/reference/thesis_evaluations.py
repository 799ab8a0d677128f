"""What the thesis's own 50-trial evaluations say: summaries of the ``performance/*.npy`` files
the author committed (IgnacioDassori/Quadruped, 965162e: d6d5d8d's files and the run outputs
committed two minutes later), matched against Tables 4.3, 4.5, 4.7.

Each evaluation left two arrays: ``<run>_last_pos.npy`` (the forward position at the end of
each trial, capped at the 10 m goal) and ``<run>_finish_time.npy`` (for each trial that reached
the goal, the control steps it took). The 50-trial script itself is not published; these files
are what it wrote. A table row is matched when the file reproduces its mean final pose, mean
goal time (steps x 2 ms) and success rate to the printed precision.

    git -C <mirror> archive 965162e performance | tar -x -C /tmp/thesis_perf
    python analysis/reference/thesis_evaluations.py --code-dir /tmp/thesis_perf \\
        --out analysis/reference/thesis_evaluations.csv
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Optional, Sequence

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from analysis.formatting import markdown_table  # noqa: E402
from analysis.labels import method_label  # noqa: E402
from analysis.thesis import RL_TABLES  # noqa: E402

CONTROL_DT_S = 1.0 / 500.0
GOAL_M = 10.0
# the recorded end position of a trial that reached the goal lies within 2.5 mm below 10 m (the
# code's goal check and its position differ slightly); every file agrees with its finish count
GOAL_TOLERANCE_M = 0.01


def finish_file(last_pos: Path) -> Path:
    """The finish-time file beside a last-position file (one of the author's names lacks the ``_``)."""
    name = last_pos.name.replace("last_pos", "finish_time").replace("hyperparametersfinish", "hyperparameters_finish")
    return last_pos.with_name(name)


def summarize(last_pos: np.ndarray, finish_steps: Optional[np.ndarray]) -> dict[str, object]:
    """One evaluation's Table-4.x numbers from its two arrays."""
    reached = int(np.sum(last_pos >= GOAL_M - GOAL_TOLERANCE_M))
    finished = None if finish_steps is None else int(len(finish_steps))
    goal_time = float(np.mean(finish_steps)) * CONTROL_DT_S if finished else None
    return {
        "trials": int(len(last_pos)),
        "mean_final_x_m": round(float(np.mean(last_pos)), 2),
        "reached_goal": reached,
        "finish_times": finished,
        "success_rate": round((reached if finished is None else finished) / len(last_pos), 2),
        "mean_goal_time_s": None if goal_time is None else round(goal_time, 2),
        "longest_finish_s": round(float(np.max(finish_steps)) * CONTROL_DT_S, 2) if finished else None,
        "ended_before_2m": int(np.sum(last_pos < 2.0)),
    }


def matching_row(summary: dict[str, object]) -> str:
    """The thesis table row this evaluation reproduces, or ''."""
    for spec in RL_TABLES:
        for method, (pose, goal_time, success) in spec.thesis.items():
            if _reproduces(summary, pose, goal_time, success):
                return f"Table {spec.number} {method_label(method)}"
    return ""


def _reproduces(summary: dict[str, object], pose: float, goal_time: Optional[float], success: float) -> bool:
    """Whether an evaluation's summary gives a thesis row's three numbers to the printed precision."""
    same_time = (goal_time is None and summary["mean_goal_time_s"] is None) or (
        goal_time is not None and summary["mean_goal_time_s"] is not None
        and abs(summary["mean_goal_time_s"] - goal_time) < 0.006
    )
    return abs(summary["mean_final_x_m"] - pose) < 0.006 and abs(summary["success_rate"] - success) < 1e-9 and same_time


def collect(code_dir: Path) -> pd.DataFrame:
    rows = []
    for path in sorted((code_dir / "performance").rglob("*last_pos.npy")):
        last_pos = np.load(path)
        finish = finish_file(path)
        finish_steps = np.load(finish) if finish.exists() else None
        summary = summarize(last_pos, finish_steps)
        rows.append({"file": str(path.relative_to(code_dir)), **summary, "reproduces": matching_row(summary)})
    if not rows:
        raise SystemExit(f"no performance/*last_pos.npy under {code_dir}: extract the code's performance/ folder there")
    return pd.DataFrame(rows)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--code-dir", type=Path, required=True, help="a checkout (or archive) holding performance/")
    parser.add_argument("--out", type=Path, help="write the summaries to this CSV")
    args = parser.parse_args(argv)
    table = collect(args.code_dir)
    table = table[table["trials"] > 1]  # three files hold a single trial: debugging leftovers
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(args.out, index=False)
    cells = [["" if pd.isna(v) else (f"{v:g}" if isinstance(v, float) else str(v)) for v in row]
             for row in table.itertuples(index=False)]
    print(markdown_table(list(table.columns), cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
