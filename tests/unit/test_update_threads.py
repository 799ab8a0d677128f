"""train.update_threads: PPO's gradient updates get their own torch thread count."""

import gymnasium as gym
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import DummyVecEnv

from gaitlab.learn.callbacks import UpdateThreads


class _RecordRolloutThreads(BaseCallback):
    def __init__(self) -> None:
        super().__init__()
        self.seen: set[int] = set()

    def _on_step(self) -> bool:
        self.seen.add(torch.get_num_threads())
        return True


def test_updates_run_with_update_threads_and_rollouts_with_rollout_threads():
    previous = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        model = PPO("MlpPolicy", DummyVecEnv([lambda: gym.make("Pendulum-v1")]), n_steps=64, batch_size=32,
                    n_epochs=1, device="cpu", seed=0)
        update_threads: list[int] = []
        original_train = model.train

        def recording_train() -> None:
            update_threads.append(torch.get_num_threads())
            original_train()

        model.train = recording_train
        rollouts = _RecordRolloutThreads()
        model.learn(192, callback=[UpdateThreads(update_threads=2, rollout_threads=1), rollouts])
        assert update_threads == [2, 2, 2]  # three rollouts of 64 steps, three updates
        assert rollouts.seen == {1}
        assert torch.get_num_threads() == 1  # restored when training ends (evaluation follows)
    finally:
        torch.set_num_threads(previous)
