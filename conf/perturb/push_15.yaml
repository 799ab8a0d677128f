# @package _global_
# Robustness evaluation: a sideways push of 15 N·s over 0.1 s (0.59 m/s on the 25.6 kg robot) at a time uniform in 2-6 s.
eval:
  tag: push_15
  push:
    impulse_ns: 15.0
    direction_deg: 90.0
