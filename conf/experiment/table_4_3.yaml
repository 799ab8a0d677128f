# @package _global_
# Table 4.3: plain environment, the three methods, Table 4.2 hyperparameters.
#   python -m gaitlab --multirun experiment=table_4_3
# Each job is one seeded run (10^7 timesteps); results land in multirun/table_4_3/.
defaults:
  - override /env: plain
  - override /ppo: plain

experiment_name: table_4_3
hydra:
  sweeper:
    params:
      method: direct,cpg,cpg_mod
      seed: 0,1,2
