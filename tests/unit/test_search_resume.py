"""A search resumed after a stop queues each setting it left running once, and never one it has."""

import optuna

from gaitlab.search import requeue_stopped_trials


def test_stopped_trials_are_queued_once_and_finished_settings_never(tmp_path):
    study = optuna.create_study(study_name="s", storage=f"sqlite:///{tmp_path / 's.db'}", direction="maximize")
    study.enqueue_trial({"control.action_repeat": 5})
    done = study.ask()
    done.suggest_categorical("control.action_repeat", [1, 2, 5, 10])
    study.tell(done, 1.0)  # setting 5 finished
    for repeat in (5, 2, 2):  # left running by a stopped sweep: 5 again, and 2 twice
        study.enqueue_trial({"control.action_repeat": repeat})
        study.ask().suggest_categorical("control.action_repeat", [1, 2, 5, 10])
    assert requeue_stopped_trials(study) == [{"control.action_repeat": 2}]
    states = [t.state for t in study.get_trials(deepcopy=False)]
    assert states.count(optuna.trial.TrialState.FAIL) == 3 and states.count(optuna.trial.TrialState.WAITING) == 1
    assert requeue_stopped_trials(study) == []  # a second start finds nothing left running
