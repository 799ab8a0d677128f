# Table 3.2 row 7: lr 0.005, kld weight 0.00025, batch 16, tanh; thesis lowest loss 1684.79
# (the original's definition: squared error summed over a batch of 16 images on [0, 1] pixels + kld * mean KL).
# Same hyperparameters as row 3 (the thesis reports 2169.08 and 1684.79 for them: run-to-run
# and validation-split variation); a different seed_offset gives it its own split and init.
defaults:
  - default
  - _self_

name: table_3_2_row7
lr: 0.005
kld_weight: 0.00025
batch_size: 16
output_activation: tanh
seed_offset: 1
