"""The slope env with vision: Table 4.1 dims, the frozen encoder's mu, same pixels as the dataset."""

import dataclasses

import gymnasium as gym
import numpy as np
import pytest
import torch

import gaitlab.envs
from gaitlab.config import CameraConfig, ConfigError, load_config
from gaitlab.envs.locomotion import LocomotionEnv
from gaitlab.rollout import run_rollout
from gaitlab.sim import camera
from gaitlab.vision import dataset
from gaitlab.vision.encoder import VisionLatent, for_inference, latent_source_for
from gaitlab.vision.vae import VAE, Encoder, checkpoint_dict

torch.set_num_threads(1)
DIMS = {"direct": 28, "cpg": 36, "cpg_mod": 36}  # Table 4.1 with the 16-d latent


def _save(path, latent_dim=16, camera_cfg=None, parts="encoder", **meta):
    torch.manual_seed(0)
    model = VAE(latent_dim=latent_dim).eval()
    cam = dataclasses.asdict(camera_cfg or CameraConfig())
    torch.save(checkpoint_dict(model, parts=parts, meta={"camera": cam, **meta}), path)
    return path


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    return _save(tmp_path_factory.mktemp("ckpt") / "encoder.pt")


def _vision(checkpoint, *extra):
    return ["env.vision=true", f"vae.checkpoint={checkpoint}", *extra]


@pytest.mark.parametrize("method", ["direct", "cpg", "cpg_mod"])
def test_slope_env_with_vision_has_table_4_1_dims(checkpoint, method):
    env = gaitlab.envs.make("slope", method, overrides=_vision(checkpoint))
    try:
        assert env.observation_space.shape == (DIMS[method],)
        obs, _ = env.reset(seed=0)
        assert obs.shape == (DIMS[method],) and env.observation_space.contains(obs)
    finally:
        env.close()


def test_slope_defaults_to_vision_with_the_shipped_checkpoint():
    assert load_config(["env=slope"]).env.vision is True
    env = gym.make("gaitlab/Slope-v0", method="cpg_mod")
    try:
        assert env.observation_space.shape == (36,)
        assert isinstance(env.unwrapped.latent_source, VisionLatent)
    finally:
        env.close()


def test_encoder_sees_exactly_what_the_dataset_pipeline_makes_of_the_same_frame(checkpoint, tmp_path):
    cfg = load_config(["env=slope", "method=cpg_mod", *_vision(checkpoint)])
    latent = latent_source_for(cfg)
    env = LocomotionEnv(cfg, latent_source=latent)
    try:
        env.reset(seed=4)
        for _ in range(cfg.env.latent_every_steps):  # the refresh after 50 steps
            obs, *_ = env.step(np.zeros(15, dtype=np.float32))
        state = env.robot.read()
        # the collection path: camera pose from the base pose, render, PNG on disk, loader
        pose = camera.mount_pose(state.position_m, state.rpy_rad, cfg.env.camera)
        dataset.save_png(camera.render(env.client, pose, cfg.env.camera), tmp_path / "frame.png")
        expected = dataset.to_model_input(dataset.read_png(tmp_path / "frame.png")[None], "tanh")
        assert torch.equal(latent.last_input, torch.from_numpy(expected))
        assert latent.last_input.min() >= -1.0 and latent.last_input.max() <= 1.0
        with torch.no_grad():
            mu, _ = latent.encoder(torch.from_numpy(expected))
        assert np.allclose(obs[20:], np.clip(mu[0].numpy(), -10, 10), atol=1e-6)  # mu, not a sample
        assert latent.calls == 2  # reset + one refresh
    finally:
        env.close()


def test_encoder_is_frozen_and_deterministic(checkpoint):
    latent = latent_source_for(load_config(["env=slope", *_vision(checkpoint)]))
    assert not latent.encoder.training and not any(p.requires_grad for p in latent.encoder.parameters())
    frame = np.full((128, 128, 3), 120, dtype=np.uint8)
    assert np.array_equal(latent.encode(frame), latent.encode(frame))


def test_no_latent_source_without_vision():
    assert latent_source_for(load_config(["env=plain"])) is None
    assert latent_source_for(load_config(["env=slope", "env.vision=false"])) is None


def test_missing_checkpoint_is_a_config_error_naming_the_key(tmp_path):
    with pytest.raises(ConfigError, match=r"vae\.checkpoint: no VAE checkpoint"):
        gaitlab.envs.make("slope", "cpg", overrides=_vision(tmp_path / "nothing.pt"))


