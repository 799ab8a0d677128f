"""One-off: ``gait_summary.csv`` for the CPG evaluations whose trace.csv is not committed.

    python -m analysis.backfill_gait_summaries            # reads analysis/out, writes under multirun/

Run once, on the tables as built before the summaries were committed: the tables built since
have no carried rows (``git show <that commit>^:analysis/out/gaits.csv`` gives the old ones).

Before evaluation wrote ``gait_summary.csv``, the gait tables kept such an evaluation's row from
their previous build (``carried`` true in analysis/out/gaits.csv and terrain_gaits.csv). Those
rows were computed from the evaluations' traces when the traces were on the machine that built
the tables; this script turns them into files the runs own: for each carried row of gaits.csv
it writes ``<run dir>/eval*/gait_summary.csv`` with the gait columns of that row and the
flat-versus-ramp columns of its terrain_gaits.csv row (empty when it has none). The numbers are
the tables' (six significant digits), not recomputed: their traces are not here.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any, Optional, Sequence

import pandas as pd

from analysis.collect import DEFAULT_OUT, DEFAULT_ROOTS
from gaitlab import gaits
from gaitlab.runs import RunPaths

Key = tuple[str, str]  # (run_dir, policy)


def carried_rows(csv: Path) -> dict[Key, dict[str, Any]]:
    """The carried rows of a gait table's CSV by (run_dir, policy); an evaluation listed under
    several tables must have the same trace columns in each."""
    table = pd.read_csv(csv, keep_default_na=False, na_values=[""])
    found: dict[Key, dict[str, Any]] = {}
    for row in table[table["carried"].astype(bool)].to_dict("records"):
        key = (str(row["run_dir"]), str(row["policy"]))
        if key in found and not _same_measurements(found[key], row):
            raise ValueError(f"{csv}: {key} has different gait columns in two rows")
        found.setdefault(key, row)
    return found


def eval_dir(base: Path, row: dict[str, Any]) -> Path:
    """The evaluation directory of a gait-table row: ``eval_<policy>/`` when its run name says
    so, else ``eval/``."""
    extra = str(row["run"]).endswith(f" (eval_{row['policy']})")
    return RunPaths(base / str(row["run_dir"])).eval_dir(str(row["policy"]) if extra else None)


def summary_of(gait: dict[str, Any], terrain: Optional[dict[str, Any]]) -> dict[str, Any]:
    """The gait_summary.csv row of a gaits.csv row and its terrain_gaits.csv row (or None)."""
    row = {name: gait[name] for name in gaits.GAIT_COLUMNS}
    row["on_bounds"] = "" if pd.isna(row["on_bounds"]) else row["on_bounds"]
    row["traced_reached_goal"] = bool(row["traced_reached_goal"])
    measured = {name: terrain[name] for name in gaits.TERRAIN_COLUMNS} if terrain else {}
    return row | {name: measured.get(name) for name in gaits.TERRAIN_COLUMNS}


def backfill(out: Path, base: Path) -> list[Path]:
    """Write the gait_summary.csv of every carried row of ``out``/gaits.csv under ``base``."""
    gait_rows = carried_rows(out / "gaits.csv")
    terrain_rows = carried_rows(out / "terrain_gaits.csv")
    if unmatched := sorted(set(terrain_rows) - set(gait_rows)):
        raise ValueError(f"carried terrain rows without a carried gaits row: {unmatched}")
    written = []
    for key, row in gait_rows.items():
        directory = eval_dir(base, row)
        if not (directory / "trials.csv").exists() or (directory / "trace.csv").exists():
            raise FileNotFoundError(f"{directory}: expected trials.csv and no trace.csv for {key}")
        if (directory / gaits.FILE_NAME).exists():
            raise FileExistsError(f"{directory / gaits.FILE_NAME} exists already")
        written.append(gaits.write_summary(summary_of(row, terrain_rows.get(key)), directory))
    return written


def _same_measurements(a: dict[str, Any], b: dict[str, Any]) -> bool:
    return all(a[name] == b[name] or (pd.isna(a[name]) and pd.isna(b[name])) for name in gaits.GAIT_COLUMNS)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="the tables holding the carried rows")
    parser.add_argument("--base", type=Path, default=DEFAULT_ROOTS[0], help="the root their run_dir is relative to")
    args = parser.parse_args(argv)
    written = backfill(args.out, args.base)
    for path in written:
        print(path)
    print(f"analysis: {len(written)} gait_summary.csv written", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
