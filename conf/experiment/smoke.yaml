# @package _global_
# A real end-to-end train + evaluate on a tiny budget (about two minutes on 2 cores):
#   python -m gaitlab experiment=smoke
defaults:
  - override /env: plain
  - override /method: cpg

experiment_name: smoke
run_dir: outputs/smoke/${env.name}-${method.name}${algo.dir_suffix}/seed=${seed}
ppo:
  n_steps: 2048
  batch_size: 512
train:
  total_timesteps: 65536
  n_envs: 4
  n_workers: 2
  checkpoint_every: 16384
eval:
  episodes: 5
  time_limit_s: 10.0