def test_corrupt_or_foreign_checkpoint_is_a_config_error(tmp_path):
    (tmp_path / "corrupt.pt").write_bytes(b"\x00not a checkpoint" * 10)
    torch.save({"weights": torch.zeros(3)}, tmp_path / "foreign.pt")
    for name in ("corrupt.pt", "foreign.pt"):
        with pytest.raises(ConfigError, match=r"vae\.checkpoint: .* is not a readable gaitlab VAE checkpoint"):
            latent_source_for(load_config(["env=slope", *_vision(tmp_path / name)]))


def test_latent_size_other_than_env_latent_dim_is_a_config_error(tmp_path):
    path = _save(tmp_path / "eight.pt", latent_dim=8)
    with pytest.raises(ConfigError, match=r"vae\.checkpoint: .* 8-d latent but env\.latent_dim is 16"):
        latent_source_for(load_config(["env=slope", *_vision(path)]))


def test_camera_other_than_the_training_camera_is_a_config_error(checkpoint):
    with pytest.raises(ConfigError, match=r"vae\.checkpoint: .*env\.camera"):
        latent_source_for(load_config(["env=slope", *_vision(checkpoint, "env.camera.fov_deg=60")]))


def test_path_coloring_other_than_the_training_images_is_a_config_error(checkpoint, tmp_path):
    # a checkpoint without a recorded coloring predates env.terrain.coloring: its images were by_kind
    with pytest.raises(ConfigError, match=r"vae\.checkpoint: .*'by_kind'.*env\.terrain\.coloring is 'uniform'.*task=collect"):
        latent_source_for(load_config(["env=slope", *_vision(checkpoint, "env.terrain.coloring=uniform")]))
    uniform = _save(tmp_path / "uniform.pt", coloring="uniform")
    assert latent_source_for(load_config(["env=slope", *_vision(uniform, "env.terrain.coloring=uniform")])) is not None
    with pytest.raises(ConfigError, match=r"'uniform'.*env\.terrain\.coloring is 'by_kind'"):
        latent_source_for(load_config(["env=slope", *_vision(uniform)]))


def test_full_checkpoint_also_feeds_the_env(tmp_path):
    path = _save(tmp_path / "full.pt", parts="full")
    latent = latent_source_for(load_config(["env=slope", *_vision(path)]))
    assert latent.encode(np.zeros((128, 128, 3), dtype=np.uint8)).shape == (16,)


def test_rollout_runs_with_vision(checkpoint):
    cfg = load_config(["env=slope", "method=cpg", "rollout.time_limit_s=0.2", *_vision(checkpoint)])
    summary = run_rollout(cfg)
    assert summary["duration_s"] == pytest.approx(0.2)


@pytest.mark.parametrize("method", ["direct", "cpg_mod"])
def test_gymnasium_and_sb3_checkers_accept_the_vision_env(checkpoint, method):
    from gymnasium.utils.env_checker import check_env as gym_check_env
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = gaitlab.envs.make("slope", method, overrides=_vision(checkpoint))
    try:
        gym_check_env(env, skip_render_check=True)
        sb3_check_env(env, warn=False)
    finally:
        env.close()


def test_inference_encoder_gives_the_trained_encoders_mu_and_logvar():
    """Folding BatchNorm (with non-trivial running statistics) into the convs keeps the outputs."""
    torch.manual_seed(3)
    encoder = Encoder(16)
    for module in encoder.modules():
        if isinstance(module, torch.nn.BatchNorm2d):
            module.running_mean.uniform_(-0.5, 0.5)
            module.running_var.uniform_(0.5, 2.0)
            module.weight.data.uniform_(0.5, 1.5)
            module.bias.data.uniform_(-0.2, 0.2)
    encoder.eval()
    fast = for_inference(encoder)
    images = torch.rand(3, 3, 128, 128) * 2 - 1
    with torch.no_grad():
        expected = encoder(images)
        got = fast(images.contiguous(memory_format=torch.channels_last))
    for e, g in zip(expected, got):
        assert e.abs().max() > 1e-2  # a real signal, not zeros
        torch.testing.assert_close(g, e, rtol=1e-4, atol=1e-4)
    assert not any(isinstance(m, torch.nn.BatchNorm2d) for m in fast.modules())
    assert all(not p.requires_grad for p in fast.parameters())
    assert any(p.requires_grad for p in encoder.parameters())  # the original is left untouched
