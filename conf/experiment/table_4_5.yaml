# @package _global_
# Table 4.5: slope environment, Table 4.4 hyperparameters (large updates).
#   python -m gaitlab --multirun experiment=table_4_5
# Each job is one seeded run of 5·10^6 timesteps (issue 11's budget; the thesis trained 10^7:
# add train.total_timesteps=10000000); results land in multirun/table_4_5/.
defaults:
  - override /env: slope
  - override /ppo: slope

experiment_name: table_4_5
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
      method: direct,cpg,cpg_mod
      seed: 0,1,2
