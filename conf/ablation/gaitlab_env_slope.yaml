# @package _global_
# Slope screen reference (experiment=ablation_slope_screen): gaitlab's slope env with none of
# code_env_slope's five switches, trained with the bundle's PPO values (Table 4.6, as
# experiment=table_4_7), so that it differs from code_env_slope in the env switches only.
# `ablation=default` does not do this: it leaves /ppo at env=slope's Table 4.4 values.
defaults:
  - override /ppo: slope_small
  - _self_

variant: gaitlab_env_slope
