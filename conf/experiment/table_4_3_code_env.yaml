# @package _global_
# Table 4.3's PPO+CPG+mod row in the thesis code's own env semantics (ablation=code_env_mod:
# 0.5 m training corridor, stand start with free abduction joints, world-frame angular rates,
# the 10 s limit as a termination): 2 of 3 one-env seeds learned by 10^6 steps, the defaults 2 of 5
# (RESULTS.md §2), so this row is a comparison, not a fix. Evaluated without the corridor, as plain Table 4.3
# has none (the training corridor would end most trials sideways).
#   python -m gaitlab --multirun experiment=table_4_3_code_env train.update_threads=1      # seeds 0, 1, 2
#   python -m gaitlab experiment=table_4_3_code_env seed=1                                 # one run
# Runs land in multirun/table_4_3_code_env/; analysis puts them in Table 4.3 as rows of their own.
defaults:
  - table_4_3
  - /ablation: code_env_mod
  - override /method: cpg_mod
  - _self_
  - override /recipe: thesis  # the thesis setup, whatever the default recipe

experiment_name: table_4_3_code_env
eval:
  ignore_corridor: true
hydra:
  sweeper:
    params:
      method: cpg_mod
      seed: 0,1,2
