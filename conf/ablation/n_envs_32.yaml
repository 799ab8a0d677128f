# @package _global_
# Ablation row: the rollout of 16,384 steps split over 32 envs (512 steps each) instead of 8.
variant: n_envs_32
train:
  n_envs: 32
