# @package _global_
# Issue 13: plain PPO+CPG+mod trained under sensor noise and domain randomisation, Table 4.3's
# setup otherwise (Table 4.2 hyperparameters, one env), 3·10^6 steps, seeds 3 and 4.
#   python -m gaitlab --multirun experiment=robust_plain
#   python -m gaitlab --multirun experiment=robustness "run_dir='multirun/robust_plain/plain-cpg_mod/seed=3'"
# The perturbations: conf/training_perturb/noisy_robot.yaml.
defaults:
  - /vec: one
  - /training_perturb: noisy_robot
  - override /env: plain
  - override /ppo: plain
  - override /method: cpg_mod

experiment_name: robust_plain
train:
  total_timesteps: 3000000
hydra:
  sweeper:
    params:
      # Seeds 3 and 4: Table 4.3's PPO+CPG+mod row has them at the same config without the
      # training perturbations (its seeds 0-2 never learned, a draw of the bimodal outcome, RESULTS §2), so
      # each run here is compared with the same seed's default run: a paired comparison.
      seed: 3,4
