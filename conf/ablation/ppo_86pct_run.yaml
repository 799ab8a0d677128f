# @package _global_
# Ablation row (slope): gaitlab's slope env (Table 4.7's, not the code's) with the PPO values of the
# run the thesis code's 86 % evaluation file names (ppo=slope_86pct_run). With code_env_slope (the
# code's env, Table 4.6's values) and code_86pct_run (both) it completes the 2x2 of env x PPO values
# around Table 4.7's own run (RESULTS.md §3).
defaults:
  - override /ppo: slope_86pct_run
  - _self_

variant: ppo_86pct_run
