# @package _global_
# Table 4.5 in the thesis code's slope env (ablation=code_env_slope, as table_4_7_code_env), with
# Table 4.4's large updates: the thesis's other slope table in the env its code trained in.
#   python -m gaitlab --multirun experiment=table_4_5_code_env train.update_threads=1     # 3 methods x seeds 0-2
# Runs land in multirun/table_4_5_code_env/; analysis puts them in Table 4.5 as rows of their own.
defaults:
  - table_4_5
  - /ablation: code_env_slope
  - override /ppo: slope  # Table 4.4 (code_env_slope alone picks Table 4.6's slope_small)
  - _self_
  - override /recipe: thesis  # the thesis setup, whatever the default recipe

experiment_name: table_4_5_code_env
