"""The ``python -m gaitlab`` commands a user can copy from README.md, docs/ and conf/ comments,
and how to run each on a tiny budget without touching the committed runs."""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
ENTRY = "python -m gaitlab"
PLACEHOLDER = re.compile(r"^'?(\.\.\.|<[^>]*>)'?$")

# Per task: the settings that make one job take seconds (later overrides win in Hydra).
TRAIN_TINY = ("ppo.n_steps=256", "ppo.batch_size=64", "ppo.n_epochs=1", "train.total_timesteps=256",
              "train.checkpoint_every=256", "train.progress_bar=false", "env.time_limit_s=0.2",
              "algo.learning_starts=64", "algo.buffer_size=1000")
EVAL_TINY = ("eval.episodes=2", "eval.time_limit_s=0.3")
TASK_TINY = {
    "train": (*TRAIN_TINY, *EVAL_TINY),
    "evaluate": EVAL_TINY,
    "video": ("video.max_seconds=0.2", "video.width_px=64", "video.height_px=64", "video.fps=5",
              "video.progress_bar=false", *EVAL_TINY),
    "rollout": ("rollout.time_limit_s=0.2",),
    "bench": ("bench.steps=20", "bench.repeats=1", "bench.train_timesteps=0", "bench.algos=[ppo]"),
    "collect": ("collect.images=4", "collect.images_per_path=2"),
    "vae": ("vae.epochs=1", "vae.train_images=3", "vae.val_images=1", "vae.batch_size=2", "vae.progress_bar=false"),
    "search": (*TRAIN_TINY, "search.physics_steps=256", "search.seeds=[1000,1001]", "search.episodes=1",
               "hydra.sweeper.n_trials=1", "hydra.sweeper.n_jobs=1", "hydra.sweeper.params=null"),
    "fork": (),
}


@dataclass(frozen=True)
class Documented:
    """One documented command: where it is written and its arguments after ``python -m gaitlab``."""

    source: str
    args: tuple[str, ...]

    @property
    def multirun(self) -> bool:
        return "--multirun" in self.args or "-m" in self.args

    def __str__(self) -> str:
        return f"{self.source}: {ENTRY} {' '.join(self.args)}"


def _logical_lines(text: str) -> list[str]:
    """Lines with backslash continuations joined."""
    return text.replace("\\\n", " ").splitlines()


def _markdown_snippets(text: str) -> list[str]:
    """Shell lines of fenced code blocks, and inline code spans of the prose (which may wrap)."""
    snippets: list[str] = []
    fenced: list[str] = []
    prose: list[str] = []
    inside = False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            if inside:
                snippets.extend(_logical_lines("\n".join(fenced)))
                fenced = []
            inside = not inside
        elif inside:
            fenced.append(line)
        else:
            prose.append(line)
    snippets.extend(re.findall(r"`([^`]+)`", " ".join(prose)))
    return snippets


def _command_text(line: str) -> str | None:
    """The ``python -m gaitlab ...`` part of a snippet (a conf comment, a shell line, inline code)."""
    start = line.find(ENTRY)
    if start < 0:
        return None
    text = line[start + len(ENTRY):]
    return re.split(r"\s#|\s&&|\s\|", text, maxsplit=1)[0]  # a trailing comment or a chained command


def documented_commands() -> list[Documented]:
    """Every documented command, in file order, without repeats."""
    files = [REPO / "README.md", *sorted((REPO / "docs").rglob("*.md")), *sorted((REPO / "conf").rglob("*.yaml"))]
    seen: set[tuple[str, ...]] = set()
    found: list[Documented] = []
    for path in files:
        if not path.exists():
            continue
        text = path.read_text()
        snippets = _markdown_snippets(text) if path.suffix == ".md" else text.splitlines()
        for snippet in snippets:
            command = _command_text(snippet)
            if command is None:
                continue
            try:
                args = tuple(shlex.split(command))
            except ValueError:  # prose with an apostrophe after the command
                continue
            if args and args not in seen:
                seen.add(args)
                found.append(Documented(str(path.relative_to(REPO)), args))
    return found


def first_of_each_sweep(argument: str) -> str:
    """``key=a,b,c`` -> ``key=a`` (a sweep run as its first job); other arguments unchanged."""
    if "=" not in argument or argument.startswith("-"):
        return argument
    key, value = argument.split("=", 1)
    if key.startswith("hydra.sweeper.params") or "(" in value:
        return argument
    depth, quote = 0, ""
    for index, char in enumerate(value):
        if quote:
            quote = "" if char == quote else quote
        elif char in "'\"":
            quote = char
        elif char in "[{(":
            depth += 1
        elif char in "]})":
            depth -= 1
        elif char == "," and depth == 0:
            return f"{key}={value[:index]}"
    return argument


def override_value(args: tuple[str, ...], key: str) -> str | None:
    """The value the arguments give ``key`` (the last one), quotes removed."""
    value = None
    for argument in args:
        if argument.startswith(f"{key}="):
            value = argument.split("=", 1)[1].strip("'\"")
    return value


def is_placeholder(value: str | None) -> bool:
    """Whether a documented value stands for the user's own (``'...'``, ``'<finished run>'``)."""
    return value is not None and bool(PLACEHOLDER.match(value.strip()))


def _composed_hydra(args: tuple[str, ...]):
    """The ``hydra`` node these (single-valued) arguments compose to."""
    from hydra import compose, initialize_config_dir

    from gaitlab.config import CONF_DIR, register_configs

    register_configs()
    overrides = [a for a in args if not a.startswith(("-", "hydra/launcher", "hydra.launcher."))]
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        return compose("config", overrides, return_hydra_config=True).hydra


def sweep_params(args: tuple[str, ...]) -> dict[str, str]:
    """The preset's ``hydra.sweeper.params`` for these (single-valued) arguments, composed."""
    return {str(k): str(v) for k, v in (_composed_hydra(args).sweeper.params or {}).items()}


def sweeps_into_multirun(args: tuple[str, ...]) -> bool:
    """Whether the sweep writes under ``multirun/`` (the committed runs), not into a run it names."""
    from omegaconf import OmegaConf

    sweep = OmegaConf.to_container(_composed_hydra(args).sweep, resolve=False)
    return str(sweep["dir"]).startswith("multirun/")
