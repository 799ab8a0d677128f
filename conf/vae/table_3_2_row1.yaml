# Table 3.2 row 1: lr 0.005, kld weight 0.00025, batch 32, tanh; thesis lowest loss 4135.13
# (the original's definition: squared error summed over a batch of 32 images on [0, 1] pixels + kld * mean KL).
defaults:
  - default
  - _self_

name: table_3_2_row1
lr: 0.005
kld_weight: 0.00025
batch_size: 32
output_activation: tanh
seed_offset: 0
