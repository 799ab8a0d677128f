# @package _global_
# Leave-one-out row (experiment=ablation_slope_screen): code_env_slope, but each episode starts
# with the joints at the CPG's first targets (gaitlab's default), not the code's stand pose.
defaults:
  - code_env_slope
  - _self_

variant: code_env_slope_minus_stand
env:
  start_pose: pattern
