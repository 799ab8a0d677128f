# @package _global_
# Table 4.5: slope environment, Table 4.4 hyperparameters (large updates).
#   python -m gaitlab --multirun experiment=table_4_5
# Each job is one seeded run of 5·10^6 timesteps (issue 11's budget; the thesis trained 10^7:
# add train.total_timesteps=10000000); results land in multirun/table_4_5/.
defaults:
  - /vec: one
  - override /env: slope
  - override /ppo: slope
  - override /recipe: thesis  # the thesis setup, whatever the default recipe

experiment_name: table_4_5
train:
  total_timesteps: 5000000
hydra:
  sweeper:
    params:
      method: direct,cpg,cpg_mod
      seed: 0,1,2
