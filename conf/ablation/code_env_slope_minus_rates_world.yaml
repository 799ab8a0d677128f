# @package _global_
# Leave-one-out row (experiment=ablation_slope_screen): code_env_slope, but the angular rates are
# read in the body frame (gaitlab's default), not the code's world frame (row rates_world).
defaults:
  - code_env_slope
  - _self_

variant: code_env_slope_minus_rates_world
env:
  angular_rate_frame: body
