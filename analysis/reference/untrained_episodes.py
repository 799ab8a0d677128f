"""Episodes of an untrained policy in the thesis code's plain env and in gaitlab's: a measurement.

PPO's first rollouts come from a policy whose mean is near 0 with standard deviation 1, and
SB3 clips each sample to the action Box. Both envs declare the same Box (Table 3.5's bounds,
f as a fraction of [1.5, 4] Hz), so driving both with the same clipped N(0, 1) samples compares
where learning starts, free of the learner's own randomness: how long episodes last and what
they pay, over many episodes. A difference here is a difference of the envs.

    python analysis/reference/untrained_episodes.py --env code --code-dir /tmp/thesis_code
    python analysis/reference/untrained_episodes.py --env gaitlab
    python analysis/reference/untrained_episodes.py --env gaitlab --set env.start_pose=stand

Each run prints a summary line and writes one CSV row per episode (``--out``); run the two
envs in separate processes (the code drives PyBullet's default client). ``--compare DIR``
tabulates every ``DIR/*.csv`` against ``DIR/code.csv`` (Mann-Whitney U on episode length).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(1, str(Path(__file__).resolve().parents[2]))  # the repository: analysis.formatting

Step = Callable[[np.ndarray], tuple[float, bool]]


def code_env(code_dir: Path, seed: int) -> tuple[Callable[[], None], Step, np.ndarray, np.ndarray]:
    """reset / step of the code's plain cpg env (its start gait from numpy's global RNG)."""
    from rerun_thesis_code import make_env_class

    env = make_env_class(code_dir, "cpg")()
    np.random.seed(seed)

    def step(action: np.ndarray) -> tuple[float, bool]:
        _, reward, terminated, truncated, _ = env.step(action)
        return reward, terminated or truncated

    return (lambda: env.reset()), step, env.action_space.low, env.action_space.high


def gaitlab_env(overrides: Sequence[str], seed: int) -> tuple[Callable[[], None], Step, np.ndarray, np.ndarray]:
    """reset / step of gaitlab's plain cpg env under its defaults plus ``overrides``."""
    from gaitlab.config import load_config
    from gaitlab.envs.locomotion import LocomotionEnv

    env = LocomotionEnv(load_config(["method=cpg", *overrides]))
    first = [True]

    def reset() -> None:
        env.reset(seed=seed if first[0] else None)
        first[0] = False

    def step(action: np.ndarray) -> tuple[float, bool]:
        _, reward, terminated, truncated, _ = env.step(action)
        return float(reward), terminated or truncated

    return reset, step, env.action_space.low, env.action_space.high


def run_episodes(reset: Callable[[], None], step: Step, low: np.ndarray, high: np.ndarray,
                 episodes: int, seed: int) -> pd.DataFrame:
    """Length and return of ``episodes`` episodes under clip(N(0, 1), low, high) actions."""
    rng = np.random.default_rng(seed)
    rows = []
    for episode in range(episodes):
        reset()
        length, total, done, reward = 0, 0.0, False, 0.0
        while not done:
            reward, done = step(np.clip(rng.standard_normal(low.shape), low, high).astype(np.float32))
            length, total = length + 1, total + reward
        # the last step pays only the termination penalty (Eq 3.3); the rest is progress + angular
        rows.append({"episode": episode, "length": length, "return": total, "final_step_reward": reward})
    return pd.DataFrame(rows)


def summary(frame: pd.DataFrame) -> str:
    """Mean and quartiles of the episode length, mean return, with a 95 % interval of the mean."""
    length = frame["length"]
    half = 1.96 * length.std(ddof=1) / np.sqrt(len(length))
    q1, median, q3 = length.quantile([0.25, 0.5, 0.75])
    return (f"{len(frame)} episodes: length mean {length.mean():.0f} +- {half:.0f} (95 %), "
            f"quartiles {q1:.0f} / {median:.0f} / {q3:.0f}; return mean {frame['return'].mean():.0f}")


def compare(directory: Path, reference: str = "code") -> pd.DataFrame:
    """Episode-length statistics of each ``directory/*.csv``, tested against ``reference``."""
    from scipy.stats import mannwhitneyu

    frames = {path.stem: pd.read_csv(path) for path in sorted(directory.glob("*.csv"))}
    if reference not in frames:
        raise SystemExit(f"--compare: {directory / (reference + '.csv')} is missing; write it with --env code --out")
    rows = []
    for name, frame in frames.items():
        length = frame["length"]
        rows.append({"setup": name, "episodes": len(frame), "mean length": round(length.mean()),
                     "median length": round(length.median()), "share > 1,500 steps": round((length > 1500).mean(), 3),
                     "mean return": round(frame["return"].mean()),
                     f"p vs {reference} (length)": round(mannwhitneyu(length, frames[reference]["length"]).pvalue, 4)})
        if "final_step_reward" in frame:  # the running terms (progress + angular) per step, and the penalty
            running = (frame["return"] - frame["final_step_reward"]) / (length - 1).clip(lower=1)
            rows[-1].update({"running reward per step": round(float(running.mean()), 3),
                             "mean penalty": round(float(frame["final_step_reward"].mean()))})
    return pd.DataFrame(rows)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--env", choices=("code", "gaitlab"))
    parser.add_argument("--compare", type=Path, help="tabulate the episode CSVs of this directory instead")
    parser.add_argument("--code-dir", type=Path, help="a checkout of the thesis code (for --env code)")
    parser.add_argument("--set", nargs="*", default=[], help="gaitlab config overrides (for --env gaitlab)")
    parser.add_argument("--episodes", type=int, default=150)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="write one row per episode here (CSV)")
    args = parser.parse_args(argv)
    if args.compare is not None:
        from analysis.formatting import markdown_table

        table = compare(args.compare)
        print(markdown_table(list(table.columns), [[f"{v:,}" if isinstance(v, int) else str(v) for v in row]
                                                   for row in table.itertuples(index=False)]))
        return 0
    if args.env is None:
        parser.error("give --env code|gaitlab, or --compare DIR")
    if args.env == "code" and args.code_dir is None:
        parser.error("--env code needs --code-dir (git archive d6d5d8d environments agents utils | tar -x -C DIR)")
    if args.env == "code":
        reset, step, low, high = code_env(args.code_dir, args.seed)
    else:
        reset, step, low, high = gaitlab_env(args.set, args.seed)
    frame = run_episodes(reset, step, low, high, args.episodes, args.seed)
    if args.out is not None:
        frame.to_csv(args.out, index=False)
    print(f"{args.env} {' '.join(args.set)}: {summary(frame)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
