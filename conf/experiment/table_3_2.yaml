# @package _global_
# Table 3.2: the seven VAE trainings (thesis §3.2.1), each 300 epochs on the collected images.
#   python -m gaitlab task=collect env=slope          # once: data/vae_images (512 images)
#   python -m gaitlab -m experiment=table_3_2         # rows 1-7 -> multirun/table_3_2/table_3_2_row<N>/seed=<seed>/
# Each run directory holds losses.csv (column val_loss_thesis_def is Table 3.2's "lowest loss"
# definition), metrics.json, encoder.pt, vae_full.pt and reconstructions.png.
defaults:
  - override /recipe: thesis  # the thesis setup, whatever the default recipe

task: vae
experiment_name: table_3_2

vae:
  out_dir: multirun/table_3_2/${vae.name}/seed=${seed}

hydra:
  sweep:
    dir: multirun/table_3_2
    subdir: ${vae.name}/seed=${seed}
  sweeper:
    params:
      vae: table_3_2_row1,table_3_2_row2,table_3_2_row3,table_3_2_row4,table_3_2_row5,table_3_2_row6,table_3_2_row7
