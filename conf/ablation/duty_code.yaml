# @package _global_
# Ablation row (slope, method=cpg): the duty factor's action range of the thesis code's slope
# PPO+CPG env, d in [0.05, 0.95] (environments/cpg_slope.py), on top of the code's slope env
# (row code_env_slope); Table 3.5 and gaitlab say [0.5, 0.95] (RESULTS.md §3, S1).
defaults:
  - code_env_slope
  - _self_

variant: duty_code
cpg:
  duty_range: [0.05, 0.95]
