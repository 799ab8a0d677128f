# @package _global_
# One env in-process, as the thesis code trained every env (its train.py: a DummyVecEnv of one).
# On plain, one env learned where 8 did not (PPO+CPG 3/3 vs 1/2 seeds, PPO+CPG+mod 2/2 vs 0/3;
# RESULTS.md §1, ablation round 2). ~950 steps/s on one core (plain; vision costs ~1.5x per step):
# launch two seeds side by side to use both cores. Used by the thesis-table and robustness presets.
train:
  n_envs: 1
  vec_env: dummy
  n_workers: 1
