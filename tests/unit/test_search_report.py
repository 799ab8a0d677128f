"""analysis.studies.search: a study's table and importances from its SQLite file."""

import optuna

from analysis.studies.search import load_study, report, trials_frame


def _study(path):
    study = optuna.create_study(study_name="toy", storage=f"sqlite:///{path}", direction="maximize")
    for repeat, n_envs in ((1, 1), (2, 4), (5, 16), (10, 16)):
        study.enqueue_trial({"control.action_repeat": repeat, "train.n_envs": n_envs})
    study.enqueue_trial({"control.action_repeat": 10, "train.n_envs": 16})  # queued again after a stop
    study.optimize(lambda t: 0.5 * t.suggest_categorical("control.action_repeat", [1, 2, 5, 10])
                   + 0.01 * t.suggest_categorical("train.n_envs", [1, 4, 16]), n_trials=5)
    return study


def test_the_table_lists_each_setting_once_best_first(tmp_path):
    _study(tmp_path / "study.db")
    frame = trials_frame(load_study(tmp_path / "study.db"))
    assert frame["score_m"].tolist() == [5.16, 2.5 + 0.16, 1.04, 0.51]
    assert frame["runs_of_setting"].tolist() == [2, 1, 1, 1]


def test_the_report_writes_the_table_and_an_importance_chart(tmp_path):
    table, chart = report(_study(tmp_path / "study.db"), tmp_path / "out")
    text = table.read_text()
    assert "| 3 | complete | 5.16 | 10 | 16 | 2 |" in text and "control.action_repeat" in text.split("Importances")[1]
    assert chart is not None and chart.stat().st_size > 1000
