# @package _global_
# Issue 13: slope PPO+CPG+mod with vision and the energy term of experiment=energy_plain, Table
# 4.7's setup otherwise (Table 4.6 hyperparameters, one env), 5·10^6 steps, seed 0. It answers
# the thesis's question (§5.2) whether an energy-aware reward makes the gait differ more between
# platforms and ramps: analysis/out/terrain_gaits.md beside Table 4.7's PPO+CPG+mod seed 0.
#   python -m gaitlab --multirun experiment=energy_slope
# terms.energy = 5 per joule, as on plain (that preset derives it); climbing costs more work per
# metre than walking on the flat, so the term weighs more here on the ramps, as intended.
defaults:
  - /vec: one
  - override /env: slope
  - override /ppo: slope_small
  - override /method: cpg_mod

experiment_name: energy_slope
env:
  reward:
    terms:
      energy: 5.0
train:
  total_timesteps: 5000000
hydra:
  sweeper:
    params:
      seed: 0
