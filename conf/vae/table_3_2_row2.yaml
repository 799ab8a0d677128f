# Table 3.2 row 2: lr 0.005, kld weight 0.001, batch 16, tanh; thesis lowest loss 2188.98
# (the original's definition: squared error summed over a batch of 16 images on [0, 1] pixels + kld * mean KL).
defaults:
  - default
  - _self_

name: table_3_2_row2
lr: 0.005
kld_weight: 0.001
batch_size: 16
output_activation: tanh
seed_offset: 0
