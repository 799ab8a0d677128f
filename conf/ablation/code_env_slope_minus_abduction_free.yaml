# @package _global_
# Leave-one-out row (experiment=ablation_slope_screen): code_env_slope, but gaitlab holds the
# abduction joints at 0 (its default), not the code's uncommanded joints (row abduction_free).
defaults:
  - code_env_slope
  - _self_

variant: code_env_slope_minus_abduction_free
sim:
  hold_abduction: true
