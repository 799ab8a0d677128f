# @package _global_
# Beyond the thesis (issue 11): gaitlab's slope reference (ablation=gaitlab_env_slope) with the
# centred residual mapping, a in [-1, 1] -> 0.1 a, instead of the code's a in [0, 1] -> -0.1 + 0.2 a.
# SB3's start (mean 0, std 1) then commands 0 rad at the mean, with residual noise of std 0.072 rad
# (the code's mapping: mean -0.037, std 0.080, half the draws on the -0.1 bound). residual_start and
# residual_off remove the start's offset and its noise together; this row keeps the noise and drops
# the offset, to tell which of the two PPO+CPG+mod's fall basin comes from.
#   python -m gaitlab --multirun experiment=ablation_slope_screen ablation=residual_centred_slope seed=0
defaults:
  - override /ppo: slope_small
  - _self_

variant: residual_centred_slope
method:
  residual_mapping: centred
