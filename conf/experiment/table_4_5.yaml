# @package _global_
# Table 4.5: slope environment, Table 4.4 hyperparameters (large updates).
#   python -m gaitlab --multirun experiment=table_4_5
# Each job is one seeded run (10^7 timesteps); results land in multirun/table_4_5/.
defaults:
  - override /env: slope
  - override /ppo: slope

experiment_name: table_4_5
hydra:
  sweeper:
    params:
      method: direct,cpg,cpg_mod
      seed: 0,1,2
