"""The head camera (DESIGN §4.12): mount geometry, 128x128 RGB frames, robot out of its own view."""

import math

import numpy as np
import pybullet as p
import pytest

from gaitlab.config import CameraConfig, load_config
from gaitlab.envs.locomotion import LocomotionEnv
from gaitlab.sim import camera, terrain, world


def test_eye_sits_0_2_m_ahead_along_body_forward_and_looks_forward():
    cfg = CameraConfig()
    pose = camera.mount_pose((1.0, 2.0, 0.5), (0.0, 0.0, math.pi / 2), cfg)  # facing +y
    assert np.allclose(pose.eye_m, (1.0, 2.2, 0.5))
    assert np.allclose(np.subtract(pose.target_m, pose.eye_m), (0.0, 1.0, 0.0))
    assert np.allclose(pose.up, (0.0, 0.0, 1.0))


def test_camera_pitches_with_the_base():
    # pybullet: negative pitch about +y lifts the nose (an uphill ramp).
    pose = camera.mount_pose((0.0, 0.0, 0.5), (0.0, -math.radians(10), 0.0), CameraConfig())
    direction = np.subtract(pose.target_m, pose.eye_m)
    assert direction[2] == pytest.approx(math.sin(math.radians(10)))
    assert pose.eye_m[2] == pytest.approx(0.5 + 0.2 * math.sin(math.radians(10)))


def test_projection_uses_the_configured_lens():
    cfg = CameraConfig(fov_deg=60.0, near_m=0.2, far_m=10.0)
    assert camera.projection_matrix(cfg) == pytest.approx(p.computeProjectionMatrixFOV(60.0, 1.0, 0.2, 10.0))


def test_frame_is_128x128_rgb_with_sky_above_and_ground_below():
    sim = load_config(["env=slope"]).sim
    client = world.connect(sim)
    try:
        cfg = load_config(["env=slope"]).env
        segments = terrain.slope_path(np.random.default_rng(0), cfg.terrain)
        terrain.build_slope(client, segments, cfg.terrain)
        image = camera.robot_view(client, (0.0, 0.0, 0.45), (0.0, 0.0, 0.0), cfg.camera)
    finally:
        world.disconnect(client)
    assert image.shape == (128, 128, 3) and image.dtype == np.uint8
    assert (image[0] == 255).all()  # the renderer's white background: row 0 is the top
    assert image[-1].mean() < 250  # the start pad fills the bottom row
    # the start pad under the camera is light grey: equal R, G, B channels
    r, g, b = image[-1, 64].astype(int)
    assert r == g == b


def test_robot_is_out_of_its_own_camera_view_so_hiding_it_changes_no_pixel():
    cfg = load_config(["env=slope", "method=cpg_mod", "env.vision=false"])
    env = LocomotionEnv(cfg)
    actions = np.random.default_rng(0).uniform(-1, 1, size=(300, 15)).astype(np.float32)
    try:
        env.reset(seed=5)
        colours = [shape[7] for shape in p.getVisualShapeData(env.robot.body, physicsClientId=env.client)]
        for step, action in enumerate(actions, start=1):
            _, _, terminated, truncated, _ = env.step(action)
            if step % 60 == 0 or terminated or truncated:
                state = env.robot.read()
                shown = camera.robot_view(env.client, state.position_m, state.rpy_rad, cfg.env.camera, hide_robot=False)
                hidden = camera.robot_view(env.client, state.position_m, state.rpy_rad, cfg.env.camera)
                assert np.array_equal(shown, hidden), step
            if terminated or truncated:
                break
        assert camera.articulated_bodies(env.client) == [env.robot.body]
        after = [shape[7] for shape in p.getVisualShapeData(env.robot.body, physicsClientId=env.client)]
        assert after == colours  # the robot's colours are restored after each frame
    finally:
        env.close()
