# @package _global_
# Ablation row: the training time limit ends the episode as a termination, as the thesis code's
# gym-era `done` did (PPO then does not bootstrap the value past 10 s), not a truncation.
variant: time_limit_terminal
env:
  time_limit_terminal: true
