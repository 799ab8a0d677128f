"""Train SB3 PPO on the thesis code's own plain env, on this machine: a measurement, not gaitlab.

The thesis's published code (IgnacioDassori/Quadruped, commit d6d5d8d) is gym-era; this
script lets its ``environments/cpg_plain.py`` / ``modulating_plain.py`` run under gymnasium
and today's stable-baselines3, with the settings of its ``train.py`` and of the runs behind
Table 4.3 (``results/*_plainEnv/plain_hyperparameters*/config.json``: PPO lr 3e-4, n_steps
16,384, batch 2,048, tanh [200, 200] actor and critic, VecNormalize on observations and
rewards, ``freq_range`` [1.5, 4], gamma 10, one env). If this learns where gaitlab's env does
not, the difference lies in the env, not in PPO, SB3's version or the machine.

    git -C <mirror> archive d6d5d8d environments agents utils | tar -x -C /tmp/thesis_code
    python analysis/reference/rerun_thesis_code.py --code-dir /tmp/thesis_code --out /tmp/rerun_cpg
    python analysis/reference/rerun_thesis_code.py --curves /tmp/rerun_cpg/0.monitor.csv

The code is not copied here: ``--code-dir`` points at a checkout. Its modules import ``gym``
(only ``gym.Env``, ``gym.spaces`` and ``gym.envs.registration.register``), which a small
in-memory module maps to gymnasium.
"""

from __future__ import annotations

import argparse
import sys
import types
from pathlib import Path

import numpy as np
import pandas as pd

CURVE_EVERY = 16_384  # SB3 logs rollout/ep_rew_mean once per rollout of this many steps
CURVE_EPISODES = 100  # ... over the last 100 episodes


def install_gym_alias() -> None:
    """Make ``import gym`` resolve to gymnasium for the thesis code's three uses of it."""
    import gymnasium

    gym = types.ModuleType("gym")
    gym.Env, gym.spaces, gym.__version__ = gymnasium.Env, gymnasium.spaces, "gymnasium-alias"
    envs = types.ModuleType("gym.envs")
    registration = types.ModuleType("gym.envs.registration")
    registration.register = lambda **_: None
    gym.envs, envs.registration = envs, registration
    sys.modules.update({"gym": gym, "gym.envs": envs, "gym.envs.registration": registration,
                        "gym.spaces": gymnasium.spaces})


def make_env_class(code_dir: Path, method: str) -> type:
    """A gymnasium env around the thesis code's plain env of ``method`` (cpg | cpg_mod)."""
    import gymnasium

    install_gym_alias()
    sys.path.insert(0, str(code_dir))
    if method == "cpg":
        from environments.cpg_plain import plainCPGEnv as CodeEnv
    else:
        from environments.modulating_plain import modulatingEnv as CodeEnv

    class ThesisCodeEnv(gymnasium.Env):
        """Old gym API (obs, reward, done, info) -> gymnasium's; ``done`` is a termination,
        as it was for the code (its time limit included)."""

        def __init__(self) -> None:
            self.code = CodeEnv(mode=0, freq_range=[1.5, 4.0], gamma=10.0)
            box = self.code.action_space
            self.action_space = gymnasium.spaces.Box(box.low.astype(np.float32), box.high.astype(np.float32))
            shape = self.code.observation_space.shape
            self.observation_space = gymnasium.spaces.Box(-np.inf, np.inf, shape, np.float32)

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                np.random.seed(seed)  # the code draws its start gait from numpy's global RNG
            return self.code.reset().astype(np.float32), {}

        def step(self, action):
            obs, reward, done, info = self.code.step(action)
            return obs.astype(np.float32), float(reward), bool(done), False, info

    return ThesisCodeEnv


def train(code_dir: Path, method: str, seed: int, timesteps: int, out: Path) -> None:
    """PPO with the code's Table 4.3 settings on one env; monitor.csv and the model to ``out``."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    torch.set_num_threads(1)
    env_class = make_env_class(code_dir, method)
    out.mkdir(parents=True, exist_ok=True)
    venv = VecNormalize(DummyVecEnv([lambda: Monitor(env_class(), str(out / "0"))]), norm_obs=True, norm_reward=True,
                        clip_obs=10.0)
    venv.seed(seed)
    model = PPO("MlpPolicy", venv, learning_rate=3e-4, n_steps=16_384, batch_size=2_048, seed=seed, device="cpu",
                policy_kwargs=dict(activation_fn=torch.nn.Tanh, net_arch=dict(pi=[200, 200], vf=[200, 200])),
                verbose=1)
    model.learn(timesteps)
    model.save(out / "model")
    venv.save(str(out / "vecnormalize.pkl"))


def curves(monitor_csv: Path, every: int = CURVE_EVERY, episodes: int = CURVE_EPISODES) -> pd.DataFrame:
    """SB3-style ``rollout/ep_rew_mean`` / ``ep_len_mean`` every ``every`` steps from a monitor.csv."""
    frame = pd.read_csv(monitor_csv, skiprows=1)
    ends = frame["l"].cumsum()
    rows = []
    for steps in range(every, int(ends.iloc[-1]) + 1, every):
        last = frame[ends <= steps].tail(episodes)
        if len(last):
            rows.append({"timesteps": steps, "ep_rew_mean": round(float(last["r"].mean()), 1),
                         "ep_len_mean": round(float(last["l"].mean()), 1)})
    return pd.DataFrame(rows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--code-dir", type=Path, help="a checkout of the thesis code (environments/, agents/, utils/)")
    parser.add_argument("--method", choices=("cpg", "cpg_mod"), default="cpg")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--timesteps", type=int, default=1_000_000)
    parser.add_argument("--out", type=Path, help="output directory of a training")
    parser.add_argument("--curves", type=Path, help="print the curve of this monitor.csv as CSV instead of training")
    args = parser.parse_args()
    if args.curves is not None:
        curves(args.curves).to_csv(sys.stdout, index=False)
        return 0
    if args.code_dir is None or args.out is None:
        parser.error("training needs --code-dir and --out (or pass --curves monitor.csv)")
    if not (args.code_dir / "environments" / "cpg_plain.py").exists():
        parser.error(f"--code-dir {args.code_dir}: no environments/cpg_plain.py; extract the code's commit d6d5d8d there")
    train(args.code_dir, args.method, args.seed, args.timesteps, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
