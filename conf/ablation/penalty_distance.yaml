# @package _global_
# Ablation row (slope, method=cpg_mod): Eq 4.1's termination penalty, -1000 + 1000 x/goal, as the
# thesis code's slope PPO+CPG+mod agent computes it from 2023-12-15 on (agents/laikago_mod_slope.py),
# with the 20 s limit a termination, on top of the code's slope env (row code_env_slope; RESULTS.md §3, S3).
defaults:
  - code_env_slope
  - _self_

variant: penalty_distance
env:
  reward:
    penalty: distance
