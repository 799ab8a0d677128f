# @package _global_
# Beyond the thesis (issue 11): gaitlab's slope reference (ablation=gaitlab_env_slope: gaitlab's env,
# Table 4.6's PPO values) with PPO+CPG+mod's residuals started at zero and std 0.3
# (ppo.residual_std_init) instead of SB3's mean 0 / std 1, which under the code's residual mapping
# commands -0.1 rad on every motor at the mean and samples residual noise that breaks PPO+CPG's
# walking slope gait (perturb=motor_noise_015 on Table 4.7's PPO+CPG seed 0: 15 -> 4 of 20). The CPG
# entries start as before. Not a difference from the thesis's code: a candidate fix.
#   python -m gaitlab --multirun experiment=ablation_slope_screen ablation=residual_start seed=0
defaults:
  - override /ppo: slope_small
  - _self_

variant: residual_start
ppo:
  residual_std_init: 0.3
