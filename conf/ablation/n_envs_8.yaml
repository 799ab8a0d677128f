# @package _global_
# Ablation row: 8 envs in 2 worker processes (gaitlab's schema default, 2,048 steps per env
# per rollout) instead of the one env the thesis code and Table 4.3 train with.
variant: n_envs_8
train:
  n_envs: 8
  vec_env: subproc
  n_workers: 2
