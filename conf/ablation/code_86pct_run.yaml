# @package _global_
# Ablation row (slope): the run the thesis code's 86 % evaluation file names
# (results/modulating_slopeEnv/even_bigger_updates_max4freq, RESULTS.md §3): the code's slope env
# (row code_env_slope) trained with that run's PPO values (ppo=slope_86pct_run).
defaults:
  - code_env_slope
  - override /ppo: slope_86pct_run
  - _self_

variant: code_86pct_run
