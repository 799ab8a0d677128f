# @package _global_
# Table 4.3: plain environment, the three methods, Table 4.2 hyperparameters.
#   python -m gaitlab --multirun experiment=table_4_3
# Each job is one seeded run of 3·10^6 timesteps (issue 10's budget; the thesis trained 10^7:
# add train.total_timesteps=10000000); results land in multirun/table_4_3/.
defaults:
  - /vec: one
  - override /env: plain
  - override /ppo: plain
  - override /recipe: thesis  # the thesis setup, whatever the default recipe

experiment_name: table_4_3
train:
  total_timesteps: 3000000
hydra:
  sweeper:
    params:
      method: direct,cpg,cpg_mod
      seed: 0,1,2
