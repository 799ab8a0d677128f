"""Vision: image collection (dataset.py), the Table 3.1 VAE (vae.py), its training (train.py)
and the frozen encoder that feeds the slope env its latent (encoder.py)."""
