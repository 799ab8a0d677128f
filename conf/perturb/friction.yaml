# @package _global_
# Robustness evaluation: ground friction drawn per trial from U(0.4, 1.0) (the thesis trains at 0.5).
eval:
  tag: friction
  randomize:
    friction: [0.4, 1.0]
