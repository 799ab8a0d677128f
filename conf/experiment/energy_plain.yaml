# @package _global_
# Issue 13: plain PPO+CPG+mod with an energy term in the reward, Table 4.3's setup otherwise
# (Table 4.2 hyperparameters, one env), 3·10^6 steps, seeds 3 and 4.
#   python -m gaitlab --multirun experiment=energy_plain
# terms.energy = 5 per joule: per step the term costs w·P·dt against the progress term's
# 10·v, a ratio of w·CoT·m·g·dt/10 = 5 × 0.53 × 25.6 kg × 9.81 m/s² × 0.002 s / 10 ≈ 13 % for the
# plain PPO+CPG gait measured (cost of transport 0.53, multirun/ablation_cpg/code_reward_n1/
# plain-cpg/seed=0): enough to matter, small beside walking.
defaults:
  - /vec: one
  - override /env: plain
  - override /ppo: plain
  - override /method: cpg_mod

experiment_name: energy_plain
env:
  reward:
    terms:
      energy: 5.0
train:
  total_timesteps: 3000000
hydra:
  sweeper:
    params:
      # Seeds 3 and 4: Table 4.3's PPO+CPG+mod row has them at the same config without the
      # energy term (its seeds 0-2 never learned, a draw of the bimodal outcome, RESULTS §2), so
      # each run here is compared with the same seed's default run: a paired comparison.
      seed: 3,4
