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


def _larger_study(path):
    study = _study(path)
    for repeat in (1, 2, 5, 10, 1, 2):
        study.enqueue_trial({"control.action_repeat": repeat, "train.n_envs": 4})
    study.optimize(lambda t: 0.5 * t.suggest_categorical("control.action_repeat", [1, 2, 5, 10])
                   + 0.01 * t.suggest_categorical("train.n_envs", [1, 4, 16]), n_trials=6)
    return study


def test_the_table_lists_each_setting_once_best_first(tmp_path):
    _study(tmp_path / "study.db")
    frame = trials_frame(load_study(tmp_path / "study.db"))
    assert frame["score_m"].tolist() == [5.16, 2.5 + 0.16, 1.04, 0.51]
    assert frame["runs_of_setting"].tolist() == [2, 1, 1, 1]


def test_the_report_writes_the_table_and_an_importance_chart(tmp_path):
    table, chart = report(_larger_study(tmp_path / "study.db"), tmp_path / "out")
    text = table.read_text()
    assert "| 3 | complete | 5.16 | 10 | 16 | 2 |" in text
    importances = text.split("Importances")[1]
    assert importances.index("control.action_repeat") < importances.index("train.n_envs")  # the one that matters first
    assert chart is not None and chart.stat().st_size > 1000


def test_too_few_trials_give_the_table_without_importances(tmp_path):
    table, chart = report(_study(tmp_path / "study.db"), tmp_path / "out")
    assert chart is None and "Importances" not in table.read_text()
