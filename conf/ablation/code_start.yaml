# @package _global_
# Ablation row: the thesis code's start in both ways it differs from gaitlab's: the stand pose
# (hips 0, knees -0.7, base 0.47 m; start_stand) and uncommanded abduction joints
# (abduction_free). With both, an untrained policy's episodes in gaitlab's env match the code
# env's (median length 744 vs 734 steps, Mann-Whitney p = 0.92, 300 episodes each); with
# gaitlab's defaults they are shorter (610, p < 0.001): analysis/reference/untrained_episodes.py.
variant: code_start
env:
  start_pose: stand
sim:
  hold_abduction: false
