"""Worker pools fail at once, with the worker's reason, instead of respawning or hanging."""

import multiprocessing
import os

import pytest

from gaitlab.config import ConfigError
from gaitlab.learn.vec_env import WorkerPoolVecEnv
from gaitlab.workers import WorkerError, map_in_workers, worker_context

pytestmark = pytest.mark.timeout(60)


def _square(x: int) -> int:
    return x * x


def _nothing() -> None:
    pass


def _raise_runtime() -> None:
    raise RuntimeError("the GPU driver is on holiday")


def _raise_config() -> None:
    raise ConfigError("run_dir: /nowhere is not a gaitlab run")


def _exit_at_start() -> None:
    os._exit(3)


def _exit_in_task(x: int) -> int:
    os._exit(4)


def test_map_in_workers_returns_every_result():
    results = map_in_workers(_square, range(6), 2, _nothing, what="squares")
    assert sorted(results) == [0, 1, 4, 9, 16, 25]


def test_an_initializer_that_raises_fails_with_its_text_and_the_fix():
    with pytest.raises(WorkerError, match=r"evaluation: RuntimeError: the GPU driver is on holiday; eval.n_workers=1"):
        list(map_in_workers(_square, range(4), 2, _raise_runtime, what="evaluation", fix="eval.n_workers=1"))


def test_a_config_error_in_a_worker_reaches_the_caller_as_itself():
    with pytest.raises(ConfigError, match="is not a gaitlab run"):
        list(map_in_workers(_square, range(4), 2, _raise_config))


@pytest.mark.parametrize("initializer, task", [(_exit_at_start, _square), (_nothing, _exit_in_task)])
def test_a_worker_that_dies_breaks_the_pool_instead_of_being_replaced(initializer, task):
    with pytest.raises(WorkerError, match="a worker process died.*eval.n_workers=1"):
        list(map_in_workers(task, range(4), 2, initializer, what="evaluation", fix="eval.n_workers=1"))


def test_a_start_method_the_standard_library_cannot_find_is_reset(monkeypatch):
    # inside a joblib job the process-wide start method is loky's; children would replay it
    monkeypatch.setattr(multiprocessing.context._default_context, "_actual_context", None)
    monkeypatch.setattr(multiprocessing.context._default_context, "_actual_context",
                        type("Loky", (), {"_name": "loky"})())
    assert multiprocessing.get_start_method() == "loky"
    context = worker_context("forkserver")
    assert context.get_start_method() == "forkserver" and multiprocessing.get_start_method() == "forkserver"
    assert sorted(map_in_workers(_square, range(3), 2, _nothing)) == [0, 1, 4]


def test_worker_context_rejects_a_start_method_it_cannot_give():
    with pytest.raises(ValueError, match="choose one of fork, spawn, forkserver"):
        worker_context("loky")


class _BrokenEnv:
    def __init__(self) -> None:
        raise RuntimeError("URDF not found: laikago.urdf")


def _dying_env():
    import gymnasium as gym
    import numpy as np

    class Dying(gym.Env):
        observation_space = gym.spaces.Box(-1.0, 1.0, (2,))
        action_space = gym.spaces.Box(-1.0, 1.0, (1,))

        def reset(self, *, seed=None, options=None):
            return np.zeros(2, dtype=np.float32), {}

        def step(self, action):
            os._exit(9)

    return Dying()


def test_a_training_env_that_cannot_be_built_fails_with_its_traceback():
    with pytest.raises(WorkerError, match=r"(?s)training env worker \d failed; train.vec_env=dummy.*URDF not found"):
        WorkerPoolVecEnv([_BrokenEnv, _BrokenEnv], n_workers=2)


def test_a_training_env_worker_that_dies_mid_run_fails_with_its_exit_code():
    venv = WorkerPoolVecEnv([_dying_env, _dying_env], n_workers=2)
    try:
        venv.reset()
        with pytest.raises(WorkerError, match=r"training env worker \d died \(exit code 9\); train.vec_env=dummy"):
            venv.step(venv.action_space.sample()[None].repeat(2, axis=0))
    finally:
        venv.close()
