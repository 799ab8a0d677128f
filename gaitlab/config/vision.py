"""``collect`` and ``vae``: the VAE's image dataset and its training (Table 3.1, Eq 3.1)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from gaitlab.config.checks import check_range, execution_only, require
from gaitlab.config.choices import VAE_ACTIVATIONS


@dataclass
class CollectConfig:
    """``task=collect``: VAE images from camera poses sampled along seeded slope paths."""

    mode: str = "auto"
    images: int = 512
    images_per_path: int = 16
    out_dir: str = "data/vae_images"
    x_range_m: list[float] = field(default_factory=lambda: [-0.5, 10.5])
    lateral_m: float = 0.9
    base_height_m: list[float] = field(default_factory=lambda: [0.40, 0.50])
    yaw_deg: float = 25.0
    pitch_jitter_deg: float = 4.0
    roll_jitter_deg: float = 4.0
    lookahead_m: float = 1.0
    progress_bar: bool = execution_only(True)

    def __post_init__(self) -> None:
        require(self.mode in ("auto", "gui"), "collect.mode", f"unknown mode {self.mode!r}; choose auto or gui")
        require(self.images > 0, "collect.images", "must be positive (thesis: 512)")
        require(self.images_per_path > 0, "collect.images_per_path", "must be positive")
        check_range("collect.x_range_m", self.x_range_m)
        require(self.lateral_m >= 0, "collect.lateral_m", "must be >= 0")
        check_range("collect.base_height_m", self.base_height_m, low=0.0)
        for key in ("yaw_deg", "pitch_jitter_deg", "roll_jitter_deg"):
            require(0 <= getattr(self, key) < 90, f"collect.{key}", "must be in [0, 90) degrees")


@dataclass
class VAEConfig:
    """The Table 3.1 VAE: training (``task=vae``, Table 3.2) and the env's frozen encoder."""

    name: str = "default"
    checkpoint: str = "models/vae/encoder.pt"
    data_dir: str = "data/vae_images"
    out_dir: str = "outputs/vae"
    export_dir: Optional[str] = None
    latent_dim: int = 16
    output_activation: str = "tanh"
    leaky_relu_slope: float = 0.01
    train_images: int = 448
    val_images: int = 64
    hflip_p: float = 0.5
    vflip_p: float = 0.5
    lr: float = 0.005
    batch_size: int = 16
    kld_weight: float = 0.00025
    epochs: int = 300
    grid_images: int = 8
    seed_offset: int = 0
    torch_threads: int = 1
    progress_bar: bool = execution_only(True)

    def __post_init__(self) -> None:
        require(self.latent_dim > 0, "vae.latent_dim", "must be positive (thesis: 16)")
        require(
            self.output_activation in VAE_ACTIVATIONS,
            "vae.output_activation",
            f"unknown activation {self.output_activation!r}; choose one of {VAE_ACTIVATIONS}",
        )
        require(self.leaky_relu_slope >= 0, "vae.leaky_relu_slope", "must be >= 0")
        require(self.train_images > 0, "vae.train_images", "must be positive (thesis: 448)")
        require(self.val_images > 0, "vae.val_images", "must be positive (thesis: 64)")
        for key in ("hflip_p", "vflip_p"):
            require(0.0 <= getattr(self, key) <= 1.0, f"vae.{key}", "is a probability in [0, 1]")
        require(self.lr > 0, "vae.lr", f"must be positive (thesis: 0.005), got {self.lr}")
        require(self.batch_size > 0, "vae.batch_size", "must be positive (thesis: 16)")
        require(self.kld_weight >= 0, "vae.kld_weight", "must be >= 0 (thesis: 0.00025)")
        require(self.epochs > 0, "vae.epochs", "must be positive (thesis: 300)")
        require(self.grid_images > 0, "vae.grid_images", "must be positive")
        require(self.seed_offset >= 0, "vae.seed_offset", "must be >= 0")
        require(self.torch_threads > 0, "vae.torch_threads", "must be positive (1 on this machine)")
