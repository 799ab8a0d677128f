"""The variational autoencoder of thesis Table 3.1 and its loss, Eq 3.1.

Encoder: five Conv2d (kernel 4, stride 2, padding 1), each followed by BatchNorm2d and
LeakyReLU: 3x128x128 -> 32x64x64 -> 64x32x32 -> 128x16x16 -> 256x8x8 -> 512x4x4; flattened
(8192) into two parallel dense heads, mu and log(sigma^2), of ``latent_dim`` (16).
Decoder: dense 16 -> 8192, reshaped to 512x4x4, then five ConvTranspose2d (kernel 4, stride 2,
padding 1): 256x8x8 -> 128x16x16 -> 64x32x32 -> 32x64x64 -> 3x128x128, BatchNorm2d and LeakyReLU
after each but the last, which ends in the output activation (tanh, or sigmoid for Table 3.2's
"Sigm" rows). The latent is sampled with the reparameterisation trick while training; the
env uses mu.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import torch
from torch import nn

IMAGE_SHAPE = (3, 128, 128)
ENCODER_CHANNELS = (32, 64, 128, 256, 512)
FEATURE_SHAPE = (512, 4, 4)
FEATURES = 512 * 4 * 4  # 8192, Table 3.1's decoder dense size
CHECKPOINT_FORMAT = "gaitlab-vae-1"


def _conv_block(c_in: int, c_out: int, slope: float) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(c_in, c_out, 4, 2, 1), nn.BatchNorm2d(c_out), nn.LeakyReLU(slope))


def _deconv_block(c_in: int, c_out: int, slope: float) -> nn.Sequential:
    return nn.Sequential(nn.ConvTranspose2d(c_in, c_out, 4, 2, 1), nn.BatchNorm2d(c_out), nn.LeakyReLU(slope))


class Encoder(nn.Module):
    """Table 3.1's encoder: image (B, 3, 128, 128) -> (mu, log sigma^2), each (B, latent_dim)."""

    def __init__(self, latent_dim: int = 16, leaky_relu_slope: float = 0.01) -> None:
        super().__init__()
        channels = (IMAGE_SHAPE[0],) + ENCODER_CHANNELS
        self.convs = nn.Sequential(
            *(_conv_block(a, b, leaky_relu_slope) for a, b in zip(channels[:-1], channels[1:]))
        )
        self.fc_mu = nn.Linear(FEATURES, latent_dim)
        self.fc_logvar = nn.Linear(FEATURES, latent_dim)
        self.latent_dim = latent_dim

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        h = torch.flatten(self.convs(x), 1)
        return self.fc_mu(h), self.fc_logvar(h)


class Decoder(nn.Module):
    """Table 3.1's decoder: latent (B, latent_dim) -> image (B, 3, 128, 128) in the activation's range."""

    def __init__(self, latent_dim: int = 16, output_activation: str = "tanh", leaky_relu_slope: float = 0.01) -> None:
        super().__init__()
        self.fc = nn.Linear(latent_dim, FEATURES)
        channels = ENCODER_CHANNELS[::-1]  # 512, 256, 128, 64, 32
        blocks = [_deconv_block(a, b, leaky_relu_slope) for a, b in zip(channels[:-1], channels[1:])]
        last = nn.ConvTranspose2d(channels[-1], IMAGE_SHAPE[0], 4, 2, 1)
        activation = {"tanh": nn.Tanh, "sigmoid": nn.Sigmoid}[output_activation]()
        self.deconvs = nn.Sequential(*blocks, nn.Sequential(last, activation))

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        return self.deconvs(self.fc(z).view(-1, *FEATURE_SHAPE))


class VAE(nn.Module):
    """Encoder + reparameterisation + decoder; ``forward`` returns (reconstruction, mu, logvar)."""

    def __init__(self, latent_dim: int = 16, output_activation: str = "tanh", leaky_relu_slope: float = 0.01) -> None:
        super().__init__()
        self.encoder = Encoder(latent_dim, leaky_relu_slope)
        self.decoder = Decoder(latent_dim, output_activation, leaky_relu_slope)
        self.latent_dim = latent_dim
        self.output_activation = output_activation

    def forward(self, x: torch.Tensor, sample: bool = True) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        mu, logvar = self.encoder(x)
        z = reparameterize(mu, logvar) if sample else mu
        return self.decoder(z), mu, logvar


def reparameterize(mu: torch.Tensor, logvar: torch.Tensor) -> torch.Tensor:
    """z = mu + sigma * eps with eps ~ N(0, I): a sample that gradients flow through."""
    return mu + torch.exp(0.5 * logvar) * torch.randn_like(mu)


