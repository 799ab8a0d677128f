# @package _global_
# Robustness evaluation: slippery ground, friction 0.3 in every trial.
eval:
  tag: friction_0.3
  randomize:
    friction: [0.3, 0.3]
