# @package _global_
# Leave-one-out row (experiment=ablation_slope_screen): code_env_slope, but the segments are
# 2, 3 or 4 m long (the thesis text, gaitlab's default), not the code's 2 or 3 m (S5).
defaults:
  - code_env_slope
  - _self_

variant: code_env_slope_minus_segments_2_3
env:
  terrain:
    segment_lengths_m: [2.0, 3.0, 4.0]
