# @package _global_
# Issue 11: which difference from the thesis code's slope setup (RESULTS.md §3, S1-S5) decides
# whether slope PPO+CPG(+mod) learns here? Table 4.7's setup (vision on, Table 4.6
# hyperparameters, one env, 5·10^6 steps) with one `ablation=` row changed; 20 trials per policy.
#   python -m gaitlab --multirun experiment=ablation_slope ablation=code_86pct_run seed=0
#   python -m gaitlab --multirun experiment=ablation_slope ablation=duty_code method=cpg seed=0
# Runs land in multirun/ablation_slope/<variant>/slope-<method>/seed=<seed>/; the default row is
# Table 4.7's own run (multirun/table_4_7/), so it is not repeated here.
defaults:
  - _self_
  - /vec: one
  # each slope row picks /ppo (Table 4.6's slope_small unless it says); ablation=default picks none
  # and so keeps env=slope's Table 4.4 values: gaitlab's env with Table 4.6 is ablation=gaitlab_env_slope
  - /ablation: code_env_slope
  - override /env: slope
  - override /method: cpg_mod

experiment_name: ablation_slope
train:
  total_timesteps: 5000000
eval:
  episodes: 20
  extra_policies: [stochastic, expected]
hydra:
  sweep:
    subdir: ${variant}/${env.name}-${method.name}${algo.dir_suffix}/seed=${seed}
  sweeper:
    params:
      seed: 0
