"""What a run records of the code that made it: the commit the process loaded at start-up."""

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
