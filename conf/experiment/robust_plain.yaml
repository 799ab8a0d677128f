# @package _global_
# Issue 13: plain PPO+CPG+mod trained under sensor noise and domain randomisation, Table 4.3's
# setup otherwise (Table 4.2 hyperparameters, one env), 3·10^6 steps, seeds 0 and 1.
#   python -m gaitlab --multirun experiment=robust_plain
#   python -m gaitlab --multirun experiment=robustness "run_dir='multirun/robust_plain/plain-cpg_mod/seed=0'"
# The perturbations: conf/training_perturb/issue13.yaml.
defaults:
  - /training_perturb: issue13
  - override /env: plain
  - override /ppo: plain
  - override /method: cpg_mod

experiment_name: robust_plain
train:
  total_timesteps: 3000000
  n_envs: 1
  vec_env: dummy
  n_workers: 1
hydra:
  sweeper:
    params:
      seed: 0,1
