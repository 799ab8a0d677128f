# @package _global_
# Ablation row: everything the thesis code's plain cpg_mod env does that gaitlab's defaults do
# not (agents/laikago_mod_plain.py at d6d5d8d): episodes end 0.5 m sideways (corridor_code), the
# stand start with uncommanded abduction joints (code_start), world-frame angular rates
# (rates_world) and the 10 s limit as a termination (time_limit_terminal). Its PPO+CPG+mod env
# learned here with one env (analysis/reference/code_env_reruns/) where gaitlab's did not.
variant: code_env_mod
env:
  corridor_half_width_m: 0.5
  start_pose: stand
  angular_rate_frame: world
  time_limit_terminal: true
sim:
  hold_abduction: false
