# @package _global_
# Issue 13: slope PPO+CPG+mod with vision, trained under the noise and randomisation of
# experiment=robust_plain, Table 4.6 hyperparameters (Table 4.7's setup), 5·10^6 steps, seed 0.
#   python -m gaitlab --multirun experiment=robust_slope
defaults:
  - /training_perturb: issue13
  - override /env: slope
  - override /ppo: slope_small
  - override /method: cpg_mod

experiment_name: robust_slope
# One env, as the thesis code trained every env (its train.py: a DummyVecEnv of one); on plain,
# 8 envs learned PPO+CPG+mod in 0 of 3 seeds where one env did in 2 of 2 (RESULTS.md §1,
# ablation round 2). Expect ~650 steps/s with vision on one core (plain 1 env: 904, vision costs
# 1.39x per step; README performance table): run two seeds side by side.
train:
  n_envs: 1
  vec_env: dummy
  n_workers: 1
  total_timesteps: 5000000
hydra:
  sweeper:
    params:
      seed: 0
