# @package _global_
# Issue 11's vision ablation: slope PPO+CPG+mod without the VAE latent (env.vision=false),
# Table 4.7's setup otherwise (Table 4.6 hyperparameters, 5·10^6 timesteps), seeds 0, 1, 2.
# Its own directory (multirun/vision_ablation/), so it never meets Table 4.7's finished runs;
# analysis puts it in Table 4.7 as the row "PPO+CPG+mod (env.vision=false)".
#   python -m gaitlab --multirun experiment=vision_ablation
defaults:
  - /vec: one
  - override /env: slope
  - override /ppo: slope_small
  - override /method: cpg_mod

experiment_name: vision_ablation
env:
  vision: false
train:
  total_timesteps: 5000000
hydra:
  sweeper:
    params:
      seed: 0,1,2
