# @package _global_
# Robustness evaluation: 5 control steps (10 ms) of actuation latency.
eval:
  tag: latency_10ms
  randomize:
    latency_steps: [5, 5]
