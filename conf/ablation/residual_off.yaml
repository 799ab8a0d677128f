# @package _global_
# Beyond the thesis (issue 11): gaitlab's slope reference (ablation=gaitlab_env_slope) with
# PPO+CPG+mod's residuals switched off (method.residual_rad=0): the policy still has 15 action
# entries, but the 8 residual ones command nothing, so the motors follow the CPG as PPO+CPG's do.
# Table 4.7's PPO+CPG and PPO+CPG+mod differ in those 8 entries only; this row asks whether
# PPO+CPG+mod's fall basin comes from what the residuals do (then this row learns as PPO+CPG)
# or from the 8 extra entries PPO explores and updates (then it falls as PPO+CPG+mod).
#   python -m gaitlab --multirun experiment=ablation_slope_screen ablation=residual_off seed=0
defaults:
  - override /ppo: slope_small
  - _self_

variant: residual_off
method:
  residual_rad: 0.0
