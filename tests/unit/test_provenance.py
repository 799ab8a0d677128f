"""What a run records of the code and the training steps that made it: the commit the process loaded at
start-up, and a best model saved past the checkpoint a run resumed from."""

from gaitlab import runs


def test_provenance_keeps_the_commit_read_at_the_first_call(monkeypatch):
    runs.code_state.cache_clear()
    answers = {"rev-parse": "a" * 40, "status": ""}
    monkeypatch.setattr(runs, "_git", lambda *args: answers[args[0]])
    assert (runs.provenance()["git_commit"], runs.provenance()["git_dirty"]) == ("a" * 40, False)
    answers.update({"rev-parse": "b" * 40, "status": " M gaitlab/app.py"})  # a commit lands mid-sweep
    made_by = runs.provenance()
    assert (made_by["git_commit"], made_by["git_dirty"]) == ("a" * 40, False)
    runs.code_state.cache_clear()  # a new process reads the new state
    assert (runs.provenance()["git_commit"], runs.provenance()["git_dirty"]) == ("b" * 40, True)
    runs.code_state.cache_clear()


def test_outside_a_git_checkout_the_commit_is_unknown(monkeypatch):
    runs.code_state.cache_clear()
    monkeypatch.setattr(runs, "_git", lambda *args: "")
    assert runs.code_state() == (None, False)
    runs.code_state.cache_clear()


def test_a_best_model_saved_past_the_resumed_checkpoint_is_kept_and_marked(tmp_path):
    from gaitlab.runs.lifecycle import note_best_model_past_checkpoint

    paths = runs.RunPaths(tmp_path)
    paths.best_model.write_bytes(b"policy")
    runs.update_meta(tmp_path, best_model={"timesteps": 3_883_008, "ep_rew_mean": 12992.411, "episodes": 100})
    note_best_model_past_checkpoint(paths, 2_981_888)  # the killed process trained on to 4.27e6
    best = runs.read_meta(tmp_path)["best_model"]
    assert best == {"timesteps": 3_883_008, "ep_rew_mean": 12992.411, "episodes": 100,
                    "after_resumed_checkpoint": 2_981_888}
    assert paths.best_model.read_bytes() == b"policy"


def test_a_best_model_from_before_the_checkpoint_is_left_as_it_is(tmp_path):
    from gaitlab.runs.lifecycle import note_best_model_past_checkpoint

    paths = runs.RunPaths(tmp_path)
    paths.best_model.write_bytes(b"policy")
    runs.update_meta(tmp_path, best_model={"timesteps": 2_981_888, "ep_rew_mean": 9000.0, "episodes": 100})
    note_best_model_past_checkpoint(paths, 2_981_888)
    assert "after_resumed_checkpoint" not in runs.read_meta(tmp_path)["best_model"]
    paths.best_model.unlink()  # meta without the file (a run whose best model was deleted): nothing to mark
    runs.update_meta(tmp_path, best_model={"timesteps": 4_000_000, "ep_rew_mean": 9000.0, "episodes": 100})
    note_best_model_past_checkpoint(paths, 2_981_888)
    assert "after_resumed_checkpoint" not in runs.read_meta(tmp_path)["best_model"]
