# @package _global_
# Issue 11: which of the five env switches bundled in ablation=code_env_slope makes slope
# PPO+CPG+mod learn? One leave-one-out row per switch (code_env_slope_minus_<switch>), cut to
# 1.5·10^6 steps. By then code_env_slope's own seed-0 episodes were 3.6-4.4 m down the path and
# fell in 28-31 % of episodes, Table 4.7's 0.7-1.0 m and 91-95 % (analysis/out/
# training_episodes.md); with a constant learning rate the first 1.5·10^6 steps of those 5·10^6
# runs are what these rows' baselines would do, so they are not rerun. Evaluation is light
# (10 trials, the sampled action): the training episodes are the measurement.
#   python -m gaitlab --multirun experiment=ablation_slope_screen seed=0
defaults:
  - ablation_slope
  - _self_

experiment_name: ablation_slope_screen
train:
  total_timesteps: 1500000
eval:
  episodes: 10
  deterministic: false
  extra_policies: []
hydra:
  sweeper:
    params:
      ablation: code_env_slope_minus_stand,code_env_slope_minus_rates_world,code_env_slope_minus_abduction_free,code_env_slope_minus_time_limit_terminal,code_env_slope_minus_segments_2_3
      seed: 0
