# @package _global_
# Ablation row: the rollout of 16,384 steps split over 32 envs (512 steps each) instead of one env.
variant: n_envs_32
train:
  n_envs: 32
  vec_env: subproc
  n_workers: 2
