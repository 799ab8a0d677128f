"""Allowed values of the config's choice keys."""

from __future__ import annotations



ENV_NAMES = ("plain", "slope")


TASKS = ("train", "evaluate", "rollout", "bench", "collect", "vae", "video", "probe", "fork", "search")


PENALTIES = ("time", "distance", "none")  # Eq 3.3, Eq 4.1, or no fall penalty (legged_gym: termination 0)


ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu")


VEC_ENVS = ("dummy", "subproc")


ALGOS = ("ppo", "sac", "td3")


ACTION_MAPPINGS = ("clip", "affine")


RESIDUAL_MAPPINGS = ("code", "centred")


START_POSES = ("pattern", "stand")


EVAL_POLICIES = ("deterministic", "stochastic", "expected")


EVAL_MODELS = ("best", "final")  # or a checkpoint: its timesteps, e.g. "1867776"


EVAL_NORMALIZERS = ("own", "final")


EVAL_LATENTS = ("live", "reset_only", "mean")


EVAL_RESIDUALS = ("policy", "zero")


VIDEO_FORMATS = ("mp4", "gif")


VAE_ACTIVATIONS = ("tanh", "sigmoid")
PPO_DISTRIBUTIONS = ("gaussian", "gsde", "squashed_gsde")
LR_SCHEDULES = ("constant", "linear")
EXTRA_OBSERVATIONS = ("yaw", "lateral_offset")  # env.observe: gaitlab.envs.observations
