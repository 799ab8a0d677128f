# @package _global_
# Ablation row: gaitlab's first phase order (FL, BR, FR, BL = 0, pi/2, pi, 3pi/2: each leg leads
# the previous by 90 deg) instead of the thesis code's lagging order.
variant: phase_lead
cpg:
  phase_offsets_rad: [0.0, 1.5707963267948966, 3.141592653589793, 4.71238898038469]
