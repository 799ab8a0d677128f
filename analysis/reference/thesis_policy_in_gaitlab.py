"""Run the thesis author's trained PPO+CPG policy in gaitlab's plain env: does it walk here?

The author committed the policy behind Table 4.3's PPO+CPG row (IgnacioDassori/Quadruped,
d6d5d8d, ``results/cpg_plainEnv/plain_hyperparameters_try3/best_model.zip`` and
``vec_normalize.pkl``). Its observations follow the code's layout and frames (laikago_toes.urdf
rotated to face +y; Euler angles of that frame, world-frame angular rates, joints leg by leg,
the FR leg's phase, then the seven filtered CPG parameters), and its actions are the code's,
which are gaitlab's ``method.action_mapping=clip``. This script builds that observation from
gaitlab's pybullet state, so the same policy drives gaitlab's robot. If it walks here as it
walks in the code's own env, gaitlab's physics and action path are equivalent to the code's,
and a gap in learning lies in what the learner is given (reward, starts, env count), not in
the robot.

    python analysis/reference/thesis_policy_in_gaitlab.py --model <dir>/best_model.zip \\
        --vecnormalize <dir>/vec_normalize.pkl --trials 20

Measured (20 trials per policy, evaluation seeds 1,000,000 + i; per-trial output in
analysis/reference/author_policy_trials/): with the code's absolute start phases (this script's
default) and gaitlab's defaults otherwise, deterministic 20/20 reach 10 m (13.2 s) and sampled
20/20 (12.0 s); adding the code's start (env.start_pose=stand sim.hold_abduction=false),
deterministic 18/20 (9.32 m, 13.2 s), sampled 20/20 (12.2 s). The code's own env: 17/20
(8.95 m, 13.2 s) and 20/20 (12.1 s). With gaitlab's start phase instead, 17/20 and 17/20.
The thesis reports 98 % and 11.92 s for this policy in its own env.
"""

from __future__ import annotations

import argparse
import math
import pickle
import sys
from pathlib import Path

import numpy as np
import pybullet as p

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from analysis.reference.rerun_thesis_code import install_gym_alias  # noqa: E402
from gaitlab.config import load_config  # noqa: E402
from gaitlab.envs.locomotion import LocomotionEnv  # noqa: E402

# gaitlab's world (+x forward) -> the code's (+y forward): a quarter turn about z
TO_CODE_WORLD = p.getQuaternionFromEuler([0.0, 0.0, math.pi / 2])
FROM_CODE_WORLD = p.invertTransform([0, 0, 0], TO_CODE_WORLD)[1]
# the code's spawn rotation of laikago_toes.urdf (its base frame at rest, in its world)
CODE_BASE_AT_REST = p.getQuaternionFromEuler([math.pi / 2, 0.0, math.pi])
CODE_JOINTS = (1, 2, 5, 6, 9, 10, 13, 14)  # FR, FL, RR, RL x (hip, knee): the same URDF indices
FR_LEG = 2  # index of FR in gaitlab's CPG leg order (FL, BR, FR, BL)
# cpg_mod: the code's 8 residuals follow its joints (FR, FL, RR, RL x (hip, knee)); gaitlab's follow
# MOTOR_NAMES (hips FL, BR, FR, BL, then knees). Entry i of the code's goes to gaitlab's entry:
CODE_TO_GAITLAB_RESIDUAL = (2, 6, 0, 4, 1, 5, 3, 7)
# The code's legs start at FR 0, FL pi, RR pi/2, RL 3pi/2; gaitlab's default offsets keep that order
# but start FL at 0, i.e. half a cycle later, the mirror image of the code's first steps. A trained
# policy has only seen the code's start, so the trials use the code's absolute phases (FL, BR, FR, BL).
CODE_ABSOLUTE_PHASE_OFFSETS = f"cpg.phase_offsets_rad=[{math.pi},{math.pi / 2},0.0,{3 * math.pi / 2}]"


def gaitlab_action(code_action: np.ndarray) -> np.ndarray:
    """The code's action in gaitlab's layout: CPG parameters as they are, residuals reordered."""
    action = np.array(code_action, dtype=np.float32)
    if len(action) > 7:
        action[7 + np.array(CODE_TO_GAITLAB_RESIDUAL)] = code_action[7:15]
    return action


def _compose(*quaternions: tuple) -> tuple:
    out = (0.0, 0.0, 0.0, 1.0)
    for q in quaternions:
        out = p.multiplyTransforms([0, 0, 0], out, [0, 0, 0], q)[1]
    return out


