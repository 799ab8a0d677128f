# @package _global_
# Leave-one-out row (experiment=ablation_slope_screen): code_env_slope, but the 20 s limit
# truncates the episode (gaitlab's default, PPO bootstraps past it), not the code's termination
# (row time_limit_terminal).
defaults:
  - code_env_slope
  - _self_

variant: code_env_slope_minus_time_limit_terminal
env:
  time_limit_terminal: false
