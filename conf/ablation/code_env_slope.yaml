# @package _global_
# Ablation row (slope): everything the thesis code's slope envs do that gaitlab's defaults do not,
# for every method, hyperparameters aside (environments/*_slope.py, agents/laikago_*_slope.py,
# utils/ramp.py at d6d5d8d; RESULTS.md §3): the stand start with uncommanded abduction joints
# (plain rows code_start), world-frame angular rates (rates_world), the 20 s limit as a
# termination (time_limit_terminal) and segments of 2 or 3 m (S5). Eq 3.3 stays, as in the
# Nov-2023 run the 86 % evaluation file names (Eq 4.1 is the row penalty_distance).
defaults:
  - override /ppo: slope_small  # Table 4.6, as experiment=table_4_7
  - _self_

variant: code_env_slope
env:
  start_pose: stand
  angular_rate_frame: world
  time_limit_terminal: true
  terrain:
    segment_lengths_m: [2.0, 3.0]
sim:
  hold_abduction: false
