# The Table 3.1 VAE (thesis §3.2.1) and Table 3.2's best row: lr 0.005, kld 0.00025, batch 16, tanh.
# task=vae trains it; env.vision=true loads `checkpoint` (relative paths: repository root).
name: default
checkpoint: models/vae/encoder.pt     # the shipped encoder; see models/vae/README.md to rebuild
data_dir: data/vae_images             # written by task=collect
out_dir: outputs/vae/${vae.name}/seed=${seed}
export_dir: null                      # also copy the encoder + its config/metrics here (e.g. models/vae)
latent_dim: 16
output_activation: tanh               # tanh -> images scaled to [-1, 1]; sigmoid -> [0, 1]
leaky_relu_slope: 0.01
train_images: 448
val_images: 64
hflip_p: 0.5                          # "randomly flipping the images" (the original flipped both ways)
vflip_p: 0.5
lr: 0.005
batch_size: 16
kld_weight: 0.00025
epochs: 300
grid_images: 8
seed_offset: 0
torch_threads: 1
progress_bar: true