def code_observation(env: LocomotionEnv) -> np.ndarray:
    """The thesis code's 20-d plain cpg observation of gaitlab's current state."""
    body, client = env.robot.body, env.client
    _, q = p.getBasePositionAndOrientation(body, physicsClientId=client)
    # the same physical attitude expressed as the code's rotated base in the code's world
    q_code = _compose(TO_CODE_WORLD, q, FROM_CODE_WORLD, CODE_BASE_AT_REST)
    roll_x, pitch_y, _ = p.getEulerFromQuaternion(q_code)
    _, w = p.getBaseVelocity(body, physicsClientId=client)
    w_code = (-w[1], w[0])  # a vector in gaitlab's world, in the code's world
    joints = [p.getJointState(body, j, physicsClientId=client)[0] for j in CODE_JOINTS]
    cpg = env.actions.cpg
    fr_phase = (cpg.phase_rad + cpg.offsets_rad[FR_LEG]) % (2 * math.pi)
    return np.array([roll_x, pitch_y, *w_code, *joints, fr_phase, *cpg.params.tolist()])


def load_policy(model_path: Path, vecnormalize_path: Path):
    """(PPO model, obs normaliser) from the author's files (SB3 2.1 / gym 0.23 era)."""
    from stable_baselines3 import PPO

    install_gym_alias()  # the pickled VecNormalize names gym's spaces
    model = PPO.load(model_path, device="cpu",
                     custom_objects={"learning_rate": 3e-4, "lr_schedule": lambda _: 3e-4, "clip_range": lambda _: 0.2})
    with open(vecnormalize_path, "rb") as handle:
        stats = pickle.load(handle)
    mean, std, clip = stats.obs_rms.mean, np.sqrt(stats.obs_rms.var + stats.epsilon), stats.clip_obs

    def normalise(obs: np.ndarray) -> np.ndarray:
        return np.clip((obs - mean) / std, -clip, clip).astype(np.float32)

    return model, normalise


def trial(model, normalise, seed: int, deterministic: bool, overrides: list[str],
          method: str = "cpg") -> tuple[float, float, bool, float]:
    """(final x [m], time [s], reached the goal, final y [m]) of one 40 s evaluation-mode trial."""
    env = LocomotionEnv(load_config(["env=plain", f"method={method}", CODE_ABSOLUTE_PHASE_OFFSETS, *overrides]),
                        evaluation=True)
    try:
        env.reset(seed=seed)
        while True:
            action, _ = model.predict(normalise(code_observation(env)), deterministic=deterministic)
            _, _, terminated, truncated, info = env.step(gaitlab_action(action))
            if terminated or truncated:
                return info["x_m"], info["t_s"], info["reached_goal"], info["y_m"]
    finally:
        env.close()


def code_trial(env_class, model, normalise, seed: int, deterministic: bool,
               limit_steps: int = 20_000) -> tuple[float, float, bool, float]:
    """The same trial in the thesis code's own env (``rerun_thesis_code.make_env_class``), its
    10 s training limit raised to gaitlab's 40 s evaluation limit."""
    env = env_class()
    try:
        obs, _ = env.reset(seed=seed)
        env.code.quadruped.max_episode_length = limit_steps
        steps = 0
        while True:
            action, _ = model.predict(normalise(obs), deterministic=deterministic)
            obs, _, terminated, truncated, _ = env.step(action)
            steps += 1
            if terminated or truncated:
                forward, lateral = float(env.code.quadruped.pos[1]), float(env.code.quadruped.pos[0])  # its +y is forward
                return forward, steps / 500.0, forward > env.code.quadruped.goal, -lateral
    finally:
        env.code.close()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", type=Path, required=True)
    parser.add_argument("--vecnormalize", type=Path, required=True)
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--method", choices=("cpg", "cpg_mod"), default="cpg",
                        help="cpg_mod: a policy of the code's modulating env (15 actions)")
    parser.add_argument("--code-dir", type=Path,
                        help="run the trials in the thesis code's own env (a checkout of d6d5d8d) instead of gaitlab's")
    parser.add_argument("--per-trial", action="store_true",
                        help="print each trial's end: final x and y, time, goal (a 0.5 m |y| means a corridor exit)")
    parser.add_argument("overrides", nargs="*", help="gaitlab config overrides, e.g. env.start_pose=stand")
    args = parser.parse_args()
    model, normalise = load_policy(args.model, args.vecnormalize)
    if args.code_dir is not None:
        from analysis.reference.rerun_thesis_code import make_env_class

        env_class = make_env_class(args.code_dir, args.method)
    for deterministic in (True, False):
        if args.code_dir is not None:
            results = [code_trial(env_class, model, normalise, 1_000_000 + i, deterministic) for i in range(args.trials)]
        else:
            results = [trial(model, normalise, 1_000_000 + i, deterministic, args.overrides, args.method)
                       for i in range(args.trials)]
        if args.per_trial:
            for i, (x_end, t_end, goal, y_end) in enumerate(results):
                print(f"  trial {i}: x {x_end:.2f} m, y {y_end:.2f} m, {t_end:.1f} s, goal {goal}")
        x = np.array([r[0] for r in results])
        goal_times = [r[1] for r in results if r[2]]
        print(f"{'deterministic' if deterministic else 'stochastic'}: success {sum(r[2] for r in results)}/{len(results)}, "
              f"mean final x {x.mean():.2f} m, mean goal time "
              f"{np.mean(goal_times) if goal_times else float('nan'):.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
