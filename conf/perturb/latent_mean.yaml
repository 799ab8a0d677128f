# @package _global_
# Vision ablation at test time: no image information at all; the policy sees the training
# latents' running mean (the normalised latent set to 0) in every step. Vision runs only. Set
# beside the trained blind policy (experiment=vision_ablation*), it asks whether this policy
# uses what it sees, where the blind run asks whether vision helps learning.
eval:
  tag: latent_mean
  latent: mean
