"""Training progress reaches the log (console and the run's gaitlab.log) without a progress bar."""

import logging

from stable_baselines3 import PPO

from gaitlab.learn.callbacks import ProgressLog, progress_line


def test_progress_line_reports_steps_reward_length_speed_and_time_left():
    line = progress_line(1_500_000, 3_000_000, 600.0, 2779.4, 621.0)
    # 1.5M steps left at 600 steps/s: 2,500 s, 42 min
    assert line == "timesteps 1,500,000 / 3,000,000 (50 %) | ep_rew_mean 2,779 | ep_len_mean 621 | 600 steps/s | 42 min left"
    # before the first episode ends there is no mean; at the end there is no time left
    assert progress_line(3_000_000, 3_000_000, 600.0, None, None) == "timesteps 3,000,000 / 3,000,000 (100 %) | 600 steps/s"


def test_progress_is_logged_about_lines_times_at_rollout_ends(caplog):
    model = PPO("MlpPolicy", "Pendulum-v1", n_steps=64, batch_size=32, n_epochs=1, device="cpu", seed=0)
    with caplog.at_level(logging.INFO, logger="gaitlab"):
        model.learn(640, callback=ProgressLog(640, lines=5))
    lines = [record.getMessage() for record in caplog.records if record.name == "gaitlab.learn.callbacks"]
    # ten rollouts of 64 steps; a line every 128 steps
    assert [line.split(" | ")[0] for line in lines] == [
        f"timesteps {steps} / 640 ({100 * steps / 640:.0f} %)" for steps in (128, 256, 384, 512, 640)
    ]
    # Pendulum's episodes are 200 steps long: the mean exists once the first one has ended
    assert "ep_rew_mean" not in lines[0] and "ep_len_mean 200" in lines[-1]