@dataclass(frozen=True)
class LossTerms:
    """Eq 3.1's value and its two terms, each averaged over the images of the batch."""

    loss: torch.Tensor
    sse: torch.Tensor
    kld: torch.Tensor


def vae_loss(recon: torch.Tensor, x: torch.Tensor, mu: torch.Tensor, logvar: torch.Tensor, kld_weight: float) -> LossTerms:
    """Eq 3.1 per image: sum over pixels of (x_hat - x)^2 + kld_weight * KL(q(z|x) || N(0, I)).

    Definitions (both terms are per image, averaged over the batch, so values do not depend
    on the batch size): the reconstruction term is the *sum* over all 3x128x128 pixel values
    of the squared error (the original code's ``mse_loss(reduction="sum")``, but divided by
    the batch size); the KL term is ``-1/2 sum_j (1 + log sigma_j^2 - mu_j^2 - sigma_j^2)``
    summed over the latent dimensions.

    Sign: Eq 3.1 as printed adds ``+ kld_weight * 1/2 sum_j (1 + log sigma^2 - mu^2 - sigma^2)``.
    That sum is minus the KL divergence (<= 0), so minimising the printed expression would
    *maximise* the divergence from the prior. We subtract it (add +KL, >= 0), which is the
    standard VAE objective, what the original code computes, and what the issue asks for.
    """
    batch = x.shape[0]
    sse = torch.sum((recon - x) ** 2) / batch
    kld = torch.sum(-0.5 * (1.0 + logvar - mu.pow(2) - logvar.exp())) / batch
    return LossTerms(sse + kld_weight * kld, sse, kld)


# ---------------------------------------------------------------------------------------------
# Checkpoints (loaded with torch.load(weights_only=True): tensors and plain containers only)


def checkpoint_dict(model: VAE, *, parts: str, meta: Mapping[str, Any]) -> dict[str, Any]:
    """What we save: format tag, architecture keys, ``meta`` (plain values) and the weights.

    ``parts`` is ``"full"`` (encoder and decoder) or ``"encoder"`` (what the env needs).
    """
    if parts not in ("full", "encoder"):
        raise ValueError(f"parts must be 'full' or 'encoder', got {parts!r}")
    module: nn.Module = model if parts == "full" else model.encoder
    return {
        "format": CHECKPOINT_FORMAT,
        "parts": parts,
        "latent_dim": model.latent_dim,
        "output_activation": model.output_activation,
        "leaky_relu_slope": float(model.encoder.convs[0][2].negative_slope),
        "image_shape": list(IMAGE_SHAPE),
        "meta": _plain(meta),
        "state_dict": {k: v.detach().cpu().clone() for k, v in module.state_dict().items()},
    }


def _plain(value: Any) -> Any:
    """``value`` with numpy scalars and tuples turned into the plain types weights_only accepts."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, torch.Tensor):
        return value.item()
    return value


def load_checkpoint(path: str, map_location: str = "cpu") -> dict[str, Any]:
    """A checkpoint dict, loaded safely (``weights_only=True``); raises ValueError if malformed."""
    data = torch.load(path, map_location=map_location, weights_only=True)
    if not isinstance(data, dict) or data.get("format") != CHECKPOINT_FORMAT:
        raise ValueError(f"not a {CHECKPOINT_FORMAT} checkpoint (no matching 'format' entry)")
    for key in ("parts", "latent_dim", "output_activation", "state_dict"):
        if key not in data:
            raise ValueError(f"checkpoint lacks {key!r}")
    return data


def encoder_from_checkpoint(data: Mapping[str, Any]) -> Encoder:
    """An :class:`Encoder` (eval mode, frozen) with the checkpoint's weights."""
    encoder = Encoder(int(data["latent_dim"]), float(data.get("leaky_relu_slope", 0.01)))
    state = data["state_dict"]
    if data["parts"] == "full":
        state = {k[len("encoder."):]: v for k, v in state.items() if k.startswith("encoder.")}
    encoder.load_state_dict(state, strict=True)
    encoder.eval()
    for parameter in encoder.parameters():
        parameter.requires_grad_(False)
    return encoder


def vae_from_checkpoint(data: Mapping[str, Any]) -> VAE:
    """A whole :class:`VAE` from a ``parts="full"`` checkpoint (eval mode)."""
    if data["parts"] != "full":
        raise ValueError("this checkpoint holds the encoder only; the decoder is not in it")
    model = VAE(int(data["latent_dim"]), str(data["output_activation"]), float(data.get("leaky_relu_slope", 0.01)))
    model.load_state_dict(data["state_dict"], strict=True)
    return model.eval()
