# @package _global_
# Issue 13: slope PPO+CPG+mod with vision, trained under the noise and randomisation of
# experiment=robust_plain, Table 4.6 hyperparameters (Table 4.7's setup), 5·10^6 steps, seed 0.
#   python -m gaitlab --multirun experiment=robust_slope
defaults:
  - /vec: one
  - /training_perturb: noisy_robot
  - override /env: slope
  - override /ppo: slope_small
  - override /method: cpg_mod

experiment_name: robust_slope
train:
  total_timesteps: 5000000
hydra:
  sweeper:
    params:
      seed: 0
