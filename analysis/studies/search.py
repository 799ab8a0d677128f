"""A hyperparameter search's study (``--multirun hparams_search=<name>``): its trials as a table
and the parameters' importances as a bar chart, from the study's SQLite file alone.

    python -m analysis.studies.search multirun/hparams_search/plain_recipe/study.db

writes ``analysis/out/search_<study>.md`` and ``search_<study>.png``. Importances are Optuna's random-forest
(mean decrease in impurity) estimate over the completed trials (eight at least); pruned trials are listed with the
score they had reached, and a setting tried twice (queued again after an interruption) once.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any, Sequence

import pandas as pd

from analysis.collect import DEFAULT_OUT
from analysis.formatting import markdown_table


def load_study(path: Path, name: str | None = None) -> Any:
    """The Optuna study stored in ``path`` (the only one there, or ``name``)."""
    import optuna

    storage = f"sqlite:///{path.resolve()}"
    names = [s.study_name for s in optuna.get_all_study_summaries(storage)]
    if not names:
        raise SystemExit(f"search: {path} holds no study; run the search first")
    if name is None and len(names) > 1:
        raise SystemExit(f"search: {path} holds several studies ({', '.join(names)}); name one with --study")
    return optuna.load_study(study_name=name or names[0], storage=storage)


def trials_frame(study: Any) -> pd.DataFrame:
    """One row per finished or pruned trial: number, state, score, then its parameters, best first."""
    rows = []
    for trial in study.trials:
        state = trial.state.name.lower()
        if state not in ("complete", "pruned"):
            continue
        score = trial.value if trial.value is not None else (
            trial.intermediate_values[max(trial.intermediate_values)] if trial.intermediate_values else math.nan)
        rows.append({"trial": trial.number, "state": state, "score_m": score, **trial.params})
    frame = pd.DataFrame(rows)
    if frame.empty:
        return frame
    frame = frame.sort_values(["score_m", "trial"], ascending=[False, True], na_position="last")
    # a trial queued again after an interruption reads its finished runs back: one row per setting
    params = [c for c in frame.columns if c not in ("trial", "state", "score_m")]
    repeats = frame.groupby(params, dropna=False)["trial"].transform("count")
    frame = frame.assign(runs_of_setting=repeats).drop_duplicates(subset=params, keep="first")
    return frame.reset_index(drop=True)


# a forest fitted on fewer trials ranks noise; below this the report lists the trials alone
MIN_TRIALS_FOR_IMPORTANCE = 8


def importances(study: Any) -> dict[str, float]:
    """Importance of each parameter over the completed trials (a random forest's mean decrease in impurity; {} with fewer than MIN_TRIALS_FOR_IMPORTANCE)."""
    import optuna

    complete = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    if len(complete) < MIN_TRIALS_FOR_IMPORTANCE:
        return {}
    # optuna 2.x's fANOVA reads sklearn trees in a layout newer sklearn no longer has; the random
    # forest's mean decrease in impurity needs only its feature_importances_
    evaluator = optuna.importance.MeanDecreaseImpurityImportanceEvaluator(seed=0)
    return dict(optuna.importance.get_param_importances(study, evaluator=evaluator))


def draw_importances(values: dict[str, float], title: str, path: Path) -> None:
    """Horizontal bars, most important on top."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(values)[::-1]
    figure, axes = plt.subplots(figsize=(6.5, 0.35 * len(names) + 1.2))
    axes.barh(names, [values[n] for n in names], color="tab:blue")
    axes.set_xlabel("importance (mean decrease in impurity of a random forest on the scores)")
    axes.set_title(title)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def report(study: Any, out: Path) -> tuple[Path, Path | None]:
    """Write the study's table (and, with two or more complete trials, its importance chart)."""
    out.mkdir(parents=True, exist_ok=True)
    frame = trials_frame(study)
    values = importances(study)
    table = out / f"search_{study.study_name}.md"
    lines = [f"# Search `{study.study_name}`", "",
             f"{len(frame)} trials finished or pruned; score: the lower quartile over the search seeds "
             "of the deterministic policy's mean final x (m).", ""]
    if not frame.empty:
        lines += [markdown_table(frame.columns.tolist(), [[_cell(v) for v in row] for row in frame.itertuples(index=False)]), ""]
    if values:
        lines += ["Importances (random-forest mean decrease in impurity): " + ", ".join(f"{k} {v:.2f}" for k, v in values.items()), ""]
    table.write_text("\n".join(lines))
    chart = None
    if values:
        chart = out / f"search_{study.study_name}.png"
        draw_importances(values, f"{study.study_name}: parameter importances ({len(frame)} trials)", chart)
    return table, chart


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return "" if math.isnan(value) else f"{value:.4g}"
    return str(value)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study_db", type=Path, help="a search's study.db (multirun/hparams_search/<name>/study.db)")
    parser.add_argument("--study", default=None, help="the study's name, when the file holds several")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output folder (default analysis/out)")
    args = parser.parse_args(argv)
    if not args.study_db.is_file():
        parser.error(f"{args.study_db} does not exist; a search writes it (python -m gaitlab --multirun hparams_search=...)")
    table, chart = report(load_study(args.study_db, args.study), args.out)
    print(f"wrote {table}" + (f" and {chart}" if chart else f" (importances need {MIN_TRIALS_FOR_IMPORTANCE} complete trials)"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
