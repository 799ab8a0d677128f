# @package _global_
# Robustness evaluation: no noise, randomisation or push, whatever the run trained under (a run
# trained with experiment=robust_plain evaluated on the thesis's clean robot and ground).
eval:
  tag: clean
  inherit_perturbations: false
