# @package _global_
# Table 4.7: slope environment, Table 4.6 hyperparameters (smaller updates).
#   python -m gaitlab --multirun experiment=table_4_7
# Each job is one seeded run (10^7 timesteps); results land in multirun/table_4_7/.
defaults:
  - override /env: slope
  - override /ppo: slope_small

experiment_name: table_4_7
hydra:
  sweeper:
    params:
      method: direct,cpg,cpg_mod
      seed: 0,1,2
