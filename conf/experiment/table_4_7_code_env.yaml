# @package _global_
# Table 4.7 in the thesis code's slope env (ablation=code_env_slope: the stand start with free
# abduction joints, world-frame angular rates, the 20 s limit as a termination, 2-3 m segments),
# Table 4.6 hyperparameters, vision, one env, 5·10^6 steps. With gaitlab's slope defaults
# Table 4.7's PPO+CPG+mod seed 0 reached no goal in 10^7 steps; in this env the same values reached
# it in 30 % of sampled trials after 5·10^6 (RESULTS.md §3); that setup's seed 1 did not learn by
# 1.5·10^6 steps (experiment=ablation_slope_screen), so its seeds are the open question.
#   python -m gaitlab --multirun experiment=table_4_7_code_env train.update_threads=1     # 3 methods x seeds 0-2
#   python -m gaitlab --multirun experiment=table_4_7_code_env method=cpg_mod seed=1      # one run
# Runs land in multirun/table_4_7_code_env/; analysis puts them in Table 4.7 as rows of their own.
defaults:
  - table_4_7
  - /ablation: code_env_slope
  - _self_
  - override /recipe: thesis  # the thesis setup, whatever the default recipe

experiment_name: table_4_7_code_env
