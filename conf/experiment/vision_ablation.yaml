# @package _global_
# Issue 11's vision ablation: slope PPO+CPG+mod without the VAE latent (env.vision=false),
# Table 4.7's setup otherwise (Table 4.6 hyperparameters, 5·10^6 timesteps), seeds 0, 1, 2.
# Its own directory (multirun/vision_ablation/), so it never meets Table 4.7's finished runs;
# analysis puts it in Table 4.7 as the row "PPO+CPG+mod (env.vision=false)".
#   python -m gaitlab --multirun experiment=vision_ablation
defaults:
  - override /env: slope
  - override /ppo: slope_small
  - override /method: cpg_mod

experiment_name: vision_ablation
env:
  vision: false
# One env, as the thesis code trained every env (its train.py: a DummyVecEnv of one); on plain,
# 8 envs learned PPO+CPG+mod in 0 of 3 seeds where one env did in 2 of 2 (RESULTS.md §1,
# ablation round 2). Expect ~650 steps/s with vision on one core (plain 1 env: 904, vision costs
# 1.39x per step; README performance table): run two seeds side by side.
train:
  n_envs: 1
  vec_env: dummy
  n_workers: 1
  total_timesteps: 5000000
hydra:
  sweeper:
    params:
      seed: 0,1,2
