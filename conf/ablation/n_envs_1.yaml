# @package _global_
# Ablation row: one env, as the thesis code trained (16,384 uncut steps per rollout).
variant: n_envs_1
train:
  n_envs: 1
  vec_env: dummy
  n_workers: 1
