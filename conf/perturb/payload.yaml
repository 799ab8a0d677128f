# @package _global_
# Robustness evaluation: a 3 kg payload box on the trunk (12 % of the 25.6 kg robot), offset up to 0.1 m.
eval:
  tag: payload_3kg
  randomize:
    payload_kg: [3.0, 3.0]
