# @package _global_
# Vision ablation at test time: the latent of the trial's first image, held for the whole trial
# (a policy that reads the path ahead loses the ramps it has not yet seen). Vision runs only.
eval:
  tag: latent_reset_only
  latent: reset_only
