"""The Table 3.1 VAE: layer sizes, Eq 3.1 on hand-made tensors, optimisation, checkpoints."""

import math

import pytest
import torch
from torch import nn

from gaitlab.vision.vae import (
    VAE,
    checkpoint_dict,
    encoder_from_checkpoint,
    load_checkpoint,
    vae_from_checkpoint,
    vae_loss,
)

torch.set_num_threads(1)

TABLE_3_1_ENCODER = [(32, 64, 64), (64, 32, 32), (128, 16, 16), (256, 8, 8), (512, 4, 4)]
TABLE_3_1_DECODER = [(256, 8, 8), (128, 16, 16), (64, 32, 32), (32, 64, 64), (3, 128, 128)]


def _output_shapes(modules, run):
    shapes = []
    hooks = [m.register_forward_hook(lambda _m, _i, out: shapes.append(tuple(out.shape[1:]))) for m in modules]
    try:
        run()
    finally:
        for hook in hooks:
            hook.remove()
    return shapes


def test_every_layer_output_matches_table_3_1():
    model = VAE().eval()
    x = torch.zeros(2, 3, 128, 128)
    enc = _output_shapes(list(model.encoder.convs), lambda: model.encoder(x))
    assert enc == TABLE_3_1_ENCODER
    mu, logvar = model.encoder(x)
    assert mu.shape == logvar.shape == (2, 16)  # Dense mu, Dense log(sigma^2)
    dense = _output_shapes([model.decoder.fc], lambda: model.decoder(mu))
    assert dense == [(8192,)]
    dec = _output_shapes(list(model.decoder.deconvs), lambda: model.decoder(mu))
    assert dec == TABLE_3_1_DECODER


@pytest.mark.parametrize("activation, cls", [("tanh", nn.Tanh), ("sigmoid", nn.Sigmoid)])
def test_convs_are_k4_s2_p1_with_batchnorm_and_leaky_relu_but_the_last(activation, cls):
    model = VAE(output_activation=activation)
    blocks = list(model.encoder.convs) + list(model.decoder.deconvs)
    assert len(blocks) == 10
    for block in blocks:
        conv = block[0]
        assert isinstance(conv, (nn.Conv2d, nn.ConvTranspose2d))
        assert conv.kernel_size == (4, 4) and conv.stride == (2, 2) and conv.padding == (1, 1)
    for block in blocks[:-1]:
        assert isinstance(block[1], nn.BatchNorm2d) and isinstance(block[2], nn.LeakyReLU)
    assert isinstance(blocks[-1][1], cls) and len(blocks[-1]) == 2


def test_eq_3_1_on_hand_made_tensors():
    x = torch.tensor([[0.0, 0.0], [1.0, 1.0]]).view(2, 1, 1, 2)
    recon = torch.tensor([[1.0, 0.0], [1.0, 3.0]]).view(2, 1, 1, 2)
    mu = torch.tensor([[0.0, 0.0], [1.0, 0.0]])
    logvar = torch.tensor([[0.0, 0.0], [0.0, math.log(2.0)]])
    terms = vae_loss(recon, x, mu, logvar, kld_weight=0.5)
    # squared errors summed per image: 1 and 4 -> mean 2.5
    assert terms.sse.item() == pytest.approx(2.5)
    # KL image 1: 0; image 2: -1/2[(1+0-1-1) + (1+ln2-0-2)] = 1 - ln2/2 -> mean (1 - ln2/2)/2
    kl = (1.0 - math.log(2.0) / 2.0) / 2.0
    assert terms.kld.item() == pytest.approx(kl)
    assert terms.loss.item() == pytest.approx(2.5 + 0.5 * kl)


def test_kl_term_is_zero_at_the_prior_and_positive_away_from_it():
    x = torch.zeros(3, 1, 1, 1)
    zero = vae_loss(x, x, torch.zeros(3, 4), torch.zeros(3, 4), kld_weight=1.0)
    assert zero.loss.item() == 0.0
    away = vae_loss(x, x, torch.randn(3, 4), torch.randn(3, 4), kld_weight=1.0)
    assert away.kld.item() > 0  # the sign that a minimiser pulls toward N(0, I)


def _toy_images(n=4):
    """Structured images in [-1, 1]: a bright upper part over a dark lower part, varying horizon."""
    images = -torch.ones(n, 3, 128, 128)
    for i in range(n):
        images[i, :, : 40 + 12 * i] = 1.0
        images[i, 2, :, : 32 * (i + 1)] *= 0.3
    return images


def test_a_few_adam_steps_reduce_the_loss():
    torch.manual_seed(0)
    model = VAE()
    x = _toy_images()
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-3)

    def loss():
        recon, mu, logvar = model(x, sample=False)
        return vae_loss(recon, x, mu, logvar, 0.00025).loss

    first = loss().item()
    for _ in range(8):
        recon, mu, logvar = model(x)
        terms = vae_loss(recon, x, mu, logvar, 0.00025)
        optimizer.zero_grad()
        terms.loss.backward()
        optimizer.step()
    assert loss().item() < 0.7 * first


@pytest.mark.parametrize("parts", ["full", "encoder"])
def test_checkpoint_round_trip_gives_the_same_mu(tmp_path, parts):
    torch.manual_seed(1)
    model = VAE(latent_dim=8, output_activation="sigmoid").eval()
    x = _toy_images(2)
    path = tmp_path / "vae.pt"
    torch.save(checkpoint_dict(model, parts=parts, meta={"val_loss_per_image": 1.5, "camera": None}), path)
    data = load_checkpoint(str(path))  # weights_only=True inside
    assert data["latent_dim"] == 8 and data["output_activation"] == "sigmoid" and data["parts"] == parts
    assert data["meta"]["val_loss_per_image"] == 1.5
    encoder = encoder_from_checkpoint(data)
    assert not encoder.training and not any(p.requires_grad for p in encoder.parameters())
    with torch.no_grad():
        assert torch.equal(encoder(x)[0], model.encoder(x)[0])
        if parts == "full":
            again = vae_from_checkpoint(data)
            assert torch.equal(again(x, sample=False)[0], model(x, sample=False)[0])
    if parts == "encoder":
        with pytest.raises(ValueError, match="encoder only"):
            vae_from_checkpoint(data)


def test_foreign_checkpoint_is_rejected(tmp_path):
    path = tmp_path / "other.pt"
    torch.save({"weights": torch.zeros(2)}, path)
    with pytest.raises(ValueError, match="format"):
        load_checkpoint(str(path))
