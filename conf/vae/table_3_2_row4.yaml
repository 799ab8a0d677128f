# Table 3.2 row 4: lr 0.005, kld weight 0.00025, batch 16, sigmoid; thesis lowest loss 2123.24
# (the original's definition: squared error summed over a batch of 16 images on [0, 1] pixels + kld * mean KL).
defaults:
  - default
  - _self_

name: table_3_2_row4
lr: 0.005
kld_weight: 0.00025
batch_size: 16
output_activation: sigmoid
seed_offset: 0
